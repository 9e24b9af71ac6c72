#include "agents/shot_lane.h"

#include <algorithm>
#include <cmath>

namespace mslsim::agents {

namespace {

double cross(const V2& a, const V2& b) { return a.x() * b.y() - a.y() * b.x(); }

V2 closest_on_segment(const V2& p, const V2& a, const V2& b) {
  const V2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + s * ab;
}

bool inside_triangle(const ShotLane& l, const V2& p) {
  const double c1 = cross(l.post_left - l.ball, p - l.ball);
  const double c2 = cross(l.post_right - l.post_left, p - l.post_left);
  const double c3 = cross(l.ball - l.post_right, p - l.post_right);
  return (c1 >= 0.0 && c2 >= 0.0 && c3 >= 0.0) || (c1 <= 0.0 && c2 <= 0.0 && c3 <= 0.0);
}

// The triangle's point nearest to p.
V2 closest_in_lane(const ShotLane& l, const V2& p) {
  if (inside_triangle(l, p)) return p;
  const V2 c[3] = {closest_on_segment(p, l.ball, l.post_left),
                   closest_on_segment(p, l.post_left, l.post_right),
                   closest_on_segment(p, l.post_right, l.ball)};
  return *std::min_element(std::begin(c), std::end(c), [&](const V2& a, const V2& b) {
    return (a - p).squaredNorm() < (b - p).squaredNorm();
  });
}

// Enough steps along a way of a few metres to find where it first enters a lane whose inflated
// width is at least a robot's (then bisection finds the edge itself).
constexpr int kWaySamples = 64;
constexpr int kEdgeBisections = 30;
// Skipping samples: distances known this much clear of the margin (m; the rounding is some
// 1e-15 m) in a triangle of more than this area (m^2 x 2).
constexpr double kSkipMargin = 1e-9;
constexpr double kDegenerateArea = 1e-9;

}  // namespace

double shot_lane_distance(const ShotLane& lane, const V2& p) {
  return (closest_in_lane(lane, p) - p).norm();
}

V2 clear_of_shot_lane(const ShotLane& lane, const V2& from, const V2& to) {
  const double d_from = shot_lane_distance(lane, from);
  if (d_from < lane.margin) {
    const V2 near = closest_in_lane(lane, from);
    // Beside the triangle: straight away from it (for a convex region the point `margin` out
    // along that direction is exactly `margin` away).
    if (d_from > 0.0) return near + (from - near) / d_from * lane.margin;
    // Inside: out over the side edge towards `to` (the robot is heading that way anyway).
    const V2 axis = 0.5 * (lane.post_left + lane.post_right) - lane.ball;
    const bool left = cross(axis, to - from) > 0.0;  // `to` lies to the left of the axis
    const V2 post = cross(axis, lane.post_left - lane.ball) > 0.0
                        ? (left ? lane.post_left : lane.post_right)
                        : (left ? lane.post_right : lane.post_left);
    const V2 edge = post - lane.ball;
    V2 normal(-edge.y(), edge.x());  // pointing left of the edge
    if (!left) normal = -normal;
    const V2 c = closest_on_segment(from, lane.ball, post);
    return c + normal.normalized() * lane.margin;
  }
  // The first sample of the way inside the lane, then the edge between it and the one before.
  // The distance to a triangle changes by at most the way moved: samples that cannot have come
  // within the margin since the last evaluated one are skipped (not for a degenerate triangle,
  // whose "inside" test is a line). The same first sample, so the same result.
  const double way = (to - from).norm();
  const bool lipschitz =
      std::abs(cross(lane.post_left - lane.ball, lane.post_right - lane.ball)) > kDegenerateArea;
  double s_known = 0.0, d_known = d_from;
  double prev = 0.0;
  for (int k = 1; k <= kWaySamples; ++k) {
    const double s = static_cast<double>(k) / kWaySamples;
    if (lipschitz && (s - s_known) * way < d_known - lane.margin - kSkipMargin) {
      prev = s;
      continue;
    }
    const double d = shot_lane_distance(lane, from + s * (to - from));
    if (d >= lane.margin) {
      s_known = s;
      d_known = d;
      prev = s;
      continue;
    }
    // The edge by bisection. The same bound decides a halving without the distance where it
    // can: from the last distance known outside the margin (at s_known) and the last one known
    // inside it (at s_in), a midpoint that cannot have come within, or cannot have left, the
    // margin goes to its side as its distance would send it. The same halvings, so the same edge.
    double lo = prev, hi = s;
    double s_in = s, d_in = d;
    for (int it = 0; it < kEdgeBisections; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (lipschitz && d_known - std::abs(mid - s_known) * way > lane.margin + kSkipMargin) {
        lo = mid;
        continue;
      }
      if (lipschitz && d_in + std::abs(s_in - mid) * way < lane.margin - kSkipMargin) {
        hi = mid;
        continue;
      }
      const double dm = shot_lane_distance(lane, from + mid * (to - from));
      if (dm >= lane.margin) {
        lo = mid;
        s_known = mid;
        d_known = dm;
      } else {
        hi = mid;
        s_in = mid;
        d_in = dm;
      }
    }
    return from + lo * (to - from);
  }
  return to;
}

}  // namespace mslsim::agents
