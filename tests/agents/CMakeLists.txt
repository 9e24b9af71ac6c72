mslsim_add_test_suite(NAME agents_tests
  SOURCES
    test_team_frame.cpp
    test_ball_filter.cpp
    test_world_model.cpp
    test_role_assignment.cpp
    test_skill_selector.cpp
    test_agent_params.cpp
    test_motion.cpp
    ${PROJECT_SOURCE_DIR}/matches/agent_params.cpp
  LIBS agents mslsim_config)
