mslsim_add_test_suite(NAME config_tests
  SOURCES test_config.cpp test_match_log.cpp test_statistics.cpp
  LIBS matches)
target_compile_definitions(config_tests PRIVATE MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")
