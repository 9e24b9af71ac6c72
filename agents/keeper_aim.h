// The push's aim past the keeper: where across the goal mouth a pushed ball leaves the keeper the
// most travel beyond its reach and what it can run in the ball's flight, the keeper anticipated
// from its position and velocity in the pusher's worldmodel (docs/design.md §5). Beyond the
// thesis, whose push aims at the middle of the open goal seen when it is planned (§3.3.1.1).
#pragma once

#include <span>

#include "agents/scene.h"

namespace mslsim::agents {

// What the aim is chosen from (team frame, the opponent goal at y = goal_line_y).
struct KeeperAimInput {
  V2 poi = V2::Zero();           // where the ball is pushed
  double ball_speed = 0.0;       // m/s the pushed ball leaves with
  double t_to_push = 0.0;        // s until the push (the ball's time to the POI)
  V2 keeper = V2::Zero();        // the keeper's centre now ...
  V2 keeper_vel = V2::Zero();    // ... and velocity
  double reach = 0.0;            // m (agents.push.keeper_reach)
  double reaction = 0.0;         // s (agents.push.keeper_reaction)
  double keeper_vmax = 0.0;      // m/s, the keeper's drive (agents.robot.max_speed) ...
  double keeper_amax = 0.0;      // m/s^2 (agents.robot.max_accel)
  double goal_line_y = 0.0;      // m
  double goal_half_width = 0.0;  // m, centre to post
  double inset = 0.0;        // m the aimed points stay inside a post (agents.push.keeper_aim_inset)
  int samples = 2;           // candidate points (agents.push.keeper_aim_samples)
  double ball_radius = 0.0;  // m: the lane's half width
  std::span<const strategy::Circle>
      blockers;  // the other robots a pushed ball must pass (not the keeper)
};

// The keeper's margin for a ball pushed from the POI at `aim`: over the ball's straight path to
// the goal line, the least (distance from the keeper to the ball) - reach - (how far the keeper
// gets from rest, bang-bang at keeper_amax up to keeper_vmax, in the time after its reaction).
// The keeper moves on at its velocity until the push (the ball's time to the POI), and stays in
// the goal mouth. Positive: the keeper cannot reach the ball.
double keeper_margin(const KeeperAimInput& in, const V2& aim);

// Where the keeper is when the ball is pushed (its velocity held, within the goal mouth).
V2 keeper_at_push(const KeeperAimInput& in);

// How far a robot from rest gets in `t` at `amax` up to `vmax` (bang-bang: 0.5 a t^2, then vmax).
double reach_from_rest(double t, double vmax, double amax);

struct KeeperAim {
  bool found = false;   // some candidate has a free lane
  V2 aim = V2::Zero();  // the best candidate on the goal line
  double margin = 0.0;  // its keeper_margin
};
// Of `samples` points across the goal mouth (inset inside the posts) whose lane from the POI is
// free of the blockers, the one with the largest keeper margin (ties: the nearest to `previous`),
// `previous` kept unless a candidate beats its margin by `hysteresis`.
KeeperAim keeper_aim(const KeeperAimInput& in, const V2& previous, double hysteresis);

// The scene's keeper: the opponent nearest the goal it defends (index into s.opponents, -1 = none).
int keeper_index(const Scene& s);

// The input for the scene's keeper `k` (keeper_index) and a ball pushed from `poi` at
// `ball_speed` in `t_to_push` s, the parameters from agents.push.keeper_* (no blockers).
KeeperAimInput keeper_aim_input(const Scene& s, int k, const V2& poi, double ball_speed,
                                double t_to_push);

// The keeper aim for a push at `poi` from the pusher's scene, or `fallback` (the planned target)
// when no keeper is seen or no lane is free. `previous`: the aim kept from the last tick.
V2 keeper_aim_target(const Scene& s, const V2& poi, double ball_speed, double t_to_push,
                     const V2& previous);

}  // namespace mslsim::agents
