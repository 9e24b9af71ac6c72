// From an action's goal to a drive command (thesis §2.2.2.2 sub-target planner, §2.2.3
// trapezoidal motion, §4.4 velocity limiting): team frame in, robot frame out.
#pragma once

#include <limits>
#include <span>

#include "agents/params.h"
#include "agents/team_frame.h"
#include "messages/field_geometry.h"
#include "messages/messages.h"
#include "strategy/strategy.h"

namespace mslsim::agents {

struct MotionGoal {
  V2 target = V2::Zero();  // team frame
  double heading = 0.0;    // team frame
  // Velocity mode: command this velocity (team frame) instead of driving to `target` — the
  // pusher's velocity limiting (4.16) and the time-and-velocity planner produce it.
  bool velocity_mode = false;
  V2 velocity = V2::Zero();
  double speed_limit = std::numeric_limits<double>::infinity();  // m/s, below the robot's own
  bool avoid_obstacles = true;
  // One more circle to go around (the ball, when the robot must get behind it first).
  bool avoid_extra = false;
  strategy::Circle extra;
  bool handler_on = true;
  bool kick = false;
  double kick_speed = 0.0;
  double kick_lob_angle = 0.0;
  // A shot held between deliberations (deciding on events): the reactive layer fires it at the
  // first tick the robot, holding the ball, heads within agents.kick.aim_tolerance of
  // `kick_heading` (team frame; kick_speed and kick_lob_angle set), as a deliberation at that
  // tick would (docs/design.md §1).
  bool kick_armed = false;
  double kick_heading = 0.0;
};

struct SelfState {
  V2 pos = V2::Zero();
  V2 vel = V2::Zero();
  double theta = 0.0;
  bool has_ball = false;
};

// The first obstacle (inflated by the robot's radius and the clearance) on the straight path
// gives a sub-target beside it, on the side that deviates least; else the target itself.
// Its margins: agents.motion.detour_widen, zone_edge (a target that close to a zone's edge is on
// it: no detour round it) and escape_step (from inside a zone round its edge, at most this turn).
V2 sub_target(const V2& from, const V2& to, std::span<const strategy::Circle> obstacles,
              double inflate, const MotionParams& motion);

// Speed towards a point at `dist` that brakes to rest there (the trapezoidal planner's cases in
// closed form: cruise at vmax, brake at amax), linear near the target for a calm arrival.
double approach_speed(double dist, double vmax, double amax, double gain);

// Rotation speed towards a heading error with the same shape.
double turn_rate(double error, double omega_max, double alpha_max, double gain);

// Clip a robot-frame velocity to the with-ball limits (forward / sideways and backwards).
V2 clip_with_ball(const V2& v_robot, double forward, double sideways);

// The velocity with its component towards each obstacle cut to what still stops `gap_kept`
// short of it at `amax` (robots then never charge into each other, whatever their targets).
// `velocities[k]`, where given, is obstacle k's own velocity: the limit is on the closing speed
// (a robot may follow one that moves away; it never drives towards one that comes at it).
// Obstacles beyond the end of `velocities` stand still.
V2 brake_for_obstacles(const V2& v, const V2& self, std::span<const strategy::Circle> obstacles,
                       double radius, double gap_kept, double amax,
                       std::span<const V2> velocities = {});

DriveCommand drive(const MotionGoal& goal, const SelfState& self,
                   std::span<const strategy::Circle> obstacles, const MotionParams& motion,
                   const RobotBelief& robot, const FieldGeometry& field,
                   std::span<const V2> obstacle_velocities = {});

}  // namespace mslsim::agents
