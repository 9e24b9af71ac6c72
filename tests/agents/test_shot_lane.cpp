// The ball holder's shot lane (agents/shot_lane.h): a worked case by hand, then properties over
// random lanes and ways, checked by dense sampling of the way (a second method, not the
// sampling-and-bisection of the code).
#include <gtest/gtest.h>

#include <cmath>

#include "agents/shot_lane.h"
#include "tests/agents/test_random.h"

using namespace mslsim::agents;

namespace {

ShotLane worked_lane() {
  ShotLane l;
  l.ball = V2(0.0, 0.0);
  l.post_left = V2(-1.0, 10.0);
  l.post_right = V2(1.0, 10.0);
  l.margin = 0.5;
  return l;
}

// A random lane to the goal line y = 11 (posts at +-half): ball x in [-bx, bx], y in [y0, y1];
// drawn in the order ball x, ball y, half, margin.
ShotLane random_goal_lane(mslsim::agents::test::Noise& noise, double bx, double y0, double y1,
                          double half_lo, double half_hi, double margin_lo, double margin_hi) {
  ShotLane l;
  const double x = noise.uniform(-bx, bx);
  const double y = noise.uniform(y0, y1);
  l.ball = V2(x, y);
  const double half = noise.uniform(half_lo, half_hi);
  l.post_left = V2(-half, 11.0);
  l.post_right = V2(half, 11.0);
  l.margin = noise.uniform(margin_lo, margin_hi);
  return l;
}

// Independent distance to the triangle: the least distance over a fine grid of its points.
double brute_distance(const ShotLane& l, const V2& p) {
  double best = 1e9;
  constexpr int n = 400;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double a = static_cast<double>(i) / n, b = static_cast<double>(j) / n;
      const V2 q = l.ball + a * (l.post_left - l.ball) + b * (l.post_right - l.ball);
      best = std::min(best, (q - p).norm());
    }
  return best;
}

}  // namespace

TEST(ShotLane, DistanceIsZeroInsideAndMatchesTheEdgeLineOutside) {
  const ShotLane l = worked_lane();
  EXPECT_DOUBLE_EQ(shot_lane_distance(l, V2(0.0, 5.0)), 0.0);
  // Beside the left edge (the line through (0,0) and (-1,10), normal (10,1)/sqrt(101)).
  EXPECT_NEAR(shot_lane_distance(l, V2(-3.0, 5.0)), std::abs(10.0 * -3.0 + 5.0) / std::sqrt(101.0),
              1e-12);
  // Behind the ball: the distance to the ball vertex.
  EXPECT_NEAR(shot_lane_distance(l, V2(0.0, -2.0)), 2.0, 1e-12);
  // Beyond the goal line, between the posts: to the mouth.
  EXPECT_NEAR(shot_lane_distance(l, V2(0.3, 11.5)), 1.5, 1e-12);
  mslsim::agents::test::Noise noise(7);
  for (int k = 0; k < 50; ++k) {
    const V2 p(noise.uniform(-4, 4), noise.uniform(-3, 13));
    EXPECT_NEAR(shot_lane_distance(l, p), brute_distance(l, p), 0.03) << p.transpose();
  }
}

TEST(ShotLane, AWayAcrossTheLaneStopsAtItsEdge) {
  const ShotLane l = worked_lane();
  // From the left across y = 5: the edge where |10 x + 5| / sqrt(101) = 0.5, x < 0.
  const V2 hold = clear_of_shot_lane(l, V2(-3.0, 5.0), V2(3.0, 5.0));
  EXPECT_NEAR(hold.x(), (-5.0 - 0.5 * std::sqrt(101.0)) / 10.0, 1e-6);
  EXPECT_NEAR(hold.y(), 5.0, 1e-12);
  // A way that stays on one side, or passes behind the ball, is kept.
  EXPECT_EQ(clear_of_shot_lane(l, V2(-3.0, 5.0), V2(-3.0, 9.0)), V2(-3.0, 9.0));
  EXPECT_EQ(clear_of_shot_lane(l, V2(-3.0, -1.0), V2(3.0, -1.0)), V2(3.0, -1.0));
}

TEST(ShotLane, FromInsideTheWayOutIsOnTheTargetsSideAndFromBesideStraightAway) {
  const ShotLane l = worked_lane();
  // On the centre line, target to the right: out to the right, to the inflated edge.
  const V2 out = clear_of_shot_lane(l, V2(0.0, 5.0), V2(4.0, 4.0));
  EXPECT_GT(out.x(), 0.0);
  EXPECT_NEAR(shot_lane_distance(l, out), 0.5, 1e-6);
  // Just beside the left edge, inside the margin: straight away from that edge.
  const V2 near_edge(-0.55, 5.0);  // 0.0498 m left of the edge x = -0.5
  const V2 away = clear_of_shot_lane(l, near_edge, V2(4.0, 5.0));
  EXPECT_NEAR(shot_lane_distance(l, away), 0.5, 1e-6);
  EXPECT_LT(away.x(), near_edge.x());
}

