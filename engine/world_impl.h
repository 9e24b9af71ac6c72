// World::Impl (internal to engine/): the state the world's parts share, the accessors they all
// use, and each part's functions, defined in the file named after it:
//   world.cpp            construction, the order of a step, the public World
//   world_setup.cpp      the parameters' checks and the Box2D bodies: barrier, posts, nets, ball,
//     robots
//   ball_handler.cpp     the ball handler and the kicker: capture, hold, release, kick [§2.1.4]
//   ball_impacts.cpp     ball-housing impacts (docs/design.md §3), the ball kept out of nets,
//     posts, barrier
//   robot_contacts.cpp   Box2D's contact callbacks: robot-robot contacts, a ball over the goal
//   goals_lines.cpp      the ball over a line or into a goal
//   observation.cpp      the truth state and each robot's vision frames
//   robot_clearance.cpp  room for a robot at a pose
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <box2d/box2d.h>

#include "engine/ball_motion.h"
#include "engine/box2d_overrides/fixture_boxes.h"
#include "engine/drive_limits.h"
#include "engine/engine.h"
#include "engine/random_stream.h"
#include "engine/vec2_math.h"

namespace mslsim::engine {

inline constexpr int kRobotCount = 2 * kRobotsPerTeam;

// A ball pushed out of a housing is left this far outside it (m), so the next step starts apart.
inline constexpr double kSeparation = 1e-4;
// Rounding allowance (m) of the quick "too far apart" tests: a distance taken in the global frame
// differs from the same distance in the robot frame by ~1e-16 relative, so with this margin the
// quick test never rejects what the exact test would accept.
inline constexpr double kQuickRejectMargin = 1e-6;

// The housing's circumradius: no vertex is farther from the robot centre.
inline double housing_circumradius() {
  double r2 = 0.0;
  for (const Vec2& v : kHousingOutline) r2 = std::max(r2, dot(v, v));
  return std::sqrt(r2);
}

// What a fixture is, in its user data (the kind, and the robot's index for a housing).
enum class FixtureKind : std::uintptr_t { None = 0, Ball = 1, Robot = 2, Wall = 3, Goal = 4 };
inline std::uintptr_t tag(FixtureKind kind, int index = 0) {
  return (static_cast<std::uintptr_t>(kind) << 8) | static_cast<std::uintptr_t>(index);
}
inline FixtureKind kind_of(b2Fixture* f) {
  return static_cast<FixtureKind>(f->GetUserData().pointer >> 8);
}
inline int index_of(b2Fixture* f) { return static_cast<int>(f->GetUserData().pointer & 0xff); }

// Home 1..5 are robots 0..4, away 1..5 robots 5..9; std::out_of_range for another id.
inline int robot_index(Team team, int id) {
  if (id < 1 || id > kRobotsPerTeam)
    throw std::out_of_range("robot id " + std::to_string(id) + " is not in 1.." +
                            std::to_string(kRobotsPerTeam));
  return (team == Team::Home ? 0 : kRobotsPerTeam) + id - 1;
}

inline b2Vec2 to_b2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }
inline Vec2 from_b2(const b2Vec2& v) { return {v.x, v.y}; }

// std::invalid_argument for inconsistent parameters (world_setup.cpp).
void validate(const EngineParams& p);

struct RobotSlot {
  Team team = Team::Home;
  int id = 0;
  b2Body* body = nullptr;
  bool active = true;
  DriveCommand cmd;
  bool kick_armed = false;
  bool in_zone = false;  // the ball was in the capture zone last step: one decision per approach
  bool kicked_in_zone = false;  // this robot kicked the ball, which has not left its zone yet
  std::deque<Observation> frames;
  std::vector<Observation> spare;  // delivered or dropped frames, their storage reused
  FixtureBoxMemo
      boxes;  // the housing halves' last broad-phase boxes (box2d_overrides/fixture_boxes.h)
};

// Box2D's contact callbacks (robot_contacts.cpp).
class ContactListener : public b2ContactListener {
 public:
  double ball_z = 0.0;
  double goal_height = 0.0;
  std::map<std::pair<int, int>, int> touching;  // robot pair -> touching fixture contacts
  std::vector<std::pair<std::pair<int, int>, double>> begun;  // this step: pair, closing speed

  void PreSolve(b2Contact* contact, const b2Manifold*) override;
  void BeginContact(b2Contact* contact) override;
  void EndContact(b2Contact* contact) override;

 private:
  static std::optional<std::pair<int, int>> robot_pair(b2Contact* contact);
};

struct World::Impl {
  EngineParams p;
  std::unique_ptr<b2World> b2;
  ContactListener listener;
  b2Body* ball_body = nullptr;
  std::array<RobotSlot, kRobotCount> robots;

  PlanarBall planar;
  VerticalBall vertical;
  bool in_goal = false;
  int holder = -1;
  bool out_goal = false, out_touch = false;

