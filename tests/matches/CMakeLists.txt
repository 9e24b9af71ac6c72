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

# The tournament: ratings, KPIs, standings, the ledger's games table, and short round robins.
mslsim_add_test_suite(NAME tournament_tests
  SOURCES test_rating.cpp test_kpi.cpp test_tournament_standings.cpp test_tournament.cpp
  LIBS matches SQLite::SQLite3)
target_compile_definitions(tournament_tests PRIVATE MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")
