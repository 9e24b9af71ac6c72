#include <gtest/gtest.h>

#include <cmath>

#include "agents/ball_filter.h"
#include "agents/bdf_estimator.h"
#include "test_random.h"

using namespace mslsim::agents;

namespace {

// The truth for a ball rolling with constant deceleration, by (3.4)-(3.6) written out here.
struct Rolling {
  V2 p0, dir;
  double v0, bdf;
  double speed(double t) const { return std::max(0.0, v0 + bdf * std::min(t, -v0 / bdf)); }
  V2 pos(double t) const {
    const double ts = std::min(t, -v0 / bdf);
    return p0 + dir * (v0 * ts + 0.5 * bdf * ts * ts);
  }
};

}  // namespace

TEST(RollBall, MatchesConstantDecelerationAndStops) {
  const BallMotionEstimate b{V2(1.0, 2.0), V2(3.0, 4.0)};  // 5 m/s
  const auto after = roll_ball(b, -0.5, 2.0);
  // 5 * 2 - 0.25 * 4 = 9 m along (0.6, 0.8); speed 4 m/s.
  EXPECT_NEAR(after.pos.x(), 1.0 + 0.6 * 9.0, 1e-12);
  EXPECT_NEAR(after.pos.y(), 2.0 + 0.8 * 9.0, 1e-12);
  EXPECT_NEAR(after.vel.norm(), 4.0, 1e-12);
  // Stops after 10 s, 25 m; later it stays there.
  const auto stopped = roll_ball(b, -0.5, 30.0);
  EXPECT_NEAR((stopped.pos - b.pos).norm(), 25.0, 1e-9);
  EXPECT_NEAR(stopped.vel.norm(), 0.0, 1e-12);
}

TEST(BallFilter, ConvergesToTheTrueRollingBall) {
  const auto params = WorldModelParams{};
  double pos_sq = 0.0, vel_sq = 0.0;
  const int runs = 200;
  for (int run = 0; run < runs; ++run) {
    test::Noise n(1000 + run);
    const double ang = n.uniform(-3.1, 3.1);
    const Rolling truth{V2(n.uniform(-3, 3), n.uniform(-3, 3)), V2(std::cos(ang), std::sin(ang)),
                        n.uniform(2.0, 5.0), -0.6};
    BallFilter f(params, -0.6);
    const double sigma = 0.05;
    const double dt = 1.0 / 68.0;
    double t = 0.0;
    for (int k = 0; k < 102; ++k, t += dt) {  // 1.5 s of frames
      const V2 z = truth.pos(t) + V2(n.normal(), n.normal()) * sigma;
      f.update(t, z, sigma);
    }
    const auto est = f.predict(t);
    pos_sq += (est.pos - truth.pos(t)).squaredNorm();
    const V2 v_true = truth.dir * truth.speed(t);
    vel_sq += (est.vel - v_true).squaredNorm();
  }
  // Far below the measurement noise (0.05 m per frame): the filter averages many frames.
  EXPECT_LT(std::sqrt(pos_sq / runs), 0.03);
  EXPECT_LT(std::sqrt(vel_sq / runs), 0.15);
}

TEST(BallFilter, PredictsAheadWithTheBelievedDeceleration) {
  const auto params = WorldModelParams{};
  BallFilter f(params, -0.6);
  const Rolling truth{V2(0, 0), V2(0, 1), 4.0, -0.6};
  const double dt = 1.0 / 68.0;
  double t = 0.0;
  for (int k = 0; k < 68; ++k, t += dt) f.update(t, truth.pos(t), 0.001);
  // 2 s ahead: the analytic position (3.5) at t + 2.
  const auto ahead = f.predict(t + 2.0);
  EXPECT_NEAR(ahead.pos.y(), truth.pos(t + 2.0).y(), 0.02);
  EXPECT_NEAR(ahead.vel.y(), truth.speed(t + 2.0), 0.02);
}

