#include "agents/role_behaviours.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "agents/ball_actions.h"
#include "agents/game_phase.h"
#include "agents/penalty_area_rule.h"
#include "agents/push_play.h"
#include "agents/skill_rankings.h"

namespace mslsim::agents {

bool keeper_takes_ball(const Scene& s) {
  const AgentParams& p = *s.params;
  const FieldGeometry& field = *s.field;
  if (!s.ball.valid || s.ball.vel.norm() >= p.kick.detect_speed) return false;
  const V2 b = s.ball.pos;
  if (std::abs(b.x()) > 0.5 * field.penalty_area_width ||
      b.y() > -field.half_length() + field.penalty_area_depth)
    return false;
  const double mine = (b - s.self.pos).norm();
  for (const RobotTrack& m : s.mates)
    if (m.valid && m.id != s.self_id && (b - m.pos).norm() < mine) return false;
  for (const strategy::Circle& o : s.opponents)
    if ((b - o.centre).norm() < mine) return false;
  return true;
}

namespace {
BehaviourStep keeper_clear(const Scene& s) {
  const int mate = best_pass_target(s, s.self_id);
  if (mate != 0) {
    const V2 to = s.mates[mate - 1].pos;
    const double d = (to - s.self.pos).norm();
    return {ActionKind::Pass, aim_and_kick(s, to, pass_kick_speed(s, d), 0.0)};
  }
  const double speed = s.params->kick.shoot_speed;
  return {ActionKind::Shoot, arm_shot(aim_and_kick(s, s.opp_goal(), speed, 0.0), s, speed, 0.0)};
}
}  // namespace

KeeperStep keeper_step(const Scene& s, const KeeperSave& save, ActionKind previous, double t) {
  if (s.self.has_ball) return {keeper_clear(s), save};
  if (keeper_takes_ball(s)) return {{ActionKind::InterceptBall, intercept_ball_goal(s)}, save};
  KeeperStep out{goalkeeper_step(s), save};
  if (out.step.action == ActionKind::KeeperSave) {
    out.save = {t, out.step.goal};
  } else if (previous == ActionKind::KeeperSave && t - save.held < s.params->roles.action_hold) {
    out.step.goal = save.goal;
    if (s.ball.valid) out.step.goal.heading = heading_to(out.step.goal.target, s.ball.pos);
    out.step.action = ActionKind::KeeperSave;
  }
  return out;
}

void Goalkeeper::reset(const PhaseEvent& e) {
  if (e.change == PhaseChange::Stopped || e.change == PhaseChange::Halted ||
      e.change == PhaseChange::SetPieceGiven)
    save_ = {};
}

PartTick<BehaviourStep> Goalkeeper::tick(const Scene& s, ActionKind previous, double t) {
  const KeeperStep k = keeper_step(s, save_[s.self_id - 1], previous, t);
  save_[s.self_id - 1] = k.save;
  PartTick<BehaviourStep> out;
  out.intent = k.step;
  out.diag.robot = s.self_id;
  out.diag.decided = to_string(k.step.action);
  return out;
}

bool shot_on_own_goal(const Scene& s) {
  const AgentParams& p = *s.params;
  if (!s.ball.valid) return false;
  const V2 v = s.ball.vel;
  if (v.y() >= 0.0 || v.norm() < p.goalkeeper.shot_min_speed) return false;
  const double goal_y = -s.field->half_length();
  const double t_line = (goal_y - s.ball.pos.y()) / v.y();  // straight line, time-free geometry
  const double x = s.ball.pos.x() + v.x() * t_line;
  const double reach = strategy::ball_stop_distance(s.ball_motion(), s.ball_belief());
  const double to_line = std::abs(t_line) * v.norm();
  return std::abs(x) <= 0.5 * s.field->goal_width + p.robot.ball_radius && reach >= to_line;
}

BehaviourStep goalkeeper_step(const Scene& s) {
  const AgentParams& p = *s.params;
  const FieldGeometry& f = *s.field;
  BehaviourStep out;
  out.action = ActionKind::KeeperCover;
  const double line_y = -f.half_length() + p.goalkeeper.line_depth;
  const double max_x = p.goalkeeper.cover_fraction * 0.5 * f.goal_width;
  V2 ball = s.ball.valid ? s.ball.pos : V2(0.0, 0.0);
  double x = 0.0;
  if (s.ball.valid && shot_on_own_goal(s)) {
    // Where the shot crosses the keeper's line.
    const V2 v = s.ball.vel;
    x = s.ball.pos.x() + v.x() * (line_y - s.ball.pos.y()) / v.y();
    out.action = ActionKind::KeeperSave;
    out.goal.speed_limit = p.robot.max_speed;
  } else {
    // On the line from the ball to the goal centre.
    const V2 goal = s.own_goal();
    const double dy = ball.y() - goal.y();
    x = dy > 0.0 ? goal.x() + (ball.x() - goal.x()) * (line_y - goal.y()) / dy : 0.0;
  }
  // A save may reach a little further than the cover does: to the posts.
  const double limit = out.action == ActionKind::KeeperSave ? 0.5 * f.goal_width : max_x;
  x = std::clamp(x, -limit, limit);
  out.goal.target = V2(x, line_y);
  out.goal.heading = heading_to(out.goal.target, ball);
  out.goal.avoid_obstacles = false;
  return out;
}

namespace {
// Where the ray from `from` along the unit vector `u` leaves the guarded area (from inside it).
double exit_distance(const GuardedArea& a, const V2& from, const V2& u) {
  double d = std::numeric_limits<double>::infinity();
  if (u.y() > 0.0) d = std::min(d, (a.front_y - from.y()) / u.y());
  if (u.x() != 0.0)
    d = std::min(d, (a.half_width - from.x() * (u.x() > 0.0 ? 1.0 : -1.0)) / std::abs(u.x()));
  return d;
}
GuardedArea own_area(const Scene& s) {
  return guarded_area(*s.field, s.params->defence.area_margin);
}
}  // namespace

V2 block_spot(const Scene& s) {
  const V2 goal = s.own_goal();
  const V2 ball = s.ball.valid ? s.ball.pos : V2(0.0, 0.0);
  const V2 d = ball - goal;
  const double len = d.norm();
  const double dist = std::min(s.params->defence.block_dist, 0.5 * len);
  if (len <= 0.0) return goal + V2(0.0, dist);
  const V2 u = d / len;
  const V2 spot = goal + u * dist;
  // Outside the own penalty area when the ball leaves room for it (docs/design.md §3b: one field
  // robot in the area, better the ball chaser or a marker): further out on the same line, at the
  // area's edge, no nearer to the ball than the marking distance.
  const GuardedArea area = own_area(s);
  if (!inside(area, spot)) return spot;
  const double exit = exit_distance(area, goal, u);
  if (exit > len - s.params->defence.mark_dist) return spot;
  return nearest_outside(area, goal + u * exit);
}

BehaviourStep defender_block_step(const Scene& s) {
  BehaviourStep out;
  out.action = ActionKind::DefendBlock;
  out.goal.target = block_spot(s);
  out.goal.heading = heading_to(out.goal.target, s.ball.valid ? s.ball.pos : V2(0.0, 0.0));
  return out;
}

V2 mark_spot(const Scene& s, int k) {
  const V2 goal = s.own_goal();
  const V2 ball = s.ball.valid ? s.ball.pos : V2(0.0, 0.0);
  // Opponents by distance to our goal, the one nearest the ball (its carrier) left out.
  std::array<const strategy::Circle*, 16> list{};
  int n = 0;
  int carrier = -1;
  double nearest_ball = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(s.opponents.size()) && i < 16; ++i) {
    const double d = (s.opponents[i].centre - ball).norm();
    if (d < nearest_ball) {
      nearest_ball = d;
      carrier = i;
    }
  }
  for (int i = 0; i < static_cast<int>(s.opponents.size()) && i < 16; ++i)
    if (i != carrier) list[n++] = &s.opponents[i];
  std::sort(list.begin(), list.begin() + n,
            [&](const strategy::Circle* a, const strategy::Circle* b) {
              return (a->centre - goal).norm() < (b->centre - goal).norm();
            });
  if (k >= n) {
    // Nobody to mark: a side spot between ball and goal, outside the own penalty area.
    const double side = k == 0 ? -1.0 : 1.0;
    return nearest_outside(own_area(s),
                           block_spot(s) + V2(side * s.params->defence.mark_dist, 0.0));
  }
  const V2 opp = list[k]->centre;
  const V2 d = goal - opp;
  const double len = d.norm();
  const V2 spot = len > 0.0 ? V2(opp + d / len * s.params->defence.mark_dist) : opp;
  // One field robot may be in the own penalty area (docs/design.md §3b): the marker of the most
  // dangerous opponent follows it in; the second marker waits at the area's edge.
  return k == 0 ? spot : nearest_outside(own_area(s), spot);
}

