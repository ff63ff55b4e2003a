# Benchmarks: every bench/*.cpp is one executable bench-<name>; `make bench` runs them all.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(bench-${name} ${source})
  target_link_libraries(bench-${name} PRIVATE sinew_app sinew_formats sinew)
  target_compile_definitions(bench-${name} PRIVATE SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(name STREQUAL "native")  # steps MuJoCo itself beside the replay
    target_link_libraries(bench-${name} PRIVATE mujoco::mujoco)
  endif()
  if(name MATCHES "_cgal$")  # compares with CGAL's own code (~13 s per translation unit)
    target_link_libraries(bench-${name} PRIVATE CGAL::CGAL)
  endif()
endforeach()
