// The ball's rolling against the thesis' prediction (3.4)-(3.6), and the slip-then-roll phase
// against the analytic result for a hollow sphere.
#include <gtest/gtest.h>

#include <cstdint>

#include "engine/random_stream.h"
#include "engine_test_support.h"

namespace mslsim::engine::testing {
namespace {

TEST(BallRolling, StopTimeDistanceAndSpeedFollowTheBdfEquations) {
  RandomStream rng(42);
  for (int c = 0; c < 40; ++c) {
    EngineParams p = quiet_params();
    p.ball.bdf = -(0.4 + 1.1 * rng.uniform());
    const double a = -p.ball.bdf;
    const double v0 = 0.5 + (std::min(4.0, std::sqrt(2.0 * a * 17.0)) - 0.5) * rng.uniform();
    const double dir = kPi / 2 + (rng.uniform() - 0.5) * 0.6;
    World w(p, 1);
    clear_robots(w);
    w.place_ball(0.0, -10.0, 0.0, v0 * std::cos(dir), v0 * std::sin(dir));
    const double t_stop = v0 / a;  // (3.4)
    const double t_half = 0.5 * t_stop;
    bool checked_half = false;
    while (ball_speed(w) > 0.0 && w.time() < 2.0 * t_stop + 1.0) {
      w.step();
      if (!checked_half && w.time() >= t_half) {
        checked_half = true;
        // (3.6): |v(t)| = |v0| + BDF t
        EXPECT_NEAR(ball_speed(w), v0 - a * w.time(), 1e-4) << "case " << c;
      }
    }
    EXPECT_NEAR(w.time(), t_stop, p.dt + 1e-9) << "case " << c;
    // (3.5) at t_stop: v0 t + 0.5 BDF t^2 = v0^2 / (2 |BDF|); the explicit step adds v0 dt / 2.
    const double dist = std::hypot(w.state().ball.x, w.state().ball.y + 10.0);
    EXPECT_NEAR(dist, v0 * v0 / (2.0 * a), v0 * p.dt + 1e-3) << "case " << c;
    EXPECT_FALSE(w.state().ball.sliding);
  }
}

TEST(BallRolling, DistanceAfterAGivenTimeBeforeStopping) {
  EngineParams p = quiet_params();
  World w(p, 1);
  clear_robots(w);
  w.place_ball(0.0, 0.0, 0.0, 3.0, 0.0);
  const int steps = static_cast<int>(std::lround(2.0 / p.dt));
  for (int k = 0; k < steps; ++k) w.step();
  const double t = w.time();
  EXPECT_NEAR(w.state().ball.x, 3.0 * t + 0.5 * p.ball.bdf * t * t, 3.0 * p.dt);  // (3.5)
  EXPECT_NEAR(w.state().ball.vx, 3.0 + p.ball.bdf * t, 1e-4);                     // (3.6)
}

// A hollow sphere (I = 2/3 m r^2) kicked without spin slides with friction mu g until
// v = omega r: v0 - mu g t = (m r^2 / I) mu g t, so t = v0 / (mu g (1 + m r^2 / I)) and then
// v = v0 / (1 + I / (m r^2)) = 0.6 v0.
TEST(BallRolling, SlipToRollMatchesTheHollowSphere) {
  const double inertia_ratio = 2.0 / 3.0;  // I / (m r^2), thin spherical shell
  for (double v0 : {2.0, 5.0, 8.0}) {
    for (double mu_g : {2.0, 3.9}) {
      EngineParams p = quiet_params();
      p.ball.model = BallModel::SlipThenRoll;
      p.ball.slide_to_roll_ratio = 1.0 / (1.0 + inertia_ratio);
      p.ball.slip_deceleration = mu_g;
      World w(p, 1);
      clear_robots(w);
      give_ball(w, Team::Home, 1, {0.0, -9.0, kPi / 2});
      ASSERT_TRUE(w.robot(Team::Home, 1).has_ball);
      w.command(Team::Home, 1, kick_command(v0));
      w.step();
      ASSERT_TRUE(has_event(w, EventKind::Touch));
      const double t_kick = w.time();
      EXPECT_TRUE(w.state().ball.sliding);
      // Move the robot out of the way so the ball rolls freely.
      w.set_robot_active(Team::Home, 1, false);
      double t_roll = -1.0, v_roll = 0.0;
      while (w.time() < t_kick + 10.0 && ball_speed(w) > 0.0) {
        w.step();
        if (t_roll < 0.0 && !w.state().ball.sliding) {
          t_roll = w.time() - t_kick;
          v_roll = ball_speed(w);
        }
      }
      const double t_expected = v0 / (mu_g * (1.0 + 1.0 / inertia_ratio));
      const double v_expected = v0 / (1.0 + inertia_ratio);
      EXPECT_NEAR(t_roll, t_expected, 2.0 * p.dt) << v0 << " " << mu_g;
      EXPECT_NEAR(v_roll, v_expected, -p.ball.bdf * 2.0 * p.dt + 1e-3) << v0 << " " << mu_g;
    }
  }
}

TEST(BallRolling, BdfModelNeverSlides) {
  EngineParams p = quiet_params();
  World w(p, 1);
  clear_robots(w);
  give_ball(w, Team::Home, 1, {0.0, 0.0, 0.0});
  w.command(Team::Home, 1, kick_command(6.0));
  w.step();
  EXPECT_FALSE(w.state().ball.sliding);
  EXPECT_NEAR(ball_speed(w), 6.0 + p.ball.bdf * 0.0, 0.01);
}

}  // namespace
}  // namespace mslsim::engine::testing
