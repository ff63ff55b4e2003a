# formats/: one reader/writer per file format; knows nothing of physics.
file(GLOB_RECURSE formats_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB_RECURSE formats_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(sinew_formats STATIC ${formats_sources})
# Headers as lib/'s: "formats/...", installed under include/sinew/ (formats/gltf_model.h includes
# <tiny_gltf.h>: a user of it links TinyGLTF::TinyGLTF too).
target_sources(sinew_formats PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR} FILES ${formats_headers})
target_link_libraries(sinew_formats PUBLIC sinew PRIVATE TinyGLTF::TinyGLTF)
if(assimp_FOUND)
  target_link_libraries(sinew_formats PRIVATE assimp::assimp)
  target_compile_definitions(sinew_formats PRIVATE SINEW_HAVE_ASSIMP=1)
endif()

# Installed as sinew::formats.
set_target_properties(sinew_formats PROPERTIES EXPORT_NAME formats)
install(TARGETS sinew_formats EXPORT sinew-targets FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sinew)
