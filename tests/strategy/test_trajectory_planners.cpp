// The trapezoidal planner (§2.2.3), the cubic polynomial (4.1)-(4.13) with Algorithm 4.1 and
// the exact check, and velocity limiting (4.16).
#include <cmath>

#include <gtest/gtest.h>

#include "strategy/strategy.h"
#include "tests/strategy/random.h"

namespace mslsim::strategy {
namespace {

TEST(Trapezoid, StepwiseControlMatchesThePlannedMinimumTime) {
  // Rest to rest over 6 m at vmax 2, amax 1: T = 6 / 2 + 2 / 1 = 5 s; all four cases appear
  // when starting above vmax and moving away.
  const double dt = 1e-3;
  for (const auto& [v0, expect_cases] :
       {std::pair{0.0, 3}, std::pair{-1.0, 4}, std::pair{3.0, 4}}) {
    double x = 0.0, v = v0, t = 0.0;
    bool seen[5] = {false, false, false, false, false};
    while (t < 30.0) {
      const TrapezoidCommand c = trapezoid_command(x, v, 6.0, 2.0, 1.0, dt);
      seen[static_cast<int>(c.which)] = true;
      if (c.which == TrapezoidCase::Arrived) break;
      EXPECT_LE(std::abs(c.accel), 1.0 + 1e-12);
      x += v * dt + 0.5 * c.accel * dt * dt;
      v += c.accel * dt;
      t += dt;
    }
    const double planned = plan_trapezoid(0.0, v0, 6.0, 2.0, 1.0).duration();
    EXPECT_NEAR(x, 6.0, 0.01);
    EXPECT_NEAR(t, planned, 0.05) << "v0 = " << v0;
    int n = 0;
    for (int k = 0; k < 4; ++k) n += seen[k] ? 1 : 0;
    EXPECT_GE(n, expect_cases - 1);
  }
  EXPECT_NEAR(plan_trapezoid(0.0, 0.0, 6.0, 2.0, 1.0).duration(), 5.0, 1e-9);
}

TEST(Cubic, Figure41HandWorked) {
  // q(0) = 0, q'(0) = 1, q(5) = 2, q'(5) = -1: a0 = 0, a1 = 1, a2 = 0.04, a3 = -0.032.
  const Cubic1D c = cubic_1d(0, 0, 1, 5, 2, -1);
  EXPECT_NEAR(c.a0, 0.0, 1e-12);
  EXPECT_NEAR(c.a1, 1.0, 1e-12);
  EXPECT_NEAR(c.a2, 0.04, 1e-12);
  EXPECT_NEAR(c.a3, -0.032, 1e-12);
  // (4.10): extremum at 0.04 / 0.096 s, q' = 1 + 0.04^2 / 0.096; (4.13): |q''(5)| = 0.88.
  EXPECT_NEAR(cubic_max_speed(c), 1.0 + 0.0016 / 0.096, 1e-12);
  EXPECT_NEAR(cubic_max_accel(c), 0.88, 1e-12);
}

TEST(Cubic, ExactTwoDimensionalCheckAgainstDenseSampling) {
  test::Rng rng(81);
  for (int i = 0; i < 300; ++i) {
    const double T = rng.uniform(0.5, 5);
    const Cubic1D x = cubic_1d(0, rng.uniform(-3, 3), rng.uniform(-2, 2), T, rng.uniform(-3, 3),
                               rng.uniform(-2, 2));
    const Cubic1D y = cubic_1d(0, rng.uniform(-3, 3), rng.uniform(-2, 2), T, rng.uniform(-3, 3),
                               rng.uniform(-2, 2));
    double sampled = 0.0;
    for (int k = 0; k <= 20000; ++k) {
      const double t = T * k / 20000.0;
      sampled = std::max(sampled, std::hypot(x.qd(t), y.qd(t)));
    }
    const double exact = cubic_2d_max_speed(x, y);
    EXPECT_GE(exact, sampled - 1e-12);
    EXPECT_NEAR(exact, sampled, 1e-5);
    // The sampled Algorithm 4.1 and the exact check agree away from the boundary.
    const double vmax = exact * rng.uniform(0.5, 1.5);
    const double amax = 1e9;
    if (std::abs(vmax - exact) > 1e-3) {
      EXPECT_EQ(cubic_2d_feasible_exact(x, y, vmax, amax),
                cubic_2d_feasible_sampled(x, y, vmax, amax, 1e-4));
    }
    // 1D checks never exceed the 2D ones.
    EXPECT_LE(cubic_max_speed(x), exact + 1e-12);
  }
}

TEST(VelocityLimiting, Equation416) {
  // 3 m to the POI, ball there in 1.5 s: 2 m/s towards it; target 0.5 m behind the POI.
  const VelocityLimit v = velocity_limiting(Vec2(0, 0), Vec2(0, 3), 1.5, 0.5);
  EXPECT_NEAR(v.speed, 2.0, 1e-15);
  EXPECT_NEAR(v.velocity.y(), 2.0, 1e-15);
  EXPECT_NEAR(v.velocity.x(), 0.0, 1e-15);
  EXPECT_NEAR(v.target.y(), 3.5, 1e-15);
}

}  // namespace
}  // namespace mslsim::strategy
