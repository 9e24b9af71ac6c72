// The run-up before a dynamic push (§6.2 future work, beyond the thesis): a pusher standing at
// its push pose cannot reach the impact velocity of a dynamic push in a corner pass's time, so
// where a dynamic push gains (it sends the ball on faster than the static push would) the
// pre-orientation stands back from the pose along the impact velocity by the bang-bang distance.
#pragma once

#include <optional>

#include "agents/params.h"
#include "agents/team_frame.h"
#include "strategy/strategy.h"

namespace mslsim::agents {

// The bang-bang bound from rest at acceleration a: over distance s the robot reaches
// v = sqrt(2 a s), in t = sqrt(2 s / a); the distance for v is v^2 / (2 a).
double run_up_distance(double speed, double amax);
double run_up_speed(double distance, double amax);
double run_up_time(double distance, double amax);

// The planned pass at the POI: kicked from `shooter` to arrive at `poi` with `arrival` (m/s)
// on a ball decelerating at `bdf` (< 0) and a kick within [kick_min, kick_max] (3.5), (3.6).
struct PlannedPass {
  V2 v1 = V2::Zero();  // the ball's velocity at the POI
  double time = 0.0;   // s from the kick to the POI
};
PlannedPass planned_pass(const V2& shooter, const V2& poi, double arrival, double bdf,
                         double kick_min, double kick_max);

// The dynamic push the run-up prepares: its surface rotation and impact velocity, and where it
// starts (`back` m behind the POI pose along -vr, reached from rest in `time` s).
struct RunUp {
  double phi_s = 0.0;
  V2 vr = V2::Zero();
  double back = 0.0;  // m
  double time = 0.0;  // s
};
// Nothing when the run-up is off, the planner is not the time-and-velocity planner, the dynamic
// push does not send the ball faster than the static one (agents.push.dynamic_push_speed against
// the static push's outgoing speed), needs more than the robot's top speed, or takes longer than
// the planned pass.
std::optional<RunUp> plan_run_up(const V2& shooter, const V2& poi, const V2& target,
                                 const AgentParams& p);

}  // namespace mslsim::agents