TEST(BallFilter, AKickTripsTheGateAndTheVelocityIsRelearnt) {
  const auto params = WorldModelParams{};
  BallFilter f(params, -0.6);
  test::Noise n(5);
  const double sigma = 0.04, dt = 1.0 / 68.0;
  double t = 0.0;
  for (int k = 0; k < 68; ++k, t += dt)
    f.update(t, V2(1.0, 1.0) + V2(n.normal(), n.normal()) * sigma, sigma);
  EXPECT_LT(f.predict(t).vel.norm(), 0.2);
  // Kicked at 6 m/s along +x at t_kick.
  const double t_kick = t;
  const Rolling kick{V2(1.0, 1.0), V2(1, 0), 6.0, -0.6};
  bool tripped = false;
  for (int k = 0; k < 20; ++k, t += dt) {
    tripped |= f.update(t, kick.pos(t - t_kick) + V2(n.normal(), n.normal()) * sigma, sigma);
  }
  EXPECT_TRUE(tripped);
  EXPECT_NEAR(f.predict(t - dt).vel.x(), kick.speed(t - dt - t_kick), 0.4);
}

TEST(BdfEstimator, RecoversTheTrueDecelerationFromNoisyRolling) {
  auto params = WorldModelParams{};
  // Five rolls of the ball on a field whose true BDF (-0.45) differs from the belief (-0.6).
  const double true_bdf = -0.45;
  BdfEstimator est(params);
  test::Noise n(77);
  const double sigma = 0.06, dt = 1.0 / 68.0;
  for (int roll = 0; roll < 5; ++roll) {
    const double ang = n.uniform(-3, 3);
    const Rolling truth{V2(0, 0), V2(std::cos(ang), std::sin(ang)), n.uniform(2.0, 3.5), true_bdf};
    for (double t = 0.0; truth.speed(t) > 0.0; t += dt) {
      est.add(t, truth.pos(t) + V2(n.normal(), n.normal()) * sigma, truth.speed(t));
    }
    est.interrupt();
  }
  ASSERT_TRUE(est.estimate().has_value());
  EXPECT_GE(est.segments(), 5);
  EXPECT_NEAR(*est.estimate(), true_bdf, 0.03);
}

TEST(BdfEstimator, ShortOrInterruptedRollingGivesNoEstimate) {
  auto params = WorldModelParams{};
  BdfEstimator est(params);
  const Rolling truth{V2(0, 0), V2(1, 0), 3.0, -0.6};
  const double dt = 1.0 / 68.0;
  // Interrupted every 0.5 s, shorter than the 1 s window.
  int k = 0;
  for (double t = 0.0; t < 3.0; t += dt, ++k) {
    est.add(t, truth.pos(t), truth.speed(t));
    if (k % 34 == 33) est.interrupt();
  }
  est.interrupt();
  EXPECT_FALSE(est.estimate().has_value());
}

// A placed ball seen from far (sigma 0.34 m at 6 m, CAMBADA's model) is kicked at 7 m/s: the gate
// misses the kick for a long time and the settled filter, sure of a standing ball, lags it. Told
// of the kick (the team knows its own kicks), the filter learns the pass from the next frames.
TEST(BallFilter, AKickTheTeamKnowsOfIsLearntFromFarAway) {
  const auto params = WorldModelParams{};
  double err_told = 0.0, err_untold = 0.0;
  const int runs = 100;
  for (int run = 0; run < runs; ++run) {
    for (bool told : {true, false}) {
      test::Noise n(5000 + run);
      const Rolling truth{V2(0.0, 0.0), V2(-0.95, -0.31).normalized(), 7.0, -0.6};
      BallFilter f(params, -0.6);
      const double sigma = 0.34, dt = 1.0 / 68.0;
      f.hold(0.0, truth.p0, V2::Zero());  // placed for the restart
      double t = dt;
      for (int k = 0; k < 68; ++k, t += dt)
        f.update(t, truth.p0 + V2(n.normal(), n.normal()) * sigma, sigma);
      const double t_kick = t;
      if (told) f.kicked(0.0);
      for (int k = 0; k < 34; ++k, t += dt)  // half a second of the pass
        f.update(t, truth.pos(t - t_kick) + V2(n.normal(), n.normal()) * sigma, sigma);
      const double e = (f.predict(t).vel - truth.dir * truth.speed(t - t_kick)).norm();
      (told ? err_told : err_untold) += e / runs;
    }
  }
  EXPECT_LT(err_told, 0.6);    // m/s, against a 7 m/s pass (0.36 measured)
  EXPECT_GT(err_untold, 1.0);  // the defect this guards against (1.6 measured)
}
