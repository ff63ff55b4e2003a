cmake_minimum_required(VERSION 3.25)
project(sinew VERSION 0.1.0 DESCRIPTION "Muscle-driven physics from kinematic hand motion" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(CGAL REQUIRED CONFIG)
find_package(OpenMesh REQUIRED CONFIG)   # no version: Debian's OpenMesh ships no version file
find_package(TinyGLTF REQUIRED CONFIG)
find_package(mujoco REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(Catch2 REQUIRED CONFIG)
find_package(assimp CONFIG)

add_subdirectory(lib)
add_subdirectory(formats)
add_subdirectory(tools)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
