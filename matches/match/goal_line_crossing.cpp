#include "matches/match/goal_line_crossing.h"

namespace mslsim {

std::optional<GoalLineCrossing> goal_line_crossing(const engine::BallState& before, double t0,
                                                   const engine::BallState& after, double t1,
                                                   double half_length) {
  for (const double end : {1.0, -1.0}) {  // the away team's goal line (+y), then the home team's
    const double from = end * before.y, to = end * after.y;
    if (!(from <= half_length && to > half_length)) continue;
    const double f = (half_length - from) / (to - from);  // in [0, 1): to > from here
    return GoalLineCrossing{t0 + f * (t1 - t0), before.x + f * (after.x - before.x),
                            end * half_length, before.z + f * (after.z - before.z)};
  }
  return std::nullopt;
}

}  // namespace mslsim
