# lib/: the model. Everything that computes; never parses text.
# Every .cpp under lib/ belongs to the library, except those that need a heavy
# dependency of their own and get a target below.
file(GLOB_RECURSE sinew_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER sinew_sources EXCLUDE REGEX ".*_cgal\\.cpp$")

# CGAL costs ~13 s and ~900 MB per translation unit and adds -frounding-math:
# keep it to the *_cgal.cpp files, behind plain headers.
file(GLOB_RECURSE sinew_cgal_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_cgal.cpp)
add_library(sinew_cgal STATIC ${sinew_cgal_sources})
target_include_directories(sinew_cgal PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sinew_cgal PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL)

add_library(sinew STATIC ${sinew_sources})
target_include_directories(sinew PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sinew PUBLIC Eigen3::Eigen PRIVATE sinew_cgal mujoco::mujoco)
