// Shared scene helpers of the engine tests.
#pragma once

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "engine/engine.h"
#include "matches/config/config.h"
#include "matches/config/engine_params.h"

namespace mslsim::engine::testing {

inline constexpr double kPi = std::numbers::pi;

// The embedded defaults of the configuration schema.
inline EngineParams default_params() { return engine_params(Config::defaults()); }

// Defaults with a perfect vision, for tests that are not about noise.
inline EngineParams quiet_params() {
  EngineParams p = default_params();
  p.sensors.noise = 0.0;
  return p;
}

// All robots off the field and the ball at rest out of the way, near a corner.
inline void clear_robots(World& w) {
  for (Team t : {Team::Home, Team::Away})
    for (int id = 1; id <= kRobotsPerTeam; ++id) w.set_robot_active(t, id, false);
  w.place_ball(-0.5 * w.field().width + 0.5, -0.5 * w.field().length + 0.5);
}

inline void add_robot(World& w, Team t, int id, Pose pose, Vec2 v = {}, double omega = 0.0) {
  w.set_robot_active(t, id, true);
  w.place_robot(t, id, pose, v, omega);
}

inline double ball_speed(const World& w) {
  return std::hypot(w.state().ball.vx, w.state().ball.vy);
}

inline bool has_event(const World& w, EventKind kind) {
  for (const Event& e : w.events())
    if (e.kind == kind) return true;
  return false;
}

inline const Event* find_event(const World& w, EventKind kind) {
  for (const Event& e : w.events())
    if (e.kind == kind) return &e;
  return nullptr;
}

// Step until `done` or `max_steps`; returns the steps taken.
inline int run_until(World& w, const std::function<bool(const World&)>& done, int max_steps) {
  int n = 0;
  while (n < max_steps && !done(w)) {
    w.step();
    ++n;
  }
  return n;
}

// A robot holding the ball: placed at `pose`, the ball dropped at its mouth and captured.
// A command that stands still and kicks (lob_angle 0: flat) at `speed`.
inline DriveCommand kick_command(double speed, double lob_angle = 0.0) {
  DriveCommand c;
  c.kick = true;
  c.kick_speed = speed;
  c.kick_lob_angle = lob_angle;
  return c;
}

inline void give_ball(World& w, Team t, int id, Pose pose) {
  add_robot(w, t, id, pose);
  const double d = kMouth.x + w.params().ball.radius + 0.005;
  w.place_ball(pose.x + d * std::cos(pose.theta), pose.y + d * std::sin(pose.theta));
  DriveCommand hold;
  w.command(t, id, hold);
  for (int k = 0; k < 5 && !w.robot(t, id).has_ball; ++k) w.step();
}

}  // namespace mslsim::engine::testing
