// The World: Box2D for robot bodies, walls, posts and nets; the engine's own laws for the
// ball's rolling and flight, ball-housing impacts, the ball handler, events and sensors. This
// file builds it and orders a step; each part is in the file named in world_impl.h.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "engine/box2d_overrides/box2d_overrides.h"
#include "engine/drive_limits.h"
#include "engine/world_impl.h"

namespace mslsim::engine {

namespace {
// Box2D solver iterations: the values Box2D's testbed and manual recommend.
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;
}  // namespace

World::Impl::Impl(const EngineParams& params, std::uint64_t seed, std::uint64_t episode)
    : p(params) {
  validate(p);
  const double contact_reach = housing_circumradius() + p.ball.radius + kQuickRejectMargin;
  contact_reach2 = contact_reach * contact_reach;
  const double zone_reach = p.robot.capture_range + kQuickRejectMargin;
  zone_reach2 = zone_reach * zone_reach;
  box2d_overrides_linked();
  impact_rng = RandomStream(derive_stream_seed(seed, episode, kStreamImpacts));
  capture_rng = RandomStream(derive_stream_seed(seed, episode, kStreamCaptures));
  kick_rng = RandomStream(derive_stream_seed(seed, episode, kStreamKicks));
  for (int i = 0; i < kRobotCount; ++i)
    sensor_rng[i] = RandomStream(derive_stream_seed(seed, episode, kStreamSensorsBase + i));
  listener.goal_height = p.field.goal_height;

  b2 = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));  // top view: no gravity in the plane
  b2->SetAllowSleeping(false);
  b2->SetContactListener(&listener);
  build_field();
  build_ball();
  for (int i = 0; i < kRobotCount; ++i) build_robot(i);
  sync_state();
  refresh_line_flags();
}

// ---- the step ----

void World::Impl::drive_robots(double dt) {
  for (int i = 0; i < kRobotCount; ++i) {
    RobotSlot& r = robots[i];
    if (!r.active) continue;
    const DriveState next =
        limit_drive(robot_motion(i), robot_theta(i), r.cmd, p.robot, holder == i, dt);
    r.body->SetLinearVelocity(to_b2(next.v));
    r.body->SetAngularVelocity(static_cast<float>(next.omega));
  }
}

// Box2D damping is exponential, not the thesis' constant deceleration (3.4): the engine rolls
// the ball itself, and Box2D moves it at that velocity.
void World::Impl::roll_ball(double dt) {
  if (in_goal) {
    set_ball_velocity({});
  } else if (holder < 0 && !airborne(vertical)) {
    floor_step(planar, p.ball, dt);
    set_ball_velocity(planar.v);
  } else {
    set_ball_velocity(planar.v);
  }
}

void World::Impl::step() {
  events.clear();
  const double dt = p.dt;
  drive_robots(dt);
  roll_ball(dt);
  listener.ball_z = vertical.z;
  listener.begun.clear();
  b2->Step(static_cast<float>(dt), kVelocityIterations, kPositionIterations);
  ++steps;
  state.t = static_cast<double>(steps) * dt;
  adopt_box2d_ball_velocity();
  if (holder < 0 && !in_goal) flight_step(vertical, p.ball, dt);
  robot_contact_events();
  keep_or_release_held_ball();
  fire_kickers();
  if (holder < 0 && !in_goal) try_capture();
  impacts();
  lines_and_goals();
  sync_state();
  capture_frames();
}

// ---- the public World ----

World::World(const EngineParams& params, std::uint64_t seed, std::uint64_t episode)
    : impl_(std::make_unique<Impl>(params, seed, episode)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const EngineParams& World::params() const { return impl_->p; }
const FieldGeometry& World::field() const { return impl_->p.field; }

void World::place_ball(double x, double y, double z, double vx, double vy, double vz) {
  for (double v : {x, y, z, vx, vy, vz})
    if (!std::isfinite(v)) throw std::invalid_argument("place_ball: non-finite value");
  Impl& w = *impl_;
  if (w.holder >= 0) w.holder = -1;
  w.set_ball({x, y}, {vx, vy});
  w.planar = {{vx, vy}, {vx, vy}};  // placed rolling
  w.vertical = {std::max(z, 0.0), vz};
  w.in_goal = false;
  for (auto& r : w.robots) r.in_zone = r.kicked_in_zone = false;
  w.refresh_line_flags();
  w.sync_state();
}

void World::place_robot(Team team, int id, Pose pose, Vec2 velocity, double omega) {
  for (double v : {pose.x, pose.y, pose.theta, velocity.x, velocity.y, omega})
    if (!std::isfinite(v)) throw std::invalid_argument("place_robot: non-finite value");
  Impl& w = *impl_;
  const int i = robot_index(team, id);
  if (w.holder == i) w.holder = -1;  // the ball stays where it was
  b2Body* body = w.robots[i].body;
  body->SetTransform(to_b2({pose.x, pose.y}), static_cast<float>(pose.theta));
  body->SetLinearVelocity(to_b2(velocity));
  body->SetAngularVelocity(static_cast<float>(omega));
  w.robots[i].in_zone = w.robots[i].kicked_in_zone = false;
  w.sync_state();
}

void World::set_robot_active(Team team, int id, bool active) {
  Impl& w = *impl_;
  const int i = robot_index(team, id);
  if (!active && w.holder == i) w.holder = -1;
  w.robots[i].active = active;
  w.robots[i].body->SetEnabled(active);
  if (!active) {
    w.robots[i].frames.clear();
    w.robots[i].body->SetLinearVelocity({0.0f, 0.0f});
    w.robots[i].body->SetAngularVelocity(0.0f);
  }
  w.sync_state();
}

void World::command(Team team, int id, const DriveCommand& cmd) {
  RobotSlot& r = impl_->robots[robot_index(team, id)];
  r.cmd = cmd;
  r.kick_armed = cmd.kick;
}

void World::step() { impl_->step(); }
double World::time() const { return impl_->state.t; }
const WorldState& World::state() const { return impl_->state; }
const RobotState& World::robot(Team team, int id) const {
  return impl_->state.robots[robot_index(team, id)];
}
std::span<const Event> World::events() const { return impl_->events; }
std::optional<Observation> World::observe(Team team, int id) {
  return impl_->observe(robot_index(team, id));
}

bool World::observe(Team team, int id, Observation& out) {
  return impl_->observe(robot_index(team, id), out);
}

std::optional<std::pair<Team, int>> World::ball_holder() const {
  if (impl_->holder < 0) return std::nullopt;
  const RobotSlot& r = impl_->robots[impl_->holder];
  return std::pair{r.team, r.id};
}

std::uint64_t World::state_hash() const {
  // FNV-1a 64 over the bit patterns of the truth.
  std::uint64_t h = 0xcbf29ce484222325ULL;
  auto mix = [&h](double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    for (int k = 0; k < 8; ++k) {
      h ^= (bits >> (8 * k)) & 0xff;
      h *= 0x100000001b3ULL;
    }
  };
  const WorldState& s = impl_->state;
  mix(s.t);
  const BallState& b = s.ball;
  for (double v : {b.x, b.y, b.z, b.vx, b.vy, b.vz}) mix(v);
  mix(b.in_goal ? 1.0 : 0.0);
  for (const RobotState& r : s.robots) {
    for (double v : {r.x, r.y, r.theta, r.vx, r.vy, r.omega}) mix(v);
    mix((r.has_ball ? 1.0 : 0.0) + (r.active ? 2.0 : 0.0));
  }
  return h;
}

}  // namespace mslsim::engine
