// The pass lane's margin (agents/pass_lane.h) against brute-force references: the lane sampled
// densely, each opponent's gap less its reach when the ball passes; hand-worked cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "agents/pass_lane.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- brute-force references -------------------------------------------------------------------

double reach(double along, const LaneThreat& th) {
  const double moving = std::max(0.0, along / th.ball_speed - th.reaction);
  return 0.5 * th.accel * moving * moving;
}

// The lane from -> to sampled at n + 1 evenly spaced points: fn(point, distance along).
template <class Fn>
void for_lane_samples(const V2& from, const V2& to, int n, Fn fn) {
  const double len = (to - from).norm();
  for (int i = 0; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    fn(V2(from + f * (to - from)), f * len);
  }
}

// The header's definition by a second method: the point of the lane nearest each opponent
// found by sampling, its clearance less the reach at the time the ball passes that point.
double sampled_closest_point_margin(const V2& from, const V2& to,
                                    const std::vector<strategy::Circle>& opps, const LaneThreat& th,
                                    int n) {
  double least = kInf;
  for (const auto& o : opps) {
    double best = kInf, at = 0.0;
    for_lane_samples(from, to, n, [&](const V2& q, double along) {
      const double d = (q - o.centre).norm();
      if (d < best) {
        best = d;
        at = along;
      }
    });
    least = std::min(least, best - o.radius - th.ball_radius - reach(at, th));
  }
  return least;
}

// The physical margin: the least, over every point of the lane, of the opponent's clearance
// to it less what it covers before the ball is there.
double sampled_interception_margin(const V2& from, const V2& to,
                                   const std::vector<strategy::Circle>& opps, const LaneThreat& th,
                                   int n) {
  double least = kInf;
  for (const auto& o : opps)
    for_lane_samples(from, to, n, [&](const V2& q, double along) {
      least = std::min(least, (q - o.centre).norm() - o.radius - th.ball_radius - reach(along, th));
    });
  return least;
}

}  // namespace

// ---- lane_margin -----------------------------------------------------------------------------

TEST(PassLane, LaneMarginHandWorkedCases) {
  const LaneThreat th{0.11, 8.0, 0.1, 2.5};
  const auto one = [&](const V2& from, const V2& to, const V2& c) {
    const std::vector<strategy::Circle> o{{c, 0.3}};
    return lane_margin(from, to, o, th);
  };
  // Beside the middle of an 8 m lane, 1 m off: at the nearest point gap 1 - 0.3 - 0.11 = 0.59;
  // the ball passes after 4 / 8 = 0.5 s, the opponent moves for 0.4 s: 0.5 * 2.5 * 0.16 = 0.2 m,
  // 0.39. A little further on its reach has grown faster than its distance: the least is lower.
  const double beside = one(V2(0, 0), V2(8, 0), V2(4, 1));
  EXPECT_LT(beside, 0.39);
  EXPECT_NEAR(beside, sampled_interception_margin(V2(0, 0), V2(8, 0), {{V2(4, 1), 0.3}}, th, 20000),
              1e-3);
  // Beyond the end of a 4 m lane, 2 m on: gap 1.59; the ball arrives at the end after 0.5 s.
  EXPECT_NEAR(one(V2(0, 0), V2(4, 0), V2(6, 0)), 1.39, 1e-12);
  // Behind the passer: the nearest point is the start, passed at t = 0: no reach.
  EXPECT_NEAR(one(V2(0, 0), V2(4, 0), V2(-1, 0)), 0.59, 1e-12);
  // Passed before the reaction is over (2 / 8 = 0.25 s < 0.5 s): the bare gap 0.8 - 0.41.
  {
    const LaneThreat slow{0.11, 8.0, 0.5, 2.5};
    const std::vector<strategy::Circle> o{{V2(2, 0.8), 0.3}};
    EXPECT_NEAR(lane_margin(V2(0, 0), V2(8, 0), o, slow), 0.39, 1e-12);
  }
  // On the lane: overlapping by 0.41 and 0.2 m more reach.
  EXPECT_NEAR(one(V2(0, 0), V2(8, 0), V2(4, 0)), -0.61, 1e-12);
  // A rotated copy of the first case (the lane along (3, 4) / 5, the opponent 1 m to its left).
  EXPECT_NEAR(one(V2(1, 1), V2(1 + 8 * 0.6, 1 + 8 * 0.8), V2(1 + 4 * 0.6 - 0.8, 1 + 4 * 0.8 + 0.6)),
              beside, 1e-9);
  // Several opponents: the worst counts; none: nothing to fear.
  const std::vector<strategy::Circle> two{{V2(4, 1), 0.3}, {V2(-1, 0), 0.3}};
  EXPECT_NEAR(lane_margin(V2(0, 0), V2(8, 0), two, th), beside, 1e-12);
  EXPECT_EQ(lane_margin(V2(0, 0), V2(8, 0), std::vector<strategy::Circle>{}, th), kInf);
}