BehaviourStep defender_mark_step(const Scene& s, int k) {
  BehaviourStep out;
  out.action = ActionKind::DefendMark;
  out.goal.target = mark_spot(s, k);
  out.goal.heading = heading_to(out.goal.target, s.ball.valid ? s.ball.pos : V2(0.0, 0.0));
  return out;
}

strategy::MuField assist_field(const Scene& s) {
  const AssistFieldParams& m = s.params->mufield;
  strategy::MuField field;
  strategy::MuFunction goal;
  goal.kind = strategy::MuKind::RampNear;
  goal.beta = m.goal_weight;
  goal.a = s.opp_goal();
  goal.r0 = 0.0;
  goal.r1 = m.goal_zero_at;
  field.sub_fields.push_back(goal);
  for (const strategy::Circle& o : s.opponents) {
    strategy::MuFunction bell;
    bell.kind = strategy::MuKind::GaussianBell;
    bell.beta = -m.opponent_weight;
    bell.a = o.centre;
    bell.sigma = m.opponent_sigma;
    field.sub_fields.push_back(bell);
  }
  if (s.ball.valid) {
    strategy::MuFunction sight;
    sight.kind = strategy::MuKind::LineOfSight;
    sight.beta = m.sight_weight;
    sight.a = s.ball.pos;
    sight.blockers = s.opponents;
    field.sub_fields.push_back(sight);
    strategy::MuFunction away;
    away.kind = strategy::MuKind::RampFar;
    away.beta = m.ball_dist_weight;
    away.a = s.ball.pos;
    away.r0 = 0.0;
    away.r1 = m.ball_dist_min;
    field.sub_fields.push_back(away);
    // Not in the ball holder's way to the goal: a housing there blocks the shot.
    strategy::MuFunction lane;
    lane.kind = strategy::MuKind::LineDistance;
    lane.beta = -m.shot_lane_weight;
    lane.a = s.ball.pos;
    lane.b = s.opp_goal();
    lane.r0 = s.params->robot.radius + s.params->robot.ball_radius;
    lane.r1 = lane.r0 + m.shot_lane_width;
    field.sub_fields.push_back(lane);
  }
  strategy::MuFunction goal_sight;
  goal_sight.kind = strategy::MuKind::LineOfSight;
  goal_sight.beta = m.goal_sight_weight;
  goal_sight.a = s.opp_goal();
  goal_sight.blockers = s.opponents;
  field.sub_fields.push_back(goal_sight);
  return field;
}

