# engine_tests link the engine and the configuration only: engine_params.cpp is compiled in
# directly, so the suite does not wait on the other libraries of `matches`.
set(_box2d_override_tests "")
if(MSLSIM_BOX2D_OVERRIDES)
  # The overrides' own tests (engine/box2d_overrides/README.md): only where they are built.
  set(_box2d_override_tests
    test_box2d_timer.cpp
    test_box2d_fixture_boxes.cpp
    test_box2d_time_of_impact.cpp
    test_box2d_collide.cpp
    test_box2d_overrides_reached.cpp)
endif()
mslsim_add_test_suite(NAME engine_tests
  SOURCES
    test_world_setup.cpp
    test_ball_rolling.cpp
    test_lob.cpp
    test_housing_contact.cpp
    test_ball_impacts.cpp
    test_ball_handler.cpp
    test_drive_limits.cpp
    test_robot_contacts.cpp
    test_robot_clearance.cpp
    test_goals_lines.cpp
    test_sensors.cpp
    test_random_stream.cpp
    test_heading_wrap.cpp
    test_determinism.cpp
    test_engine_params.cpp
    ${_box2d_override_tests}
    ${PROJECT_SOURCE_DIR}/matches/config/engine_params.cpp
  LIBS engine box2d_overrides mslsim_config box2d::box2d)
