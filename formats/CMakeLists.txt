# formats/: one reader/writer per file format; knows nothing of physics.
file(GLOB_RECURSE formats_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER formats_sources EXCLUDE REGEX ".*_cgal\\.cpp$")
file(GLOB_RECURSE formats_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
# CGAL's writers (hull meshes), as lib/'s CGAL files: their own target, CGAL's flags kept there.
file(GLOB_RECURSE formats_cgal_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_cgal.cpp)
add_library(sinew_formats_cgal STATIC ${formats_cgal_sources})
target_include_directories(sinew_formats_cgal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sinew_formats_cgal PUBLIC sinew PRIVATE CGAL::CGAL)
set_target_properties(sinew_formats_cgal PROPERTIES EXPORT_NAME formats_cgal)
install(TARGETS sinew_formats_cgal EXPORT sinew-targets)
add_library(sinew_formats STATIC ${formats_sources})
# Headers as lib/'s: "formats/...", installed under include/sinew/ (formats/gltf_model.h includes
# <tiny_gltf.h>: a user of it links TinyGLTF::TinyGLTF too).
target_sources(sinew_formats PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR} FILES ${formats_headers})
target_link_libraries(sinew_formats PUBLIC sinew PRIVATE TinyGLTF::TinyGLTF sinew_formats_cgal)
if(assimp_FOUND)
  target_link_libraries(sinew_formats PRIVATE assimp::assimp)
  target_compile_definitions(sinew_formats PRIVATE SINEW_HAVE_ASSIMP=1)
endif()

# Installed as sinew::formats.
set_target_properties(sinew_formats PROPERTIES EXPORT_NAME formats)
install(TARGETS sinew_formats EXPORT sinew-targets FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sinew)
