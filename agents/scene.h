// One robot's view of the situation for one strategy tick, in its team frame: built from its
// worldmodel once per tick, read (const) by every ranking, behaviour and action.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "agents/motion.h"
#include "agents/params.h"
#include "agents/team_frame.h"
#include "agents/world_model.h"
#include "messages/field_geometry.h"
#include "strategy/strategy.h"

namespace mslsim::agents {

struct Scene {
  double t = 0.0;
  double command_period =
      0.0;  // s a command of this tick holds (until the next strategy tick); 0 = unknown
  const FieldGeometry* field = nullptr;
  const AgentParams* params = nullptr;
  int self_id = 0;
  SelfState self;
  BallBelief ball;
  double bdf = 0.0;
  std::array<RobotTrack, kRobotsPerTeam> mates{};
  std::vector<strategy::Circle> opponents;  // housings of the opponents seen
  std::vector<strategy::Circle> obstacles;  // everyone but self (for motion), brought to now
  std::vector<V2> obstacle_vel;             // their velocities, in the same order

  V2 opp_goal() const { return {0.0, field->half_length()}; }
  V2 own_goal() const { return {0.0, -field->half_length()}; }
  strategy::BallBelief ball_belief() const {
    strategy::BallBelief b;
    b.bdf = bdf;
    return b;
  }
  strategy::BallMotion ball_motion() const {
    strategy::BallMotion m;
    m.pos = ball.pos;
    m.vel = ball.vel;
    return m;
  }
};

// Fill `scene` from a worldmodel (reuses the vectors' storage: no allocation once warm).
void build_scene(Scene& scene, const WorldModel& wm, double t, const AgentParams& params,
                 const FieldGeometry& field);

// The segment from -> to is free of the given circles for a ball (half width = ball radius).
bool lane_free(const V2& from, const V2& to, std::span<const strategy::Circle> obstacles,
               double half_width, double expansion = 0.0);

// The open part of the opponent goal mouth seen from `from`: the fraction of `samples` points
// between the posts with a free line, and the middle of the widest open run (the aim point).
struct GoalView {
  double open_fraction = 0.0;
  V2 aim = V2::Zero();
};
// `shooter_id` (a team-mate's id, 0 = none) does not block either: the pusher standing in its
// push pose ahead of the spot the view is taken from.
GoalView goal_view(const Scene& s, const V2& from, int shooter_id = 0);

}  // namespace mslsim::agents
