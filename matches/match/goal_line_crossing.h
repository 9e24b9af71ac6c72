// Where the ball's centre crossed a goal line (docs/design.md §5c: a goal's x, y, z): the engine
// reports a goal once the whole ball is over the line (docs/design.md §3b), a ball radius and a few
// steps later; the centre's crossing lies within one step, between the ball before and after it.
#pragma once

#include <optional>

#include "engine/engine.h"

namespace mslsim {

struct GoalLineCrossing {
  double t = 0.0;  // s, interpolated within the step
  double x = 0.0;  // m; y is +-half_length
  double y = 0.0;
  double z = 0.0;  // m, the ball's bottom above the floor (as a frame's ball.z)
};

// The point where the centre went from |y| <= half_length to beyond it during the step from
// `before` (at t0) to `after` (at t1), linearly interpolated along the step (the ball moves on a
// line within a step of a few milliseconds); nothing when it did not cross a goal line.
std::optional<GoalLineCrossing> goal_line_crossing(const engine::BallState& before, double t0,
                                                   const engine::BallState& after, double t1,
                                                   double half_length);

}  // namespace mslsim