V2 assist_spot(const Scene& s) {
  const strategy::MuField field = assist_field(s);
  strategy::FieldGrid grid;
  const double margin = s.params->robot.radius;
  grid.x_min = -s.field->half_width() + margin;
  grid.x_max = s.field->half_width() - margin;
  grid.y_min = 0.0;                                                         // the opponent half
  grid.y_max = s.field->half_length() - s.field->goal_area_depth - margin;  // out of the goal area
  grid.nx = s.params->mufield.grid_nx;
  grid.ny = s.params->mufield.grid_ny;
  const Eigen::ArrayXXd values = strategy::evaluate_grid(field, grid);
  const auto maxima = strategy::grid_maxima(values, grid, 1);
  if (maxima.empty()) return {0.0, 0.5 * s.field->half_length()};
  return maxima.front().pos;
}

BehaviourStep field_role_step(Role role, const Scene& s, const AssistSpot& assist) {
  switch (role) {
    case Role::DefenderMain: return defender_block_step(s);
    case Role::DefenderAssist: return defender_mark_step(s, 0);
    case Role::DefenderAssist2: return defender_mark_step(s, 1);
    case Role::AttackerAssist: {
      BehaviourStep b{ActionKind::AssistPosition, MotionGoal{}};
      b.goal.target = assist.get();
      b.goal.heading = heading_to(assist.get(), s.ball.valid ? s.ball.pos : V2::Zero());
      return b;
    }
    case Role::Goalkeeper:
    case Role::AttackerMain: break;
  }
  return {ActionKind::Stop, MotionGoal{}};
}

}  // namespace mslsim::agents
