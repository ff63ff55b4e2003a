include(Catch)

# Unit tests of lib/ and formats/: every tests/unit/*.cpp, in one Catch2 executable.
# catch_discover_tests makes one ctest test per TEST_CASE. Its names pass through a CMake
# list, where a '[' or ']' in a name swallows the names after it into one test that runs
# nothing: write ranges in test names without brackets ("0..1").
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unit-tests ${unit_sources})
target_link_libraries(unit-tests PRIVATE sinew_app sinew_formats sinew mujoco::mujoco Catch2::Catch2WithMain)
target_compile_definitions(unit-tests PRIVATE SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(unit-tests TEST_PREFIX "unit/")

# Golden-file tests: every folder under tests/golden/ that holds a `cmd` file is one case,
# run by run_golden.py against the executables in build/bin.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
file(GLOB_RECURSE golden_cmds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/*/cmd)
foreach(cmd ${golden_cmds})
  get_filename_component(case_dir ${cmd} DIRECTORY)
  file(RELATIVE_PATH case_name ${CMAKE_CURRENT_SOURCE_DIR}/golden ${case_dir})
  add_test(NAME golden/${case_name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_golden.py
                   --bin ${CMAKE_BINARY_DIR}/bin --root ${PROJECT_SOURCE_DIR} ${case_dir})
endforeach()

# The time limits of the long tests, times SINEW_TEST_TIME_SCALE (`make check-sanitize` sets 6:
# under AddressSanitizer the tools run several times slower).
set(SINEW_TEST_TIME_SCALE 1 CACHE STRING "Factor on the long tests' time limits")
math(EXPR long_test_limit "600 * ${SINEW_TEST_TIME_SCALE}")
math(EXPR mpi_test_limit "300 * ${SINEW_TEST_TIME_SCALE}")

# Integration test on the real hand (MyoHand and a MyoDM clip from `make realdata`): skipped,
# fetched by scripts/realdata when missing, skipped (saying why) when that fails.
add_test(NAME integration/real-hand
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/integration/real_hand.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(integration/real-hand PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${long_test_limit})

# MyoHand's own muscles (--muscle-model native): the whole hand's excitations drive its MJCF
# export in MuJoCo alone to simulate's joint angles (its data fetched or skipped as above).
add_test(NAME integration/native-export
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/integration/native_export.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(integration/native-export PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${long_test_limit})

# The clips' arm and object trajectories and the objects' MJCF, as `make realdata` gives them.
add_test(NAME integration/grasp-data
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/integration/grasp_data.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(integration/grasp-data PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${long_test_limit})

# The README's skeleton import on the real WebXR hand, whose joints hang flat (fetched from the
# npm registry once, or skipped).
add_test(NAME integration/webxr-hand
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/integration/webxr_hand.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(integration/webxr-hand PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${long_test_limit})

# A MyoDM grasp replayed with its object in MyoSuite's table-top scene (its data fetched or
# skipped as above).
add_test(NAME integration/grasp-replay
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/integration/grasp_replay.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(integration/grasp-replay PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${long_test_limit})

# The grasp's excitations on MyoHand's own muscles in MyoSuite's own environment (skipped where
# SINEW_PYTHON, default python3, has no MyoSuite; its data fetched or skipped as above).
add_test(NAME integration/grasp-myosuite
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/integration/grasp_myosuite.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(integration/grasp-myosuite PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${long_test_limit})

# The same capture by two routes (joint angles, and a BVH export fitted onto the rig) gives the
# same chains, training and replay: on the sample forefinger, and on MyoHand's index finger
# (its data fetched or skipped as above).
foreach(subject forefinger myohand)
  add_test(NAME integration/capture-routes-${subject}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/integration/capture_routes.sh ${subject} ${CMAKE_BINARY_DIR}/bin
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(integration/capture-routes-${subject} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${long_test_limit})
endforeach()

# The Slurm recipe of the MyoHand batch, as one array task run here (its data fetched or skipped).
add_test(NAME integration/slurm-recipe
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/integration/slurm_recipe.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(integration/slurm-recipe PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${long_test_limit})

# Training over MPI ranks gives the single-process bytes (where this build has Open MPI).
if(MPI_CXX_FOUND)
  add_test(NAME integration/mpi-training
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/integration/mpi_training.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
  set_tests_properties(integration/mpi-training PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${mpi_test_limit})
endif()

# The batch report page (scripts/batch-report) on a small batch of the sample forefinger, its
# numbers, plots and replays checked against the batch's files without a browser (`make
# check-report` opens it in Chromium); skipped where three.js cannot be fetched.
add_test(NAME report/page
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/report/report_page.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(report/page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# Every C++ file as clang-format writes it (.clang-format; `make format` applies it).
add_test(NAME format-check COMMAND sh -c "git ls-files '*.cpp' '*.h' | grep -v '^tests/data/' | xargs clang-format --dry-run -Werror"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Every relative link in README.md and docs/ names a file that exists (and a heading there).
add_test(NAME doc-links COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/doc_links.py ${PROJECT_SOURCE_DIR})

# lib/'s folders are layers: none includes a folder that includes it back (folder_cycles.py).
add_test(NAME folder-cycles COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/folder_cycles.py ${PROJECT_SOURCE_DIR})

# Every tool's main.cpp thin: its options in tools/common/<tool>_command.h (thin_mains.py).
add_test(NAME thin-mains COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/thin_mains.py ${PROJECT_SOURCE_DIR})

# One option vocabulary: no option name with two meanings (help texts) across the tools.
add_test(NAME options-vocabulary COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/options_vocabulary.py ${CMAKE_BINARY_DIR}/bin)

# The install (cmake --install into a temporary prefix): a downstream project builds and runs
# against it with find_package(sinew), and `man` renders each tool's manual page from it.
add_test(NAME install/downstream-consumer
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/downstream_consumer.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_GENERATOR} ${CMAKE_MAKE_PROGRAM} ${CMAKE_CXX_COMPILER})
set_tests_properties(install/downstream-consumer PROPERTIES TIMEOUT 300)
add_test(NAME install/man-pages
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/man_pages.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${sinew_tools})
set_tests_properties(install/man-pages PROPERTIES TIMEOUT 60)

# Test helpers: executables the golden and integration tests run beside the tools (not installed).
add_executable(rig-to-bvh tools/rig_to_bvh.cpp)
target_link_libraries(rig-to-bvh PRIVATE sinew_formats sinew)
add_executable(drive-mjcf tools/drive_mjcf.cpp)
target_link_libraries(drive-mjcf PRIVATE sinew_formats sinew mujoco::mujoco)
