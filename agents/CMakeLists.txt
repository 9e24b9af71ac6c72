# agents: the robot brains (docs/design.md §1). Links strategy and messages only, never engine/referee.
add_library(agents STATIC
  ball_filter.cpp
  bdf_estimator.cpp
  world_model.cpp
  role_assignment.cpp
  skill_selector.cpp
  motion.cpp
  scene.cpp
  skill_rankings.cpp
  push_play.cpp
  keeper_aim.cpp
  keeper_partial.cpp
  run_up.cpp
  first_time_shot.cpp
  turn_away.cpp
  role_behaviours.cpp
  penalty_area_rule.cpp
  goal_area_rule.cpp
  set_plays.cpp
  shot_lane.cpp
  pass_lane.cpp
  ball_actions.cpp
  housing.cpp
  rule_keeping.cpp
  corner_decision.cpp
  corner_features.cpp
  corner_model.cpp
  game_phase.cpp
  team_plan.cpp
  team_roles.cpp
  restart_taker.cpp
  corner_receiver.cpp
  corner_play.cpp
  set_play_intent.cpp
  attacker_main.cpp
  deliberation.cpp
  agents.cpp
  team_sensing.cpp
  team_motion.cpp
  team_belief.cpp
  team_agent.cpp
)
target_include_directories(agents PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(agents PUBLIC strategy messages PRIVATE mslsim_flags)
