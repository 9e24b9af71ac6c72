// A scene on the 2024 field for the corner play's geometry tests, with the parameters the
// hand-worked values assume set explicitly, so that a change of a configuration default does
// not silently change the cases; our corner on the right.
#pragma once

#include <limits>

#include "agents/scene.h"
#include "agents/set_plays.h"

namespace mslsim::agents::test {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct World {
  AgentParams p;
  FieldGeometry f = kFieldMsl2024;
  Scene s;
  World() {
    p.robot.radius = 0.3;
    p.robot.ball_radius = 0.11;
    p.robot.max_speed = 5.0;
    p.robot.max_accel = 2.5;
    p.robot.with_ball_omega = 2.5;
    p.kick.pass_speed_max = 8.0;
    p.push.poi_min_dist = 0.6;
    p.push.poi_max_dist = 2.0;
    p.set_play.distance_margin = 0.3;
    p.set_play.corner_receiver_dist = 3.0;
    p.set_play.corner_receiver_x = 1.0;
    p.set_play.corner_spot_search = 2.5;
    p.set_play.corner_lane_clearance = 0.3;
    p.set_play.corner_spot_grid = 0.5;
    p.set_play.corner_spot_drift_cost = 0.2;
    p.set_play.corner_spot_keep_bonus = 0.1;
    p.set_play.defender_reaction = 0.1;
    p.defence.block_dist = 3.5;
    p.defence.mark_dist = 1.0;
    p.defence.mark_zone = 8.0;
    p.defence.set_piece_man_marking = false;
    p.skill_selector.pass_pressure_time = 1.0;
    s.field = &f;
    s.params = &p;
    s.self_id = 2;
    s.bdf = p.model.bdf;
    for (int i = 0; i < kRobotsPerTeam; ++i) s.mates[i].id = i + 1;
  }
  World(const World&) = delete;  // the scene points into this object
  World& operator=(const World&) = delete;
  void opponent(double x, double y) { s.opponents.push_back({V2(x, y), p.robot.radius}); }
};

// Our corner on the right (team frame: the opponent goal at +y).
inline SetPiece our_corner(double side = 1.0) {
  SetPiece sp;
  sp.kind = RefboxCommandKind::Corner;
  sp.ours = true;
  sp.ball = V2(side * 6.5, 10.5);
  return sp;
}

// In front of the goal area, on the field, outside the team-mate distance (2 m + margin): where
// a corner spot may be.
struct SpotBounds {
  double y_max, x_max, keep;
};
inline SpotBounds spot_bounds(const World& w) {
  return {w.f.half_length() - w.f.goal_area_depth - w.p.robot.radius,
          w.f.half_width() - w.p.robot.radius,
          2.0 + w.p.set_play.distance_margin};  // the rulebook's 2 m
}

}  // namespace mslsim::agents::test
