mslsim_add_test_suite(NAME agents_tests
  SOURCES
    test_team_frame.cpp
    test_ball_filter.cpp
    test_world_model.cpp
    test_role_assignment.cpp
    test_skill_selector.cpp
    test_motion.cpp
    test_push_play.cpp
    test_set_plays.cpp
    test_penalty_area_rule.cpp
    test_goal_area_rule.cpp
    test_pass_lane.cpp
    test_corner_receiver.cpp
    test_corner_decision.cpp
    test_corner_features.cpp
    test_skill_rankings.cpp
    test_ball_actions.cpp
    test_rule_keeping.cpp
    test_game_phase.cpp
    test_team_plan.cpp
    test_restart_taker.cpp
    test_attacker_main.cpp
    test_shot_lane.cpp
    test_scene.cpp
    test_keeper_aim.cpp
    test_keeper_partial.cpp
    test_run_up.cpp
    test_first_time_shot.cpp
    test_turn_away.cpp
    test_team_roles.cpp
    test_deliberation.cpp
    test_role_behaviours.cpp
    test_team_agent.cpp
    test_parts.cpp
    ${PROJECT_SOURCE_DIR}/matches/config/agent_params.cpp
    ${PROJECT_SOURCE_DIR}/matches/config/corner_model_file.cpp
  LIBS agents mslsim_config)

# Scenario tests with the engine and the referee (their own small match loop).
if(TARGET engine AND TARGET referee)
  mslsim_add_test_suite(NAME agents_scenario_tests
    SOURCES test_scenarios.cpp
    LIBS agents engine referee matches)
endif()
