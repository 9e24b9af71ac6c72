// The team's motion layer (thesis §2.2.1): each robot's intent's goal to a drive command
// (agents/motion.h) with the goal-area rule and, while positioning, the placed ball's zone as an
// obstacle; between strategy ticks the held goals are driven from each robot's own pose brought
// to now. It owns what the team shows and sends: each robot's status and command, and the log's
// push plans of the pushes that start (docs/design.md §5c).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "agents/agents.h"
#include "agents/game_phase.h"
#include "agents/robot_intent.h"
#include "agents/role_assignment.h"
#include "agents/scene.h"
#include "agents/skill_selector.h"
#include "agents/team_frame.h"
#include "agents/world_model.h"

namespace mslsim::agents {

// A push's plan in the global frame (the log's push_plan): phi_s turns with the frame.
PushPlanEvent push_plan_event(double t, int id, ActionKind action, const PlannedPush& planned,
                              const TeamFrame& frame);

// A role or action change for the decision log (docs/design.md §5), with the rankings of `choice`.
DecisionEvent decision_event(DecisionEvent::Kind kind, double t, int id, std::string_view from,
                             std::string_view to, const SkillChoice* choice);

class TeamMotion {
 public:
  TeamMotion(const AgentParams& p, const FieldGeometry& field, const TeamFrame& frame);

  // A strategy tick begins: no push plan logged yet.
  void begin_tick() { push_plans_.clear(); }
  // Between strategy ticks: every robot in play and not standing still drives its held goal,
  // and an armed shot (MotionGoal::kick_armed) fires once aimed. The robots (bit id - 1) whose
  // shot it fired.
  std::uint8_t hold(double t, std::array<WorldModel, kRobotsPerTeam>& wm,
                    std::array<Scene, kRobotsPerTeam>& scenes,
                    const std::array<RobotIntent, kRobotsPerTeam>& intents, const GamePhase& game,
                    int taker);

  // The robot's status and command of a strategy tick; a push that starts logs its plan. What
  // it did before, when its action changed (or `choice` changed), for the decision log.
  struct Change {
    ActionKind from = ActionKind::Idle;
  };
  std::optional<Change> drive(double t, int id, const RobotIntent& in, const Scene& s,
                              const GamePhase& game, int taker, std::optional<Role> role,
                              std::optional<Skill> skill);
  // Out of play: status and command cleared; the role it had, if any (for the decision log).
  std::optional<Role> set_inactive(int i);
  // A deliberation's commands: every robot in play drives its intent, the others are set out
  // of play; the role and action changes go to `events` (the decision log).
  void drive_team(double t, const std::array<RobotIntent, kRobotsPerTeam>& intents,
                  const std::array<Scene, kRobotsPerTeam>& scenes,
                  const std::array<bool, kRobotsPerTeam>& active, const GamePhase& game, int taker,
                  const RoleTable& roles,
                  const std::array<SkillSelector, kRobotsPerTeam>& selectors,
                  std::vector<DecisionEvent>& events);
  // Robot i (0-based) out of play, its lost role logged.
  void retire(double t, int i, std::vector<DecisionEvent>& events);

  const std::array<RobotStatus, kRobotsPerTeam>& status() const { return status_; }
  const std::array<DriveCommand, kRobotsPerTeam>& commands() const { return cmd_; }
  std::span<const PushPlanEvent> push_plans() const { return push_plans_; }

 private:
  DriveCommand command(int id, const RobotIntent& in, const Scene& s, const GamePhase& game,
                       int taker);

  const AgentParams* p_;
  const FieldGeometry* field_;
  const TeamFrame* frame_;
  std::array<RobotStatus, kRobotsPerTeam> status_{};
  std::array<DriveCommand, kRobotsPerTeam> cmd_{};
  std::vector<PushPlanEvent> push_plans_;
  std::vector<strategy::Circle> zone_obstacles_;  // scratch: obstacles plus the set-piece zone
};

}  // namespace mslsim::agents
