cmake_minimum_required(VERSION 3.25)
project(sinew VERSION 0.2.0 DESCRIPTION "Muscle-driven physics from kinematic hand motion" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)
# The fuzz build (`make fuzz`, fuzz/README.md): clang's libFuzzer with AddressSanitizer and
# UndefinedBehaviorSanitizer; everything the targets link is instrumented for the fuzzer's
# coverage, and only that is built (no tools, tests or benchmarks).
option(SINEW_FUZZ "Build only the fuzz targets, with libFuzzer, ASan and UBSan (clang)" OFF)
if(SINEW_FUZZ)
  set(CMAKE_BUILD_TYPE Fuzz CACHE STRING "Build type" FORCE)  # its flags are these alone
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SINEW_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++-14)")
  endif()
  # -O1 and line tables only: half the compile time of -O2 -g, and the reports still give lines.
  add_compile_options(-O1 -gline-tables-only -DNDEBUG -fno-omit-frame-pointer
                      -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(CGAL REQUIRED CONFIG)
find_package(TinyGLTF REQUIRED CONFIG)
find_package(mujoco REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(NLopt REQUIRED CONFIG)
find_package(Catch2 REQUIRED CONFIG)
find_package(assimp CONFIG)
# train-controller's evaluations over MPI ranks (mpirun; Debian's Open MPI): optional.
find_package(MPI COMPONENTS CXX)
# The manual pages are made from each tool's --help at build time.
find_program(HELP2MAN help2man REQUIRED)

add_subdirectory(lib)
add_subdirectory(formats)
add_subdirectory(app)
add_subdirectory(tools)

# `cmake --install BUILD --prefix P`: the tools (bin/) with their manual pages (share/man/man1/),
# the static libraries (lib/) with their headers (include/sinew/lib/..., formats/..., app/...),
# and the package that find_package(sinew) reads (lib/cmake/sinew/): targets sinew::sinew,
# sinew::formats and sinew::app, each bringing the libraries below it.
install(EXPORT sinew-targets NAMESPACE sinew:: FILE sinewTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sinew)
include(CMakePackageConfigHelpers)
# FBX import is optional (assimp): the package finds assimp only where this build linked it.
if(assimp_FOUND)
  set(SINEW_WITH_ASSIMP ON)
else()
  set(SINEW_WITH_ASSIMP OFF)
endif()
configure_package_config_file(cmake/sinewConfig.cmake.in ${PROJECT_BINARY_DIR}/sinewConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sinew)
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sinewConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sinewConfig.cmake ${PROJECT_BINARY_DIR}/sinewConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sinew)

enable_testing()
if(NOT SINEW_FUZZ)
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
add_subdirectory(fuzz)
