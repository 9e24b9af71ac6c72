include(GoogleTest)

# One GoogleTest executable per library folder; each test case is one ctest test.
# Usage: mslsim_add_test_suite(NAME engine_tests SOURCES a.cpp b.cpp LIBS engine)
function(mslsim_add_test_suite)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main mslsim_flags)
  target_include_directories(${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR})
  gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${ARG_NAME})
endfunction()

add_subdirectory(messages)
add_subdirectory(engine)
add_subdirectory(strategy)
add_subdirectory(referee)
add_subdirectory(agents)
add_subdirectory(matches)
add_subdirectory(tools)