  struct Segment {
    Vec2 a, b;
  };
  std::vector<Segment> nets;  // the goal nets as Box2D has them, for keep_outside_nets()
  std::vector<Vec2> posts;    // the goal posts' centres

  RandomStream impact_rng, capture_rng, kick_rng;
  std::array<RandomStream, kRobotCount> sensor_rng;
  // Squared centre distances beyond which a ball cannot touch a housing / be in a capture zone.
  double contact_reach2 = 0.0;
  double zone_reach2 = 0.0;
  bool surely_apart(int i) const {
    const Vec2 d = ball_pos() - robot_pos(i);
    return dot(d, d) > contact_reach2;
  }
  std::int64_t frame_index = 0;

  std::int64_t steps = 0;
  WorldState state;
  std::vector<Event> events;

  Impl(const EngineParams& params, std::uint64_t seed, std::uint64_t episode);  // world.cpp

  // ---- the step (world.cpp) ----
  void step();
  void drive_robots(double dt);  // every command a limited set-point from the current motion
  void roll_ball(double dt);     // the ball's own deceleration on the floor, before Box2D steps

  // ---- construction (world_setup.cpp) ----
  void build_field();
  void build_ball();
  void build_robot(int i);

  // ---- geometry ----
  // The ball's velocity is kept in double (planar.v): Box2D stores floats, and rounding each
  // step's constant deceleration through them would drift by 1e-4 m/s over a roll.
  Vec2 ball_pos() const { return from_b2(ball_body->GetPosition()); }
  Vec2 ball_vel() const { return planar.v; }
  void set_ball_velocity(Vec2 vel) {
    planar.v = vel;
    ball_body->SetLinearVelocity(to_b2(vel));
  }
  void set_ball(Vec2 pos, Vec2 vel) {
    ball_body->SetTransform(to_b2(pos), 0.0f);
    set_ball_velocity(vel);
  }
  // After a Box2D step: a changed velocity means a post, net or barrier contact.
  void adopt_box2d_ball_velocity() {
    const b2Vec2 now = ball_body->GetLinearVelocity();
    const b2Vec2 set = to_b2(planar.v);
    if (now.x != set.x || now.y != set.y) planar.v = from_b2(now);
  }
  Vec2 robot_pos(int i) const { return from_b2(robots[i].body->GetPosition()); }
  double robot_theta(int i) const { return robots[i].body->GetAngle(); }
  DriveState robot_motion(int i) const {
    return {from_b2(robots[i].body->GetLinearVelocity()), robots[i].body->GetAngularVelocity()};
  }
  Vec2 point_velocity(int i, Vec2 world_point) const {
    const DriveState m = robot_motion(i);
    return m.v + cross(m.omega, world_point - robot_pos(i));
  }
  Vec2 to_world(int i, Vec2 local) const { return robot_pos(i) + rotate(local, robot_theta(i)); }

  // ---- events ----
  void push_event(Event e) {
    e.t = state.t;
    if (e.kind != EventKind::RobotContact && e.x == 0.0 && e.y == 0.0) {
      const Vec2 b = ball_pos();
      e.x = b.x;
      e.y = b.y;
    }
    events.push_back(e);
  }
  Event robot_event(EventKind kind, int i) const {
    Event e;
    e.kind = kind;
    e.team = robots[i].team;
    e.id = robots[i].id;
    const Vec2 b = ball_pos();
    e.x = b.x;
    e.y = b.y;
    return e;
  }

  // ---- the ball handler and the kicker (ball_handler.cpp) ----
  void hold_at_mouth(int i);
  Vec2 release_to_front(int i);
  void release(int i);
  bool in_capture_zone(int i) const {
    const Vec2 rel = ball_pos() - robot_pos(i);
    if (dot(rel, rel) > zone_reach2) return false;  // beyond capture_range (quick test)
    const Vec2 local = rotate(rel, -robot_theta(i));
    const double d = norm(local);
    return vertical.z < p.ball.radius && d <= p.robot.capture_range &&
           std::abs(std::atan2(local.y, local.x)) <= p.robot.capture_half_angle;
  }
  void kick(int i);
  void keep_or_release_held_ball();
  void fire_kickers();
  void try_capture();

  // ---- ball-housing impacts (ball_impacts.cpp) ----
  bool impact_with(int i);
  void keep_inside_barrier();
  void keep_outside_nets(Vec2 before);
  void impacts();

  // ---- robot contacts (robot_contacts.cpp) ----
  void robot_contact_events();

  // ---- lines and goals (goals_lines.cpp) ----
  void refresh_line_flags();
  void lines_and_goals();

  // ---- state and sensors (observation.cpp) ----
  void sync_state();
  void capture_frames();
  std::optional<Observation> observe(int i);
  bool observe(int i, Observation& out);
};

}  // namespace mslsim::engine
