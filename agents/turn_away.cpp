#include "agents/turn_away.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "agents/ball_actions.h"

namespace mslsim::agents {

int away_direction(double theta, const V2& mouth, const V2& blocker) {
  // A counter-clockwise turn moves the mouth along (-sin theta, cos theta).
  const V2 along(-std::sin(theta), std::cos(theta));
  return along.dot(blocker - mouth) < 0.0 ? 1 : -1;
}

double away_turn_ranking(double dist, const PartialRankingParams& r) {
  return strategy::partial_ranking(dist, {r.lambda_max, r.zero_at});
}

double short_turn_ranking(double error) {
  // The long way is 2 pi - |error|: it adds 2 pi - 2 |error| of a full turn.
  return (2.0 * std::numbers::pi - 2.0 * std::abs(error)) / (2.0 * std::numbers::pi);
}

int turn_direction(const Scene& s, double want) {
  const AgentParams& p = *s.params;
  const double error = wrap_angle(want - s.self.theta);
  if (error == 0.0 || s.opponents.empty()) return 0;
  const int short_dir = error > 0.0 ? 1 : -1;
  const V2 mouth = mouth_at(p.robot, s.self.pos, s.self.theta);
  const strategy::Circle* nearest = nullptr;
  double dist = std::numeric_limits<double>::infinity();
  for (const strategy::Circle& c : s.opponents) {
    const double d = (c.centre - mouth).norm();
    if (d < dist) {
      dist = d;
      nearest = &c;
    }
  }
  const int away = away_direction(s.self.theta, mouth, nearest->centre);
  if (away == short_dir) return short_dir;
  return away_turn_ranking(dist, p.handling.turn_away_dist) > short_turn_ranking(error) ? away
                                                                                        : short_dir;
}

double turn_heading(double theta, double want, int dir, double step) {
  double way = wrap_angle(want - theta);  // the short way, (-pi, pi]
  if (std::abs(way) <= step)
    return want;  // the last step, or an aim that moved a little: straight to it
  if (dir > 0 && way < 0.0) way += 2.0 * std::numbers::pi;
  if (dir < 0 && way > 0.0) way -= 2.0 * std::numbers::pi;
  if (std::abs(way) <= step) return want;
  return wrap_angle(theta + (dir > 0 ? step : -step));
}

}  // namespace mslsim::agents
