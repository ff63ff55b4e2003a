# app/: the application layer (after GDAL's utilities and LLVM's ObjCopy library): per tool one
# request → result call over lib/ and formats/, which the tools, the benchmarks and the tests
# all call. A result holds every output in memory; the caller writes them.
file(GLOB_RECURSE app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB_RECURSE app_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(FILTER app_sources EXCLUDE REGEX ".*/mpi_session\\.cpp$")
list(FILTER app_headers EXCLUDE REGEX ".*/mpi_session\\.h$")
add_library(sinew_app STATIC ${app_sources})
# Headers as lib/'s: "app/...", installed under include/sinew/.
target_sources(sinew_app PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR} FILES ${app_headers})
target_link_libraries(sinew_app PUBLIC sinew_formats sinew)

# Installed as sinew::app.
set_target_properties(sinew_app PROPERTIES EXPORT_NAME app)
install(TARGETS sinew_app EXPORT sinew-targets FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sinew)

# Training over MPI ranks (mpi_session.h), a library of its own so that only train-controller
# links Open MPI, and where the build found none, one process.
add_library(sinew_mpi STATIC mpi_session.cpp)
target_link_libraries(sinew_mpi PUBLIC sinew_app)
if(MPI_CXX_FOUND)
  target_link_libraries(sinew_mpi PRIVATE MPI::MPI_CXX)
  target_compile_definitions(sinew_mpi PRIVATE SINEW_HAVE_MPI=1)
endif()
