// Shared builders for the referee tests: rulebook parameters, hand-built robots, states and
// events, and the mirror of a situation (the field turned by pi and the teams swapped), so that
// every rule is checked for both teams on both sides of the field.
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/engine.h"
#include "referee/referee.h"
#include "referee/rules.h"

namespace mslsim::referee::test {

constexpr double kBallRadius = 0.11;  // FIFA size 5 (docs/design.md §3)

// The rulebook values of docs/design.md §3b and the referee.json defaults, written out
// independently.
inline RefereeParams rule_params() {
  RefereeParams p;
  p.half_duration = 900.0;
  p.half_time_break = 2.0;
  p.first_kickoff = Team::Home;
  p.stop_duration = 1.0;
  p.positioning_min_time = 0.5;
  p.positioning_time = 10.0;
  p.placement_tolerance = 0.1;
  p.placed_speed = 0.2;
  p.placed_hold = 0.25;
  p.opponent_distance = 3.0;
  p.teammate_distance = 2.0;
  p.dropped_ball_distance = 1.0;
  p.in_play_distance = 0.5;
  p.kick_limit = 7.0;
  p.stuck_time = 10.0;
  p.stuck_distance = 0.5;
  p.max_intrusion_fraction = 1.0 / 3.0;
  p.max_dribble_distance = 3.0;
  p.max_backward_dribble = 2.0;
  p.max_hold_still_time = 1.0;
  p.still_speed = 0.1;
  p.still_omega = 0.2;
  p.charging_closing_speed = 1.5;
  p.area_violation_time = 1.0;
  p.restart_spot_x = 3.5;
  p.corner_ball_inset = 0.25;
  p.goalkeeper_id = 1;
  return p;
}

// A situation described for the home team attacking +y; mirrored, every point is turned by pi
// about the centre spot and every team swapped, so the same rule applies to the other team on
// the other side of the field.
struct Side {
  bool mirrored = false;
  Vec2 p(double x, double y) const { return mirrored ? Vec2{-x, -y} : Vec2{x, y}; }
  Team t(Team team) const { return mirrored ? other(team) : team; }
  double heading(double theta) const { return mirrored ? theta + 3.141592653589793 : theta; }
  double vx(double v) const { return mirrored ? -v : v; }
};

inline std::string side_name(const testing::TestParamInfo<Side>& info) {
  return info.param.mirrored ? "mirrored" : "as_built";
}

inline engine::RobotState robot(Team team, int id, Vec2 at, double theta = 0.0, Vec2 v = {},
                                bool has_ball = false) {
  engine::RobotState r;
  r.team = team;
  r.id = id;
  r.x = at.x;
  r.y = at.y;
  r.theta = theta;
  r.vx = v.x;
  r.vy = v.y;
  r.has_ball = has_ball;
  return r;
}

// Ten robots far from the centre and from every area, each in its own half, ordered home 1..5
// then away 1..5 as the engine orders them; moved individually by the tests.
inline std::vector<engine::RobotState> spread_robots(const Side& s) {
  std::vector<engine::RobotState> rs;
  const double xs[5] = {-6.0, -3.0, 0.0, 3.0, 6.0};
  for (int id = 1; id <= 5; ++id) rs.push_back(robot(Team::Home, id, {xs[id - 1], -5.0}));
  for (int id = 1; id <= 5; ++id) rs.push_back(robot(Team::Away, id, {xs[id - 1], 5.0}));
  // The mirror of home robot i at (x, -5) is away robot i at (-x, 5): with the teams swapped,
  // only x changes sign.
  if (s.mirrored) {
    for (auto& r : rs) r.x = -r.x;
  }
  return rs;
}

inline engine::RobotState& find(std::vector<engine::RobotState>& rs, Team team, int id) {
  for (auto& r : rs) {
    if (r.team == team && r.id == id) return r;
  }
  throw std::logic_error("no such robot");
}

inline engine::WorldState state(double t, Vec2 ball, std::vector<engine::RobotState> robots) {
  engine::WorldState s;
  s.t = t;
  s.ball.x = ball.x;
  s.ball.y = ball.y;
  s.robots = std::move(robots);
  return s;
}

inline engine::Event touch(double t, Team team, int id, Vec2 ball,
                           engine::TouchHow how = engine::TouchHow::Kick) {
  engine::Event e;
  e.kind = engine::EventKind::Touch;
  e.t = t;
  e.team = team;
  e.id = id;
  e.how = how;
  e.x = ball.x;
  e.y = ball.y;
  return e;
}

inline engine::Event line_crossed(double t, engine::Line line, Vec2 at, double z = 0.0) {
  engine::Event e;
  e.kind = engine::EventKind::LineCrossed;
  e.t = t;
  e.line = line;
  e.x = at.x;
  e.y = at.y;
  e.z = z;
  return e;
}

inline engine::Event goal_entered(double t, Vec2 at, double z = 0.0) {
  engine::Event e = line_crossed(t, engine::Line::Goal, at, z);
  e.kind = engine::EventKind::GoalEntered;
  return e;
}

inline engine::Event contact(double t, Team a, int ida, Team b, int idb, double closing) {
  engine::Event e;
  e.kind = engine::EventKind::RobotContact;
  e.t = t;
  e.team = a;
  e.id = ida;
  e.other_team = b;
  e.other_id = idb;
  e.closing_speed = closing;
  return e;
}

// The events of one kind in a referee output.
inline std::vector<RefereeEvent> of_kind(std::span<const RefereeEvent> evs, RefereeEventKind k) {
  std::vector<RefereeEvent> out;
  for (const auto& e : evs) {
    if (e.kind == k) out.push_back(e);
  }
  return out;
}

inline std::vector<RefboxCommandKind> commands(std::span<const RefereeEvent> evs) {
  std::vector<RefboxCommandKind> out;
  for (const auto& e : evs) {
    if (e.kind == RefereeEventKind::Refbox) out.push_back(e.command.kind);
  }
  return out;
}

}  // namespace mslsim::referee::test