TEST(ShotLane, PropertiesOverRandomLanesAndWays) {
  mslsim::agents::test::Noise noise(2026);
  int crossed = 0;
  for (int k = 0; k < 1000; ++k) {
    const ShotLane l = random_goal_lane(noise, 5, 2, 9, 0.8, 1.2, 0.3, 0.6);
    const V2 from(noise.uniform(-6, 6), noise.uniform(0, 11));
    const V2 to(noise.uniform(-6, 6), noise.uniform(0, 11));
    const V2 r = clear_of_shot_lane(l, from, to);
    if (shot_lane_distance(l, from) < l.margin) {
      EXPECT_GE(shot_lane_distance(l, r), l.margin * (1.0 - 1e-9)) << k;
      continue;
    }
    // Dense sampling of the way: where it first comes within the margin, if it does.
    constexpr int n = 20000;
    double first_in = 2.0;
    for (int i = 0; i <= n; ++i) {
      const double s = static_cast<double>(i) / n;
      if (shot_lane_distance(l, from + s * (to - from)) < l.margin) {
        first_in = s;
        break;
      }
    }
    // The result lies on the way ...
    const V2 d = to - from;
    const double s_r = d.squaredNorm() > 0.0 ? (r - from).dot(d) / d.squaredNorm() : 0.0;
    EXPECT_NEAR((from + s_r * d - r).norm(), 0.0, 1e-9) << k;
    if (first_in > 1.0) {
      EXPECT_EQ(r, to) << k;  // ... and is the target when the way is clear,
    } else {
      ++crossed;  // ... else at the edge, before the way first enters.
      EXPECT_LE(s_r, first_in + 1e-9) << k;
      EXPECT_GE(s_r, first_in - 2.0 / n - 1e-6) << k;
      EXPECT_NEAR(shot_lane_distance(l, r), l.margin, 1e-3) << k;
    }
  }
  EXPECT_GT(crossed, 100);  // the random ways do cross often enough for the test to mean something
}

namespace {

// The way's search by its plain definition: every one of the 64 samples' distances evaluated,
// the first one within the margin refined by 30 halvings (the robot starting outside the margin).
V2 clear_evaluating_every_sample(const ShotLane& lane, const V2& from, const V2& to) {
  double prev = 0.0;
  for (int k = 1; k <= 64; ++k) {
    const double s = static_cast<double>(k) / 64;
    if (shot_lane_distance(lane, from + s * (to - from)) >= lane.margin) {
      prev = s;
      continue;
    }
    double lo = prev, hi = s;
    for (int it = 0; it < 30; ++it) {
      const double mid = 0.5 * (lo + hi);
      (shot_lane_distance(lane, from + mid * (to - from)) >= lane.margin ? lo : hi) = mid;
    }
    return from + lo * (to - from);
  }
  return to;
}

TEST(ShotLane, SkippedSamplesCannotBeInTheLane) {
  // Samples that cannot have come within the margin (the distance changes by at most the way
  // moved) are skipped: the same stopping point, bit for bit, as evaluating every sample.
  test::Noise n(2026);
  int stopped = 0, compared = 0;
  for (int k = 0; k < 4000; ++k) {
    const ShotLane l = random_goal_lane(n, 5.0, 0.0, 9.0, 0.3, 1.2, 0.3, 0.8);
    const V2 from(n.uniform(-7.0, 7.0), n.uniform(-2.0, 11.0));
    const V2 to(n.uniform(-7.0, 7.0), n.uniform(-2.0, 11.0));
    if (shot_lane_distance(l, from) < l.margin) continue;  // the other branch: no way search
    ++compared;
    const V2 a = clear_of_shot_lane(l, from, to);
    const V2 b = clear_evaluating_every_sample(l, from, to);
    EXPECT_EQ(a.x(), b.x()) << k;
    EXPECT_EQ(a.y(), b.y()) << k;
    stopped += b != to;
  }
  EXPECT_GT(compared, 2000);
  EXPECT_GT(stopped, 300);  // many ways do enter the lane
}

TEST(ShotLane, BisectionStepsDecidedByTheBoundAreThoseOfTheDistance) {
  // Ways aimed into the lane (head-on and oblique, short and long): the edge's halvings that the
  // distance bound decides go the way the distance would send them, bit for bit the same edge.
  test::Noise n(2027);
  int stopped = 0;
  for (int k = 0; k < 4000; ++k) {
    const ShotLane l = random_goal_lane(n, 4.0, 0.0, 8.0, 0.3, 1.2, 0.3, 0.8);
    const double post = l.post_right.x();
    const V2 inside = l.ball + n.uniform(0.1, 0.9) * (V2(n.uniform(-post, post), 11.0) - l.ball);
    const double a = n.uniform(-3.14159, 3.14159);
    const V2 from = inside + n.uniform(l.margin + 0.05, 6.0) * V2(std::cos(a), std::sin(a));
    const V2 to = from + n.uniform(0.5, 2.0) * (inside - from);
    if (shot_lane_distance(l, from) < l.margin) continue;
    const V2 got = clear_of_shot_lane(l, from, to);
    const V2 want = clear_evaluating_every_sample(l, from, to);
    EXPECT_EQ(got.x(), want.x()) << k;
    EXPECT_EQ(got.y(), want.y()) << k;
    stopped += want != to;
  }
  EXPECT_GT(stopped, 2000);
}

}  // namespace
