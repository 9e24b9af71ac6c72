#include "agents/team_motion.h"

#include <cmath>
#include <numbers>

#include "agents/housing.h"
#include "agents/rule_keeping.h"

namespace mslsim::agents {

PushPlanEvent push_plan_event(double t, int id, ActionKind action, const PlannedPush& planned,
                              const TeamFrame& frame) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double phi = frame.flipped() ? planned.phi_s + std::numbers::pi : planned.phi_s;
  phi = std::fmod(phi, kTwoPi);
  if (phi < 0.0) phi += kTwoPi;
  return {.t = t,
          .id = id,
          .action = action,
          .poi = frame.to_global(planned.poi),
          .phi_s = phi,
          .target = frame.to_global(planned.target),
          .v1 = frame.to_global(planned.v1),
          .vr = frame.to_global(planned.vr),
          .v2 = frame.to_global(planned.v2),
          .t_ball_to_poi = planned.t_ball_to_poi,
          .face = housing_face(planned.surface)};
}

DecisionEvent decision_event(DecisionEvent::Kind kind, double t, int id, std::string_view from,
                             std::string_view to, const SkillChoice* choice) {
  return {.kind = kind,
          .t = t,
          .id = id,
          .from = from,
          .to = to,
          .has_rankings = choice != nullptr,
          .rankings = choice ? choice->rankings : SkillValues{},
          .weighted = choice ? choice->weighted : SkillValues{}};
}

TeamMotion::TeamMotion(const AgentParams& p, const FieldGeometry& field, const TeamFrame& frame)
    : p_(&p), field_(&field), frame_(&frame) {
  push_plans_.reserve(kRobotsPerTeam);
  zone_obstacles_.reserve(2 * kRobotsPerTeam + 1);
}

// Between strategy ticks (agents.rates.strategy_hz below the match tick): the motion layer
// alone, at every tick, drives each robot's held goal from its own pose brought to now
// (thesis §2.2.1: motion runs faster than the decisions it executes).
std::uint8_t TeamMotion::hold(double t, std::array<WorldModel, kRobotsPerTeam>& wm,
                              std::array<Scene, kRobotsPerTeam>& scenes,
                              const std::array<RobotIntent, kRobotsPerTeam>& intents,
                              const GamePhase& game, int taker) {
  std::uint8_t fired = 0;
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    if (!status_[i].active || intents[i].stop) continue;
    wm[i].advance_self(t);
    scenes[i].self = {wm[i].self_pos(), wm[i].self_vel(), wm[i].self_theta(), wm[i].has_ball()};
    if (armed_shot_fires(intents[i].goal, scenes[i].self, p_->kick)) {
      RobotIntent shot = intents[i];
      shot.goal.kick = true;
      cmd_[i] = command(i + 1, shot, scenes[i], game, taker);
      fired = static_cast<std::uint8_t>(fired | (1u << i));
      continue;
    }
    cmd_[i] = command(i + 1, intents[i], scenes[i], game, taker);
  }
  return fired;
}

std::optional<TeamMotion::Change> TeamMotion::drive(double t, int id, const RobotIntent& in,
                                                    const Scene& s, const GamePhase& game,
                                                    int taker, std::optional<Role> role,
                                                    std::optional<Skill> skill) {
  const int i = id - 1;
  if (is_push_action(in.action) && !is_push_action(status_[i].action) && in.push_plan)
    push_plans_.push_back(push_plan_event(t, id, in.action, *in.push_plan, *frame_));
  const DriveCommand c = in.stop ? DriveCommand{} : command(id, in, s, game, taker);
  const SkillChoice* choice = in.stop || !in.choice ? nullptr : &*in.choice;
  std::optional<Change> changed;
  if (status_[i].action != in.action || (choice && choice->changed))
    changed = Change{status_[i].action};
  status_[i].active = true;
  status_[i].role = role;
  status_[i].action = in.action;
  status_[i].skill = skill;
  cmd_[i] = c;
  return changed;
}

std::optional<Role> TeamMotion::set_inactive(int i) {
  const std::optional<Role> had = status_[i].role;
  status_[i] = {};
  cmd_[i] = {};
  return had;
}

// The motion layer for robot id: its intent's goal to a drive command, and the status target.
DriveCommand TeamMotion::command(int id, const RobotIntent& in, const Scene& s,
                                 const GamePhase& game, int taker) {
  const AgentParams& p = *p_;
  MotionGoal goal = in.goal;
  goal.target = goal_area_target(goal, *field_, p.motion);
  // While positioning, the zone round the placed ball is an obstacle too (the taker's aside).
  std::span<const strategy::Circle> obstacles = s.obstacles;
  if (positions_for_set_piece(in.action, game.phase)) {
    zone_obstacles_.assign(s.obstacles.begin(), s.obstacles.end());
    if (id != taker)
      zone_obstacles_.push_back(
          set_piece_zone(game.live_ball, keep_distance(game.set_piece, p.set_play), p));
    obstacles = zone_obstacles_;
  }
  const DriveCommand c =
      agents::drive(goal, s.self, obstacles, p.motion, p.robot, *field_, s.obstacle_vel);
  RobotStatus& st = status_[id - 1];
  st.target = frame_->to_global(goal.velocity_mode ? V2(s.self.pos + goal.velocity) : goal.target);
  st.target_heading = frame_->heading_to_global(goal.heading);
  return c;
}

void TeamMotion::drive_team(double t, const std::array<RobotIntent, kRobotsPerTeam>& intents,
                            const std::array<Scene, kRobotsPerTeam>& scenes,
                            const std::array<bool, kRobotsPerTeam>& active, const GamePhase& game,
                            int taker, const RoleTable& roles,
                            const std::array<SkillSelector, kRobotsPerTeam>& selectors,
                            std::vector<DecisionEvent>& events) {
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    if (!active[i]) {
      retire(t, i, events);
      continue;
    }
    const RobotIntent& in = intents[i];
    if (const std::optional<Change> changed =
            drive(t, i + 1, in, scenes[i], game, taker, roles[i], selectors[i].current()))
      events.push_back(decision_event(DecisionEvent::Kind::Action, t, i + 1,
                                      to_string(changed->from), to_string(in.action),
                                      in.stop || !in.choice ? nullptr : &*in.choice));
  }
}

void TeamMotion::retire(double t, int i, std::vector<DecisionEvent>& events) {
  if (const std::optional<Role> had = set_inactive(i))
    events.push_back(
        decision_event(DecisionEvent::Kind::Role, t, i + 1, to_string(*had), "", nullptr));
}

}  // namespace mslsim::agents
