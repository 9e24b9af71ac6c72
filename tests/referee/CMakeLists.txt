# referee_tests: every rule on a hand-built situation and its mirror (pure functions and the
# game state machine on value inputs), plus scripted matches with a real engine::World.
set(REFEREE_TEST_SOURCES
  test_field_regions.cpp
  test_restart_placement.cpp
  test_goal_validity.cpp
  test_set_piece_distances.cpp
  test_ball_handling_fouls.cpp
  test_game_state.cpp
  test_referee_properties.cpp
  test_referee_world.cpp)
mslsim_add_test_suite(NAME referee_tests SOURCES ${REFEREE_TEST_SOURCES} LIBS referee)
if(TARGET engine)
  target_compile_definitions(referee_tests PRIVATE MSLSIM_HAVE_ENGINE=1)
endif()
# The referee.* keys through the configuration mechanism (matches/config/referee_params.cpp).
if(TARGET matches)
  target_sources(referee_tests PRIVATE test_referee_params.cpp)
  target_link_libraries(referee_tests PRIVATE matches)
endif()
