// The §6.2 time-and-velocity planner and its 1D bang-bang core, against analytic optima and
// the limits over seeded random requests.
#include <cmath>

#include <gtest/gtest.h>

#include "strategy/strategy.h"
#include "tests/strategy/random.h"

namespace mslsim::strategy {
namespace {

// Largest |v| and |a| of a 1D profile (velocity is piecewise linear: the ends of pieces).
void profile_peaks(const Profile1D& p, double& vpeak, double& apeak) {
  double v = p.v0;
  vpeak = std::abs(v);
  apeak = 0.0;
  for (const auto& piece : p.pieces) {
    v += piece.accel * piece.duration;
    vpeak = std::max(vpeak, std::abs(v));
    apeak = std::max(apeak, std::abs(piece.accel));
  }
}

TEST(Planner1D, RestToRestBangBang) {
  // Triangle: T = 2 sqrt(d / a); trapezoid: T = d / v + v / a.
  EXPECT_NEAR(min_time_1d(0, 0, 4, 0, {10, 2}), 2 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(min_time_1d(0, 0, 4, 0, {1, 2}), 4.5, 1e-12);
  EXPECT_NEAR(min_time_1d(3, 0, -1, 0, {1, 2}), 4.5, 1e-12);
}

TEST(Planner1D, MovingStartHandWorked) {
  // v0 = 1, a = 1, d = 1, stop at the end: accelerate to sqrt(1.5), then brake to 0.
  const double vp = std::sqrt(1.5);
  EXPECT_NEAR(min_time_1d(0, 1, 1, 0, {10, 1}), (vp - 1) + vp, 1e-12);
  // Moving away from the target at 1 m/s, d = 0.5 behind: brake 1 s (0.5 m back), then 1 m
  // rest-to-rest: 2 s.
  EXPECT_NEAR(min_time_1d(0, -1, 0.5, 0, {10, 1}), 1.0 + 2.0, 1e-12);
  // Above vmax: brake from 3 to 2 at a = 1 (1 s, 2.5 m), cruise, brake 2 s (2 m) to stop at 10:
  // cruise 5.5 m at 2 m/s.
  EXPECT_NEAR(min_time_1d(0, 3, 10, 0, {2, 1}), 1.0 + 5.5 / 2.0 + 2.0, 1e-12);
}

TEST(Planner1D, MinimumTimeIsTheFeasibilityBoundary) {
  test::Rng rng(61);
  for (int i = 0; i < 1000; ++i) {
    const Limits1D lim{rng.uniform(0.5, 5), rng.uniform(0.5, 4)};
    const double x0 = rng.uniform(-5, 5), x1 = rng.uniform(-5, 5);
    const double v0 = rng.uniform(-lim.vmax, lim.vmax), v1 = rng.uniform(-lim.vmax, lim.vmax);
    const double T = min_time_1d(x0, v0, x1, v1, lim);
    ASSERT_TRUE(std::isfinite(T));
    EXPECT_TRUE(feasible_at_time_1d(x0, v0, x1, v1, lim, T * (1 + 1e-9) + 1e-12)) << i;
    if (T > 1e-6) {
      EXPECT_FALSE(feasible_at_time_1d(x0, v0, x1, v1, lim, T * (1 - 1e-6))) << i;
    }
  }
}

TEST(Planner1D, PlanAtTimeHitsEndStateWithinLimits) {
  test::Rng rng(62);
  int planned = 0;
  for (int i = 0; i < 1000; ++i) {
    const Limits1D lim{rng.uniform(0.5, 5), rng.uniform(0.5, 4)};
    const double x0 = rng.uniform(-5, 5), x1 = rng.uniform(-5, 5);
    const double v0 = rng.uniform(-lim.vmax, lim.vmax), v1 = rng.uniform(-lim.vmax, lim.vmax);
    const double T = min_time_1d(x0, v0, x1, v1, lim) * rng.uniform(1.0, 3.0) + 1e-9;
    const auto p = plan_at_time_1d(x0, v0, x1, v1, lim, T);
    if (!p) continue;
    ++planned;
    double x, v, a;
    p->evaluate(T, x, v, a);
    EXPECT_NEAR(p->duration(), T, 1e-9);
    EXPECT_NEAR(x, x1, 1e-7);
    EXPECT_NEAR(v, v1, 1e-9);
    double vpeak, apeak;
    profile_peaks(*p, vpeak, apeak);
    EXPECT_LE(vpeak, lim.vmax * (1 + 1e-9));
    EXPECT_LE(apeak, lim.amax * (1 + 1e-9));
  }
  EXPECT_GT(planned, 950);  // the rest fall in a reachable-time gap
}

TrajectoryRequest request(Vec2 p0, Vec2 v0, Vec2 p1, Vec2 v1, double vmax, double amax) {
  TrajectoryRequest r;
  r.from.pos = p0;
  r.from.vel = v0;
  r.to.pos = p1;
  r.to.vel = v1;
  r.vmax = vmax;
  r.amax = amax;
  return r;
}

TEST(Planner2D, StraightRestToRestIsTheBangBangOptimum) {
  // Along an axis and along the diagonal the norm-bounded optimum is the 1D one over |d|.
  const auto a = plan_trajectory(request({0, 0}, {0, 0}, {3, 0}, {0, 0}, 2, 1.5));
  ASSERT_TRUE(a.feasible) << a.reason;
  EXPECT_NEAR(a.duration, 3.0 / 2.0 + 2.0 / 1.5, 1e-6);
  const auto b = plan_trajectory(request({0, 0}, {0, 0}, {3, 3}, {0, 0}, 2, 1.5));
  ASSERT_TRUE(b.feasible) << b.reason;
  EXPECT_NEAR(b.duration, std::sqrt(18.0) / 2.0 + 2.0 / 1.5, 1e-6);
  const auto c = plan_trajectory(request({1, 1}, {0, 0}, {1, 2}, {0, 0}, 5, 1));
  ASSERT_TRUE(c.feasible) << c.reason;
  EXPECT_NEAR(c.duration, 2.0, 1e-6);
}

void check_trajectory(const Trajectory& tr, const TrajectoryRequest& rq, bool expect_end) {
  const auto samples = tr.samples(0.005);
  ASSERT_FALSE(samples.empty());
  EXPECT_DOUBLE_EQ(samples.front().t, 0.0);
  EXPECT_DOUBLE_EQ(samples.back().t, tr.duration);
  EXPECT_NEAR((samples.front().state.pos - rq.from.pos).norm(), 0.0, 1e-12);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    EXPECT_LE(samples[k].state.vel.norm(), rq.vmax * (1 + 1e-6));
    if (k > 0) {  // finite-difference acceleration between samples
      const double dt = samples[k].t - samples[k - 1].t;
      if (dt > 1e-6) {
        EXPECT_LE((samples[k].state.vel - samples[k - 1].state.vel).norm() / dt,
                  rq.amax * (1 + 1e-6));
      }
    }
  }
  if (expect_end) {
    EXPECT_NEAR((samples.back().state.pos - rq.to.pos).norm(), 0.0, 1e-6);
    EXPECT_NEAR((samples.back().state.vel - rq.to.vel).norm(), 0.0, 1e-6);
  }
}

TEST(Planner2D, RandomRequestsRespectLimitsAndArrive) {
  test::Rng rng(63);
  int feasible = 0, timed = 0;
  for (int i = 0; i < 1000; ++i) {
    const double vmax = rng.uniform(1, 5), amax = rng.uniform(1, 4);
    const Vec2 v0 = rng.vec(-1, 1).normalized() * rng.uniform(0, 0.9 * vmax);
    const Vec2 v1 = rng.vec(-1, 1).normalized() * rng.uniform(0, 0.9 * vmax);
    auto rq = request(rng.vec(-6, 6), v0, rng.vec(-6, 6), v1, vmax, amax);
    const auto fast = plan_trajectory(rq);
    check_trajectory(fast, rq, fast.feasible);
    // Never faster than the norm bounds allow on either axis alone.
    const double lb =
        std::max(min_time_1d(rq.from.pos.x(), v0.x(), rq.to.pos.x(), v1.x(), {vmax, amax}),
                 min_time_1d(rq.from.pos.y(), v0.y(), rq.to.pos.y(), v1.y(), {vmax, amax}));
    EXPECT_GE(fast.duration, lb - 1e-9);
    if (!fast.feasible) continue;
    ++feasible;
    rq.time = fast.duration * rng.uniform(1.0, 2.0);
    const auto slow = plan_trajectory(rq);
    check_trajectory(slow, rq, slow.feasible);
    if (slow.feasible) {
      ++timed;
      EXPECT_NEAR(slow.duration, *rq.time, 1e-12);
    }
  }
  EXPECT_GT(feasible, 900);
  EXPECT_GT(timed, 0.9 * feasible);
}

TEST(Planner2D, TooLittleTimeIsBestEffortWithReason) {
  auto rq = request({0, 0}, {0, 0}, {4, 0}, {1, 0}, 2, 1);
  const auto fast = plan_trajectory(rq);
  ASSERT_TRUE(fast.feasible);
  rq.time = 0.5 * fast.duration;
  const auto tr = plan_trajectory(rq);
  EXPECT_FALSE(tr.feasible);
  EXPECT_NE(tr.reason.find("too short"), std::string::npos) << tr.reason;
  EXPECT_NEAR(tr.duration, fast.duration, 1e-9);
  check_trajectory(tr, rq, true);
}

TEST(Planner2D, EndVelocitiesAtVmaxInDifferentDirections) {
  // No single speed box holds (3, 0) and (0, -3) at vmax 3: the straight start/end phases
  // take over; still within the limits and exact at the end.
  auto rq = request({0, 0}, {3, 0}, {0, 0}, {0, -3}, 3, 2.5);
  const auto tr = plan_trajectory(rq);
  ASSERT_TRUE(tr.feasible) << tr.reason;
  check_trajectory(tr, rq, true);
  // Arriving at full speed across the direction of travel.
  auto rq2 = request({0, 0}, {0, 0}, {1, 1}, {5, 0}, 5, 2.5);
  const auto tr2 = plan_trajectory(rq2);
  ASSERT_TRUE(tr2.feasible) << tr2.reason;
  check_trajectory(tr2, rq2, true);
  EXPECT_LT(tr2.duration, 2.0 * (5.0 / 2.5) + 2.0);  // not a crawl through a thin speed box
  rq2.time = tr2.duration + 3.0;
  const auto tr3 = plan_trajectory(rq2);
  ASSERT_TRUE(tr3.feasible) << tr3.reason;
  EXPECT_NEAR(tr3.duration, *rq2.time, 1e-12);
  check_trajectory(tr3, rq2, true);
}

TEST(Planner2D, OverspeedStartOrTargetIsReported) {
  const auto a = plan_trajectory(request({0, 0}, {10, 0}, {1, 1}, {0, 0}, 5, 2.5));
  EXPECT_FALSE(a.feasible);
  EXPECT_NE(a.reason.find("start speed"), std::string::npos);
  const auto b = plan_trajectory(request({0, 0}, {0, 0}, {1, 1}, {10, 0}, 5, 2.5));
  EXPECT_FALSE(b.feasible);
  EXPECT_NE(b.reason.find("target speed"), std::string::npos);
  EXPECT_NEAR(b.at(b.duration).vel.x(), 5.0, 1e-6);  // towards the clipped velocity
}

TEST(Planner2D, RotationIsSynchronised) {
  auto rq = request({0, 0}, {0, 0}, {1, 0}, {0, 0}, 2, 2);
  rq.plan_rotation = true;
  rq.from.theta = 0.0;
  rq.to.theta = 3.0;
  rq.omega_max = 1.0;
  rq.alpha_max = 1.0;
  const auto tr = plan_trajectory(rq);
  ASSERT_TRUE(tr.feasible) << tr.reason;
  // Rotation rest-to-rest of 3 rad at 1 rad/s, 1 rad/s^2: 3 / 1 + 1 / 1 = 4 s sets the time.
  EXPECT_NEAR(tr.duration, 4.0, 1e-6);
  const MotionState end = tr.at(tr.duration);
  EXPECT_NEAR(end.theta, 3.0, 1e-7);
  EXPECT_NEAR(end.pos.x(), 1.0, 1e-7);
  EXPECT_NEAR(end.vel.norm(), 0.0, 1e-7);
}

}  // namespace
}  // namespace mslsim::strategy
