# formats/: one reader/writer per file format; knows nothing of physics.
file(GLOB_RECURSE formats_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sinew_formats STATIC ${formats_sources})
target_include_directories(sinew_formats PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sinew_formats PUBLIC sinew PRIVATE TinyGLTF::TinyGLTF)
if(assimp_FOUND)
  target_link_libraries(sinew_formats PRIVATE assimp::assimp)
  target_compile_definitions(sinew_formats PRIVATE SINEW_HAVE_ASSIMP=1)
endif()
