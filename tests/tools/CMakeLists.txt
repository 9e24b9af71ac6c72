# The command line as a user meets it: exit codes, messages, outputs.
mslsim_add_test_suite(NAME cli_tests SOURCES test_cli.cpp test_cli_teams.cpp test_viewing_cli.cpp test_cli_tournament.cpp test_cli_logs.cpp
  test_analysis_recipes.cpp test_cli_tune.cpp test_cli_draws.cpp test_cli_robustness.cpp test_cli_refbox.cpp
  test_cli_terminal.cpp LIBS matches SQLite::SQLite3)
add_dependencies(cli_tests mslsim)
target_compile_definitions(cli_tests PRIVATE MSLSIM_BINARY="$<TARGET_FILE:mslsim>"
  MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}" MSLSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# A plugin that crashes ends the run naming its team, and its ledger resumes with the fixed
# plugin (docs/plugins.md): one test plugin built twice, crashing at its N-th tick of episode K and fixed.
foreach(build crashing fixed)
  add_library(test_plugin_chaser_${build} MODULE plugins/chaser.c)
  target_include_directories(test_plugin_chaser_${build} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_plugin_chaser_${build} PRIVATE m)
  set_target_properties(test_plugin_chaser_${build} PROPERTIES C_VISIBILITY_PRESET hidden C_STANDARD 11)
  target_compile_options(test_plugin_chaser_${build} PRIVATE -ffp-contract=off)
endforeach()
target_compile_definitions(test_plugin_chaser_crashing PRIVATE CRASH_EPISODE=40 CRASH_AT_TICK=100)
mslsim_add_test_suite(NAME plugin_cli_tests SOURCES test_cli_plugin_crash.cpp LIBS SQLite::SQLite3 nlohmann_json::nlohmann_json)
add_dependencies(plugin_cli_tests mslsim test_plugin_chaser_crashing test_plugin_chaser_fixed)
target_compile_definitions(plugin_cli_tests PRIVATE MSLSIM_BINARY="$<TARGET_FILE:mslsim>"
  MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}" CRASHING_PLUGIN="$<TARGET_FILE:test_plugin_chaser_crashing>"
  FIXED_PLUGIN="$<TARGET_FILE:test_plugin_chaser_fixed>")
# The command line's option parsing, without the binary.
mslsim_add_test_suite(NAME cli_options_tests SOURCES test_corner_options.cpp test_grid_options.cpp LIBS cli_options)

# mslsim under mpirun (label mpi): results on ranks, and faults with the probe of tests/matches.
if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  add_executable(mpi_cli_tests test_mpi_cli.cpp)
  target_link_libraries(mpi_cli_tests PRIVATE nlohmann_json::nlohmann_json SQLite::SQLite3 GTest::gtest GTest::gtest_main
    mslsim_flags)
  target_include_directories(mpi_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(mpi_cli_tests mslsim mpi_batch_probe)
  target_compile_definitions(mpi_cli_tests PRIVATE MSLSIM_BINARY="$<TARGET_FILE:mslsim>"
    MSLSIM_PROBE="$<TARGET_FILE:mpi_batch_probe>" MSLSIM_MPIRUN="${MPIEXEC_EXECUTABLE}"
    MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")
  gtest_discover_tests(mpi_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS mpi TIMEOUT 200)
endif()

# Headless Chromium loads generated replays and reports from disk (label browser: .ci/run installs
# Debian's chromium; elsewhere a machine without it skips these tests).
add_executable(browser_tests test_browser.cpp)
target_link_libraries(browser_tests PRIVATE matches ZLIB::ZLIB GTest::gtest GTest::gtest_main mslsim_flags)
target_include_directories(browser_tests PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(browser_tests mslsim)
target_compile_definitions(browser_tests PRIVATE MSLSIM_BINARY="$<TARGET_FILE:mslsim>"
  MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}" MSLSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(browser_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS browser TIMEOUT 400)

# The pictures' geometry: the shared view, render's SVG, the replay's packed data.
mslsim_add_test_suite(NAME pictures_tests SOURCES test_pictures.cpp test_svg_legend.cpp LIBS mslsim_pictures)
target_compile_definitions(pictures_tests PRIVATE MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")

# The sample outputs of README.md and docs/*.md against today's binary (tools/regen-docs; wall
# seconds and rates masked). The quick ones always; those marked heavy (full matches, long
# batches) under label heavy.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  # tools/fit-kinematics recovers the kinematics a synthetic RefBox log was made with.
  add_test(NAME fit_kinematics_self_test COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/fit-kinematics --self-test)
  set_tests_properties(fit_kinematics_self_test PROPERTIES LABELS docs TIMEOUT 120)
  add_test(NAME docs_samples COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/regen-docs --check --light
           --binary $<TARGET_FILE:mslsim>)
  set_tests_properties(docs_samples PROPERTIES LABELS docs TIMEOUT 300)
  add_test(NAME docs_samples_heavy COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/regen-docs --check --heavy
           --binary $<TARGET_FILE:mslsim>)
  set_tests_properties(docs_samples_heavy PROPERTIES LABELS "heavy;docs" TIMEOUT 1800)
endif()