TEST(PassLane, LaneMarginWithoutReachIsTheSampledClearance) {
  // No acceleration: the margin is the lane's clearance from the housings, which a dense
  // sampling of the segment gives to within its spacing.
  test::Noise n(101);
  const LaneThreat th{0.11, 8.0, 0.1, 0.0};
  for (int k = 0; k < 1000; ++k) {
    const V2 from(n.uniform(-7, 7), n.uniform(-11, 11)), to(n.uniform(-7, 7), n.uniform(-11, 11));
    std::vector<strategy::Circle> opps;
    const int m = 1 + k % 3;
    for (int i = 0; i < m; ++i)
      opps.push_back({V2(n.uniform(-7, 7), n.uniform(-11, 11)), n.uniform(0.2, 0.4)});
    const double expected = sampled_interception_margin(from, to, opps, th, 4000);
    // Sample spacing <= 27 m / 4000: the sampled minimum lies above the true one by < spacing^2 /
    // gap away from the lane, by < spacing on it.
    EXPECT_NEAR(lane_margin(from, to, opps, th), expected, 7e-3) << k;
    EXPECT_LE(lane_margin(from, to, opps, th), expected + 1e-12) << k;
  }
}

TEST(PassLane, LaneMarginIsNeverAboveTheClosestPointMargin) {
  // With the reach term: never more optimistic than the margin at each opponent's nearest point
  // (found here by sampling), which the least over the lane includes.
  test::Noise n(102);
  for (int k = 0; k < 1000; ++k) {
    const LaneThreat th{0.11, n.uniform(3.0, 10.0), n.uniform(0.0, 0.5), n.uniform(1.0, 4.0)};
    const V2 from(n.uniform(-7, 7), n.uniform(5, 11)), to(n.uniform(-7, 7), n.uniform(5, 11));
    std::vector<strategy::Circle> opps;
    const int m = 1 + k % 3;
    for (int i = 0; i < m; ++i) opps.push_back({V2(n.uniform(-7, 7), n.uniform(4, 11)), 0.3});
    const double expected = sampled_closest_point_margin(from, to, opps, th, 4000);
    // Spacing <= 15 m / 4000; the reach's slope a (t - reaction) / v is < 4 * 5 / 3 per metre.
    EXPECT_LE(lane_margin(from, to, opps, th), expected + 0.03) << k;
  }
}

TEST(PassLane, LaneMarginIsNeverBelowThePhysicalInterceptionMargin) {
  // The margin is taken at samples of the lane (and each nearest point), so it is never below
  // the least margin over every point of the lane, and close to it.
  test::Noise n(103);
  const LaneThreat th{0.11, 8.0, 0.1, 2.5};
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const V2 from(n.uniform() < 0.5 ? -6.5 : 6.5, 10.5), to(n.uniform(-4, 4), n.uniform(5, 10));
    std::vector<strategy::Circle> opps{{V2(n.uniform(-6, 6), n.uniform(4, 11)), 0.3}};
    const double code = lane_margin(from, to, opps, th);
    const double physical = sampled_interception_margin(from, to, opps, th, 3000);
    EXPECT_GE(code, physical - 2e-3) << k;
    EXPECT_NEAR(code, physical, 0.05) << k;
    if (code < 0.5) worst = std::max(worst, code - physical);
  }
  RecordProperty("lane_margin_optimism_below_0_5_m", std::to_string(worst));
}

// The opponent's reach keeps growing (quadratically) after the ball passes the lane's point
// nearest it while its distance to the lane grows only slowly at first, so it can meet the ball
// later along the lane (found as a bug in the nearest-point model, fixed). Hand-worked: a 10 m pass
// at 8 m/s along +x, an opponent (r 0.3) 1.5 m off the lane at x = 8: lane_margin = 1.5 - 0.41 -
// 0.5 * 2.5 * 0.9^2 = 0.0775, but at x = 8.45 (t = 1.056 s) the gap is sqrt(0.45^2 + 1.5^2) - 0.41
// = 1.156 and the reach 1.25 * 0.956^2 = 1.143: only 0.013 m. Over random corner passes the
// closest-point value is up to ~0.15 m optimistic at margins below 0.5 m (half the 0.3 m
// corner_lane_clearance).
TEST(PassLane, LaneMarginIsTheLeastOverTheWholeLane) {
  const LaneThreat th{0.11, 8.0, 0.1, 2.5};
  const std::vector<strategy::Circle> o{{V2(8, 1.5), 0.3}};
  const double physical = sampled_interception_margin(V2(0, 0), V2(10, 0), o, th, 10000);
  EXPECT_NEAR(physical, 0.013, 1e-3);
  EXPECT_NEAR(lane_margin(V2(0, 0), V2(10, 0), o, th), physical,
              0.005);  // not the nearest point's 0.0775
}
