// Whether a pass gets through (the corner play's lanes, agents/corner_receiver.h): the least
// margin between a rolling ball and the opponents, each opponent's gap to the lane less the
// distance it covers towards it (it reacts, then accelerates) before the ball passes.
#pragma once

#include <limits>
#include <span>

#include "agents/team_frame.h"
#include "strategy/strategy.h"

namespace mslsim::agents {

// Who may cut a pass off: the ball's radius and speed, and an opponent's reaction time and
// acceleration.
struct LaneThreat {
  double ball_radius = 0.0;  // m
  double ball_speed = 0.0;   // m/s
  double reaction = 0.0;     // s
  double accel = 0.0;        // m/s^2
};
// The smallest margin between a ball rolling from -> to and the opponents' housings, each gap
// less the distance that opponent can cover towards the lane before the ball passes it, m.
// `stop_below`: once the margin is known to be below it, the value returned is some margin
// below it (the caller only needs to know it loses).
double lane_margin(const V2& from, const V2& to, std::span<const strategy::Circle> opponents,
                   const LaneThreat& threat,
                   double stop_below = -std::numeric_limits<double>::infinity());
// Samples along the lane for that least (plus each opponent's nearest point), refined around
// the least sample.
inline constexpr int kLaneSamples = 16;
inline constexpr int kLaneRefinements = 20;  // golden-section steps around the least sample

}  // namespace mslsim::agents
