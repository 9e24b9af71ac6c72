// The physics truth of mslsim (docs/design.md §3): a Box2D world with the field, the ball and ten
// robots, impacts applied by the engine's own restitution law, sensors and events.
// This is the engine's whole public surface; everything else in engine/ is internal.
#pragma once

#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "messages/field_geometry.h"
#include "messages/messages.h"

namespace mslsim::engine {

// ---- parameters (filled from the configuration in one place: matches/config/engine_params.cpp)
// ----- The in-class defaults are the schema's (matches/config/engine.json), in the engine's units
// (angles in rad): EngineParams{} is the default world (tests/engine/test_engine_params.cpp).

enum class BallModel : std::uint8_t { ConstantDeceleration, SlipThenRoll };

struct BallParams {
  double radius = 0.11;  // m
  double mass = 0.43;    // kg
  double bdf = -0.6;     // rolling deceleration, m/s^2, < 0 (thesis' BDF)
  BallModel model = BallModel::ConstantDeceleration;
  double slide_to_roll_ratio = 0.61;  // rolling speed / sliding speed at the end of the slip phase
  double slip_deceleration = 3.9;     // m/s^2 (> 0) while sliding: mu_slide * g
  double floor_restitution = 0.65;    // vertical COR of a bounce on the floor
  double gravity = 9.81;              // m/s^2 (> 0)
  double wall_restitution = 0.5;      // goal posts, side nets from outside and the barrier
};

struct RobotParams {
  double mass = 35.0;               // kg
  double height = 0.8;              // m; a lobbed ball higher than this flies over
  double max_speed = 5.0;           // m/s
  double max_accel = 2.5;           // m/s^2 speeding up
  double max_brake = 4.0;           // m/s^2 slowing down
  double max_omega = 6.0;           // rad/s
  double max_alpha = 5.0;           // rad/s^2
  double with_ball_forward = 1.5;   // m/s, limits while holding the ball
  double with_ball_sideways = 0.5;  // m/s (sideways and backwards)
  double with_ball_omega = 2.5;     // rad/s
  double with_ball_accel = 1.0;     // m/s^2
  double max_kick_speed = 10.0;     // m/s flat
  double kick_speed_noise = 0.0;    // standard deviation of the kick speed, relative (0 = exact)
  double kick_angle_noise = 0.0;    // standard deviation of the kick direction, rad (0 = exact)
  double max_lob_speed = 9.5;       // m/s
  double min_lob_angle = 17.0 * std::numbers::pi / 180.0;  // rad
  double max_lob_angle = 48.0 * std::numbers::pi / 180.0;  // rad
  double capture_speed_certain =
      3.0;                         // relative speed below which the handler always captures, m/s
  double capture_speed_max = 7.0;  // relative speed at which capture probability reaches 0, m/s
  double capture_range = 0.4;      // m, robot centre to ball centre (the ball touching the
                                   // front face is at 0.258 + radius)
  double capture_half_angle = 20.0 * std::numbers::pi /
                              180.0;  // rad either side of the heading, seen from the robot centre
  double handler_hold_release_tolerance =
      0.3;                      // m/s over the with-ball limits before the ball is lost
  double handler_depth = 0.06;  // m of the held ball inside the front face (rule: <= 1/3 diameter)
  double contact_friction = 0.3;     // Box2D friction of robot-robot and robot-barrier contacts
  double contact_restitution = 0.1;  // Box2D restitution of robot-robot and robot-barrier contacts
};

struct ImpactParams {
  double e_n = 0.71;         // normal coefficient of restitution (thesis §3.3.2.3: 0.71)
  double e_t = 0.8;          // tangential coefficient of restitution
  double noise = 0.0;        // standard deviation of e_n and e_t per impact
  double push_speed = 0.05;  // m/s: a housing impact is a push when the surface moves into the
                             // ball at least this fast along the normal, else a bounce
};

struct SensorParams {
  double noise = 1.0;          // scale of all perception noise; 0 = perfect
  double rate_hz = 68.0;       // vision frames per second
  double latency = 0.1;        // s between capture and delivery
  double range = 8.0;          // m; beyond this the ball and robots are not seen
  double ball_sigma_a = 0.01;  // ball position sigma(d) = a d^2 + b d + c, m
  double ball_sigma_b = -0.01;
  double ball_sigma_c = 0.039;
  double robot_sigma = 0.05;       // m, position noise of other robots
  double self_sigma = 0.02;        // m, own localisation noise
  double self_theta_sigma = 0.01;  // rad
};

struct EngineParams {
  double dt = 0.005;  // fixed step, s
  FieldGeometry field = kFieldMsl2024;
  BallParams ball;
  RobotParams robot;
  ImpactParams impact;
  SensorParams sensors;
};

// ---- the robot housing ----------------------------------------------------------------------

// The 10-sided housing outline in the robot frame (x forward to the mouth, y left), counter-
// clockwise. Face i is the flat edge from vertex i to vertex (i + 1) % 10; face 0 is the front
// face with the ball-handler mouth, face 5 the flat back. Falcons robot model (docs/design.md §3).
inline constexpr int kHousingFaces = 10;
inline constexpr int kFrontFace = 0;
inline constexpr Vec2 kHousingOutline[kHousingFaces] = {
    {0.258, -0.066}, {0.258, 0.066},   {0.216, 0.177},   {0.074, 0.259},  {-0.110, 0.227},
    {-0.259, 0.150}, {-0.259, -0.150}, {-0.110, -0.227}, {0.074, -0.259}, {0.216, -0.177},
};
// The back corners' y (+-0.150) are not in the Falcons outline of docs/design.md §3; any value
// below 0.201 keeps the housing convex. The mouth is the centre of the front face.
inline constexpr Vec2 kMouth = {0.258, 0.0};

// ---- truth ----------------------------------------------------------------------------------

struct BallState {
  double x = 0.0, y = 0.0, z = 0.0;     // z: height of the ball's bottom above the floor, m
  double vx = 0.0, vy = 0.0, vz = 0.0;  // m/s
  bool in_goal = false;                 // caught by a net; stays until placed again
  bool sliding = false;                 // slip phase of the slip_roll model (never for bdf)
};

struct RobotState {
  Team team = Team::Home;
  int id = 0;  // 1..5
  double x = 0.0, y = 0.0, theta = 0.0;
  double vx = 0.0, vy = 0.0, omega = 0.0;  // global frame
  bool has_ball = false;
  bool active = true;  // inactive robots are removed from the field (not simulated)
};

struct WorldState {
  double t = 0.0;  // simulated time, s
  BallState ball;
  std::vector<RobotState> robots;  // home 1..5 then away 1..5
};

// ---- events (the referee's and the log's input) ----------------------------------------------

enum class TouchHow : std::uint8_t { Kick, Push, Capture, Bounce };
constexpr std::string_view to_string(TouchHow h) {
  switch (h) {
    case TouchHow::Kick: return "kick";
    case TouchHow::Push: return "push";
    case TouchHow::Capture: return "capture";
    case TouchHow::Bounce: return "bounce";
  }
  return "?";
}

// Touch how: kick = the kicker fired; capture = the ball handler caught the ball; push = the
// ball hit the housing while the housing moved into it (surface normal speed >= impact.push_speed,
// a dynamic push); bounce = the ball hit the housing of a robot that did not move into it (a
// static robot: the thesis' static push, or a ball that simply bounced off).
// Every push and bounce comes with an Impact event of the same step.
enum class EventKind : std::uint8_t {
  Touch,         // a robot touched the ball: kick, push, capture, bounce (see above)
  Impact,        // ball-housing impact with its velocities and the face hit
  Release,       // the ball handler lost or let go of the ball (not after a kick: Touch kick)
  LineCrossed,   // the whole ball crossed a touch line or goal line (out of the field)
  GoalEntered,   // the whole ball passed the goal line between the posts with its bottom under
                 // the crossbar; y > 0: the away team's goal. Comes with that step's LineCrossed.
  RobotContact,  // two robots started touching
};

enum class Line : std::uint8_t { Touch, Goal };

struct Event {
  EventKind kind = EventKind::Touch;
  double t = 0.0;
  Team team = Team::Home;  // robot involved (Touch, Impact, Release, RobotContact: the first)
  int id = 0;
  TouchHow how = TouchHow::Bounce;  // Touch; Impact: push or bounce as its Touch
  double x = 0.0, y = 0.0;          // ball position at the event
  // Impact: ball velocity just before and after, robot velocity at the contact point, normal.
  Vec2 v_before, v_after, v_surface, normal;
  int face = -1;  // Impact / Touch push|bounce: housing face hit (kHousingOutline), -1 otherwise
  // LineCrossed / GoalEntered
  Line line = Line::Touch;
  double z = 0.0;  // ball height at the crossing
  // RobotContact: the other robot and the closing speed
  Team other_team = Team::Home;
  int other_id = 0;
  double closing_speed = 0.0;
};

// ---- the world ------------------------------------------------------------------------------

class World {
 public:
  // Streams of randomness derive from (seed, episode, stream id) by a fixed hash (docs/design.md
  // §3). All ten robots start active, waiting in the safety border beside their own half (x =
  // -(half_width + border / 2), 1 m apart); the ball at rest on the centre spot.
  // Throws std::invalid_argument for inconsistent params (engine_params() validates first).
  World(const EngineParams& params, std::uint64_t seed, std::uint64_t episode = 0);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const EngineParams& params() const;
  const FieldGeometry& field() const;

