# lib/: the model. Everything that computes; never parses text.
# Every .cpp under lib/ belongs to the library, except those that need a heavy
# dependency of their own and get a target below.
file(GLOB_RECURSE sinew_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER sinew_sources EXCLUDE REGEX ".*_cgal\\.cpp$")

# CGAL costs ~13 s and ~900 MB per translation unit and adds -frounding-math:
# keep it to the *_cgal.cpp files, behind plain headers.
file(GLOB_RECURSE sinew_cgal_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_cgal.cpp)
add_library(sinew_cgal STATIC ${sinew_cgal_sources})
target_include_directories(sinew_cgal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sinew_cgal PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL)

# The headers are a file set: included as "lib/...", from the source tree or, installed, from
# include/sinew/. A static library's PRIVATE dependencies are exported as link-only: CGAL and
# MuJoCo are found again by find_package(sinew), not seen by its users' compiles (the two
# lib/physics/mujoco_*.h that include <mujoco/mujoco.h> need mujoco::mujoco linked as well).
file(GLOB_RECURSE sinew_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(sinew STATIC ${sinew_sources})
target_sources(sinew PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR} FILES ${sinew_headers})
target_link_libraries(sinew PUBLIC Eigen3::Eigen PRIVATE sinew_cgal mujoco::mujoco NLopt::nlopt)

# Installed as sinew::sinew, with sinew::cgal beside it (link-only: no headers of its own).
set_target_properties(sinew_cgal PROPERTIES EXPORT_NAME cgal)
install(TARGETS sinew_cgal EXPORT sinew-targets)
install(TARGETS sinew EXPORT sinew-targets FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sinew)
