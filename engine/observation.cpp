// What the world shows: its truth state (WorldState, for the referee and the logs) after every
// step, and each robot's vision frames, captured at the vision rate and delivered after the
// latency (vision.cpp draws their noise).
#include <utility>

#include "engine/vision.h"
#include "engine/world_impl.h"

namespace mslsim::engine {

void World::Impl::sync_state() {
  const Vec2 b = ball_pos(), v = ball_vel();
  state.ball = {
      b.x,        b.y,
      vertical.z, v.x,
      v.y,        vertical.vz,
      in_goal,    p.ball.model == BallModel::SlipThenRoll && holder < 0 && is_sliding(planar)};
  state.robots.resize(kRobotCount);
  for (int i = 0; i < kRobotCount; ++i) {
    const RobotSlot& r = robots[i];
    RobotState& s = state.robots[i];
    const Vec2 pos = robot_pos(i);
    const DriveState m = robot_motion(i);
    s.team = r.team;
    s.id = r.id;
    s.x = pos.x;
    s.y = pos.y;
    s.theta = remainder_two_pi(robot_theta(i));
    s.vx = r.active ? m.v.x : 0.0;
    s.vy = r.active ? m.v.y : 0.0;
    s.omega = r.active ? m.omega : 0.0;
    s.has_ball = holder == i;
    s.active = r.active;
  }
}

void World::Impl::capture_frames() {
  const double period = 1.0 / p.sensors.rate_hz;
  if (state.t + 1e-9 < static_cast<double>(frame_index) * period) return;
  ++frame_index;
  for (int i = 0; i < kRobotCount; ++i) {
    RobotSlot& r = robots[i];
    if (!r.active) continue;
    Observation o;
    if (!r.spare.empty()) {
      o = std::move(r.spare.back());
      r.spare.pop_back();
    }
    capture_observation(state, static_cast<std::size_t>(i), p.sensors, sensor_rng[i], o);
    r.frames.push_back(std::move(o));
    // Frames superseded by a newer deliverable one are never returned: drop them, so the
    // queue stays at latency x rate frames even for a robot nobody observes.
    while (r.frames.size() >= 2 && r.frames[1].t_capture + p.sensors.latency <= state.t + 1e-9) {
      r.spare.push_back(std::move(r.frames.front()));
      r.frames.pop_front();
    }
  }
}

std::optional<Observation> World::Impl::observe(int i) {
  Observation o;
  if (!observe(i, o)) return std::nullopt;
  return o;
}

bool World::Impl::observe(int i, Observation& out) {
  RobotSlot& r = robots[i];
  bool found = false;
  while (!r.frames.empty() && r.frames.front().t_capture + p.sensors.latency <= state.t + 1e-9) {
    std::swap(out, r.frames.front());
    r.spare.push_back(std::move(r.frames.front()));
    r.frames.pop_front();
    found = true;
  }
  return found;
}

}  // namespace mslsim::engine
