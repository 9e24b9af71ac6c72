# The command line as a user meets it: exit codes, messages, outputs.
mslsim_add_test_suite(NAME cli_tests SOURCES test_cli.cpp test_viewing_cli.cpp LIBS matches)
add_dependencies(cli_tests mslsim)
target_compile_definitions(cli_tests PRIVATE MSLSIM_BINARY="$<TARGET_FILE:mslsim>"
  MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")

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
mslsim_add_test_suite(NAME pictures_tests SOURCES test_pictures.cpp LIBS mslsim_pictures)
target_compile_definitions(pictures_tests PRIVATE MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")