  // Set-up (referee placement, episode starts, tests): teleports, zero velocity unless given.
  // A placed ball rolls (no slip), is free (no holder) and out of the net; no events.
  void place_ball(double x, double y, double z = 0.0, double vx = 0.0, double vy = 0.0,
                  double vz = 0.0);
  // Placing the robot that holds the ball leaves the ball where it was (no Release event).
  void place_robot(Team team, int id, Pose pose, Vec2 velocity = {}, double omega = 0.0);
  // Inactive robots are off the field: no body, no frames, commands ignored.
  void set_robot_active(Team team, int id, bool active);
  // The gap (m) between this robot's housing, were it at `pose`, and the nearest housing of
  // another active robot: where a robot can be placed without bodies overlapping (<= 0 when
  // they would). +infinity with no other robot on the field.
  double robot_clearance(Team team, int id, Pose pose) const;

  // The command a robot follows until the next one; limits are applied by the engine. Robot
  // ids are 1..5 (std::out_of_range otherwise). A command with kick = true arms the kicker
  // until it fires (once) or the next command; it fires when the ball is held or in reach.
  void command(Team team, int id, const DriveCommand& cmd);

  // Advance one fixed step of params().dt.
  void step();

  double time() const;
  const WorldState& state() const;
  const RobotState& robot(Team team, int id) const;

  // Events of the last step() only, in the order they happened within the step.
  std::span<const Event> events() const;

  // Vision: the newest frame for this robot whose delivery time has come, once; empty
  // between frames. Noise and latency per SensorParams.
  std::optional<Observation> observe(Team team, int id);
  // The same into `out` (true when there was a frame; `out` is left as it was otherwise). The
  // frame's storage is swapped with `out`'s and kept for later frames: no allocation per frame.
  bool observe(Team team, int id, Observation& out);

  // A hash of the full truth state (positions, velocities, time), for golden tests.
  std::uint64_t state_hash() const;

  // Which robot holds the ball, if any.
  std::optional<std::pair<Team, int>> ball_holder() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mslsim::engine
