# tools/: one thin main per executable. Each tools/<name>/ holds a main.cpp.
configure_file(common/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/sinew_version.h)
# tools/common/: the option vocabulary every tool shares (declared once), each tool's command
# line over it (<tool>_command.h: its options and the request they make), and the check of the
# files a run reads and writes.
file(GLOB tool_option_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
add_library(sinew_tool_options STATIC ${tool_option_sources})
target_link_libraries(sinew_tool_options PUBLIC sinew_app sinew_formats sinew CLI11::CLI11)
file(GLOB tool_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
if(SINEW_FUZZ)  # the fuzz build needs the option vocabulary only (fuzz/options.cpp)
  set(tool_dirs "")
endif()
set(tools "")
set(man_pages "")
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/man/man1)
foreach(dir ${tool_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/main.cpp)
    get_filename_component(tool ${dir} NAME)
    file(GLOB tool_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    add_executable(${tool} ${tool_sources})
    target_include_directories(${tool} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
    target_link_libraries(${tool} PRIVATE sinew_app sinew_tool_options sinew_formats sinew CLI11::CLI11)
    install(TARGETS ${tool})
    list(APPEND tools ${tool})
    if(tool STREQUAL "train-controller")
      target_link_libraries(${tool} PRIVATE sinew_mpi)
    endif()

    # Its manual page, build/man/man1/<tool>.1: help2man writes SYNOPSIS and OPTIONS from the
    # tool's own --help (so they never drift from the code) and takes the rest from
    # docs/man/<tool>.h2m. A tool with subcommands gives every subcommand's options with
    # --help-all.
    set(page ${PROJECT_BINARY_DIR}/man/man1/${tool}.1)
    set(help_option --help)
    if(tool STREQUAL "pose-query" OR tool STREQUAL "rig-import")
      set(help_option --help-all)
    endif()
    add_custom_command(
      OUTPUT ${page}
      COMMAND ${HELP2MAN} --no-info --section=1 --locale=C.UTF-8 --help-option=${help_option}
              --include=${PROJECT_SOURCE_DIR}/docs/man/${tool}.h2m --output=${page} $<TARGET_FILE:${tool}>
      DEPENDS ${tool} ${PROJECT_SOURCE_DIR}/docs/man/${tool}.h2m
      COMMENT "Manual page ${tool}.1"
      VERBATIM)
    list(APPEND man_pages ${page})
  endif()
endforeach()
add_custom_target(man-pages ALL DEPENDS ${man_pages})
install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT man)
set(sinew_tools ${tools} PARENT_SCOPE)  # for the tests of the install
