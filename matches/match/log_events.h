// The JSON of what a match log records (docs/design.md §5, §5c; every field in docs/logs.md):
// frames' ball and robots, and the event lines. The match loop joins what only it knows of both
// sides (a touch's engine contact and the toucher's action; a goal and where the ball's centre
// crossed the line) and hands the parts here; tests and tools use the same functions.
#pragma once

#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "agents/agents.h"
#include "engine/engine.h"
#include "matches/match/goal_line_crossing.h"
#include "referee/referee.h"

namespace mslsim {

nlohmann::json ball_json(const engine::BallState& ball);
nlohmann::json robot_json(const engine::RobotState& robot, const agents::RobotStatus* status);

// A referee decision. A goal has `own_goal` (the scorer, its last toucher, is of the defending
// team) and, given where the ball's centre crossed the goal line, that point's `x`, `y`, `z` and
// time `t_cross` (without one, the ball where the referee saw the whole ball over the line).
nlohmann::json referee_event_json(const referee::RefereeEvent& event,
                                  const std::optional<GoalLineCrossing>& crossing = std::nullopt);

// A touch's `how` in the log: kick and capture as the engine says; a housing contact is "push"
// only when the toucher is doing the push action (agents::is_push_action), else "bounce".
std::string_view logged_touch_how(const engine::Event& touch, bool pushing);
nlohmann::json touch_event_json(const engine::Event& touch, bool pushing);
// A ball-housing impact: `face` (engine::kHousingOutline), the ball's velocity before and after,
// the surface's velocity at the contact and its normal, and the parts of the ball's velocity
// relative to the surface along the normal and the tangent.
nlohmann::json impact_event_json(const engine::Event& impact, bool pushing);

nlohmann::json decision_event_json(Team team, const agents::DecisionEvent& event);
nlohmann::json push_plan_event_json(Team team, const agents::PushPlanEvent& plan);

}  // namespace mslsim
