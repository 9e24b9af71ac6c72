#include "agents/pass_lane.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace mslsim::agents {

double lane_margin(const V2& from, const V2& to, std::span<const strategy::Circle> opponents,
                   const LaneThreat& threat, double stop_below) {
  double least = std::numeric_limits<double>::infinity();
  const V2 d = to - from;
  const double len2 = d.squaredNorm();
  const double len = std::sqrt(len2);
  // At lane fraction u: the gap to the opponent less how far it gets towards that point before
  // the ball does (it reacts, then accelerates). Its reach grows along the lane, so the least
  // may lie beyond the nearest point: the nearest point and samples along the lane.
  const auto reach_at = [&](double u) {
    const double moving = std::max(0.0, u * len / threat.ball_speed - threat.reaction);
    return 0.5 * threat.accel * moving * moving;
  };
  const auto gap_at = [&](const strategy::Circle& o, double u) {
    return (from + u * d - o.centre).norm() - o.radius - threat.ball_radius;
  };
  const auto margin_at = [&](const strategy::Circle& o, double u) {
    return gap_at(o, u) - reach_at(u);
  };
  const double most_reach = reach_at(1.0);
  // First every opponent's nearest point (cheap), so that the least is low before the costly
  // search along the lane starts and prunes more of it.
  constexpr std::size_t kMaxOpponents = 16;
  std::array<double, kMaxOpponents> nearest_gap{};
  const std::size_t n = std::min(opponents.size(), kMaxOpponents);
  for (std::size_t k = 0; k < opponents.size(); ++k) {
    const strategy::Circle& o = opponents[k];
    const double nearest = len2 > 0.0 ? std::clamp((o.centre - from).dot(d) / len2, 0.0, 1.0) : 0.0;
    const double gap_nearest = gap_at(o, nearest);
    if (k < n) nearest_gap[k] = gap_nearest;
    least = std::min(least, gap_nearest - reach_at(nearest));
    if (least < stop_below) return least;
  }
  for (std::size_t k = 0; k < opponents.size(); ++k) {
    const strategy::Circle& o = opponents[k];
    double gap_nearest = 0.0;
    if (k < n) {
      gap_nearest = nearest_gap[k];
    } else {
      const double nearest =
          len2 > 0.0 ? std::clamp((o.centre - from).dot(d) / len2, 0.0, 1.0) : 0.0;
      gap_nearest = gap_at(o, nearest);
    }
    // No point of the lane can be worse than its nearest gap less the most reach: skip it.
    if (gap_nearest - most_reach >= least) continue;
    int best = 0;
    double best_value = std::numeric_limits<double>::infinity();
    for (int k2 = 0; k2 <= kLaneSamples; ++k2) {
      const double v = margin_at(o, static_cast<double>(k2) / kLaneSamples);
      if (v < best_value) {
        best_value = v;
        best = k2;
      }
    }
    // Refined between the best sample's neighbours (golden section: smooth there) ...
    double lo = std::max(0.0, (best - 1.0) / kLaneSamples),
           hi = std::min(1.0, (best + 1.0) / kLaneSamples);
    least = std::min(least, best_value);
    if (least < stop_below) return least;
    // ... unless no point there can be worse than the nearest gap less the reach at its end.
    if (gap_nearest - reach_at(hi) >= least) continue;
    constexpr double kGolden = 0.6180339887498949;
    for (int it = 0; it < kLaneRefinements; ++it) {
      const double a = hi - kGolden * (hi - lo), b = lo + kGolden * (hi - lo);
      if (margin_at(o, a) < margin_at(o, b))
        hi = b;
      else
        lo = a;
    }
    least = std::min(least, margin_at(o, 0.5 * (lo + hi)));
    if (least < stop_below) return least;
  }
  return least;
}

}  // namespace mslsim::agents
