# app/: the application layer (after GDAL's utilities and LLVM's ObjCopy library): per tool one
# request → result call over lib/ and formats/, which the tools, the benchmarks and the tests
# all call. A result holds every output in memory; the caller writes them.
file(GLOB_RECURSE app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sinew_app STATIC ${app_sources})
target_include_directories(sinew_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sinew_app PUBLIC sinew_formats sinew)
