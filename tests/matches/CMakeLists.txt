mslsim_add_test_suite(NAME config_tests
  SOURCES test_config.cpp test_match_log.cpp test_statistics.cpp
  LIBS matches)
target_compile_definitions(config_tests PRIVATE MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")

# The scenario suites: the whole stack (engine, referee, agents).
mslsim_add_test_suite(NAME matches_tests
  SOURCES test_corner_benchmark.cpp test_sweep.cpp test_team_file.cpp test_experiment_push_accuracy.cpp test_match_roles.cpp
  LIBS matches)
target_compile_definitions(matches_tests PRIVATE MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")
# Golden log hashes hold for the Release binary they were recorded with (DESIGN §3: the same
# binary, config and seed); the sanitizer build (.ci/run) skips this label.
mslsim_add_test_suite(NAME regression_tests
  SOURCES test_regression_matches.cpp
  LIBS matches)
target_compile_definitions(regression_tests PRIVATE MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}"
  MSLSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Heavy statistics (label heavy_tests): the default step against a 1 ms step.
mslsim_add_test_suite(NAME heavy_tests
  SOURCES test_step_agreement.cpp
  LIBS matches)

# The batch ledger: the library (SQLite opened directly, as a user's sqlite3 sees the file) and
# the command line killed and resumed; the longer kill runs carry the label heavy.
mslsim_add_test_suite(NAME ledger_tests SOURCES test_ledger.cpp LIBS matches SQLite::SQLite3)
target_compile_definitions(ledger_tests PRIVATE MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")
foreach(suite ledger_cli_tests heavy_ledger_cli_tests)
  mslsim_add_test_suite(NAME ${suite} SOURCES test_ledger_cli.cpp LIBS matches SQLite::SQLite3)
  add_dependencies(${suite} mslsim)
  target_compile_definitions(${suite} PRIVATE MSLSIM_BINARY="$<TARGET_FILE:mslsim>"
    MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")
endforeach()
target_compile_definitions(heavy_ledger_cli_tests PRIVATE MSLSIM_LEDGER_HEAVY=1)
