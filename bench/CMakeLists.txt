# Benchmarks: every bench/*.cpp is one executable bench-<name>; `make bench` runs them all.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(bench-${name} ${source})
  target_link_libraries(bench-${name} PRIVATE sinew_app sinew_formats sinew)
  target_compile_definitions(bench-${name} PRIVATE SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
