# app/: the application layer (after GDAL's utilities and LLVM's ObjCopy library): per tool one
# request → result call over lib/ and formats/, which the tools, the benchmarks and the tests
# all call. A result holds every output in memory; the caller writes them.
file(GLOB_RECURSE app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB_RECURSE app_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(sinew_app STATIC ${app_sources})
# Headers as lib/'s: "app/...", installed under include/sinew/.
target_sources(sinew_app PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR} FILES ${app_headers})
target_link_libraries(sinew_app PUBLIC sinew_formats sinew)

# Installed as sinew::app.
set_target_properties(sinew_app PROPERTIES EXPORT_NAME app)
install(TARGETS sinew_app EXPORT sinew-targets FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sinew)
