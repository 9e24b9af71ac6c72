mslsim_add_test_suite(NAME engine_tests
  SOURCES
    test_ball_rolling.cpp
    test_lob.cpp
    test_impact.cpp
    test_ball_handler.cpp
    test_drive_limits.cpp
    test_determinism.cpp
    test_goals_lines.cpp
    test_sensors.cpp
    test_experiment_cor.cpp
  LIBS engine matches)
