mslsim_add_test_suite(NAME strategy_tests
  SOURCES
    test_impact_model.cpp
    test_push_solver.cpp
    test_time_velocity_planner.cpp
    test_trajectory_planners.cpp
    test_ball_prediction.cpp
    test_mu_field.cpp
    test_push_ranking.cpp
    test_wrap_angle.cpp
    test_lob_flight.cpp
  LIBS strategy)
