# The command line as a user meets it: exit codes, messages, outputs.
mslsim_add_test_suite(NAME cli_tests SOURCES test_cli.cpp test_cli_tournament.cpp LIBS matches)
add_dependencies(cli_tests mslsim)
target_compile_definitions(cli_tests PRIVATE MSLSIM_BINARY="$<TARGET_FILE:mslsim>"
  MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")
