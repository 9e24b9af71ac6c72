// Ball prediction (3.4)-(3.6), Listing 3.1, and the slide-then-roll belief, against
// hand-worked kinematics.
#include <cmath>

#include <gtest/gtest.h>

#include "strategy/strategy.h"
#include "tests/strategy/random.h"

namespace mslsim::strategy {
namespace {

TEST(BallPrediction, HandWorkedConstantDeceleration) {
  // 3 m/s along (0.6, 0.8) at BDF -0.6: after 2 s, 3*2 - 0.3*4 = 4.8 m and 1.8 m/s (3.5), (3.6).
  const BallMotion ball{Vec2(1, 1), Vec2(1.8, 2.4), 0.0};
  const BallBelief belief{-0.6};
  const BallMotion b = predict_ball(ball, 2.0, belief);
  EXPECT_NEAR(b.pos.x(), 1 + 0.6 * 4.8, 1e-12);
  EXPECT_NEAR(b.pos.y(), 1 + 0.8 * 4.8, 1e-12);
  EXPECT_NEAR(b.vel.norm(), 1.8, 1e-12);
  // (3.4): stops after 5 s, 7.5 m; later times stay there.
  EXPECT_NEAR(ball_stop_time(ball, belief), 5.0, 1e-12);
  EXPECT_NEAR(ball_stop_distance(ball, belief), 7.5, 1e-12);
  const BallMotion late = predict_ball(ball, 100.0, belief);
  EXPECT_NEAR((late.pos - ball.pos).norm(), 7.5, 1e-12);
  EXPECT_EQ(late.vel.norm(), 0.0);
}

TEST(BallPrediction, TimeToDistance) {
  const BallMotion ball{Vec2(0, 0), Vec2(3, 0), 0.0};
  const BallBelief belief{-0.6};
  // 4.8 m is reached at 2 s (the example above); 10 m is never reached: 7.5 m at 5 s.
  const BallTravel a = ball_time_to_distance(ball, 4.8, belief);
  EXPECT_TRUE(a.reached);
  EXPECT_NEAR(a.time, 2.0, 1e-12);
  const BallTravel b = ball_time_to_distance(ball, 10.0, belief);
  EXPECT_FALSE(b.reached);
  EXPECT_NEAR(b.time, 5.0, 1e-12);
  EXPECT_NEAR(b.dist_reached, 7.5, 1e-12);
}

TEST(BallPrediction, TimeToDistanceInvertsPrediction) {
  test::Rng rng(51);
  for (int i = 0; i < 1000; ++i) {
    BallBelief belief{-rng.uniform(0.3, 1.5)};
    if (i % 2) {
      belief.model = BallModel::SlideThenRoll;
      belief.slide_decel = -rng.uniform(2, 5);
    }
    const Vec2 v = rng.vec(-8, 8);
    const BallMotion ball{rng.vec(-5, 5), v, 0.61 * v.norm()};
    const double t = rng.uniform(0, ball_stop_time(ball, belief));
    const double d = (predict_ball(ball, t, belief).pos - ball.pos).norm();
    const BallTravel tr = ball_time_to_distance(ball, d, belief);
    ASSERT_TRUE(tr.reached);
    EXPECT_NEAR(tr.time, t, 1e-7 * (1 + t));
  }
}

TEST(BallPrediction, SlideThenRollHandWorked) {
  // 5 m/s sliding at -4 m/s^2 until 3.05 m/s (0.61 x 5): 0.4875 s, 5*0.4875 - 2*0.4875^2 m;
  // then rolling at -0.6 for 3.05 / 0.6 s.
  BallBelief belief{-0.6, BallModel::SlideThenRoll, -4.0, 0.61};
  const BallMotion ball{Vec2(0, 0), Vec2(0, 5), 3.05};
  const double t1 = 1.95 / 4.0;
  const double d1 = 5 * t1 - 2 * t1 * t1;
  EXPECT_NEAR(ball_stop_time(ball, belief), t1 + 3.05 / 0.6, 1e-12);
  EXPECT_NEAR(ball_stop_distance(ball, belief), d1 + 3.05 * 3.05 / 1.2, 1e-12);
  const BallMotion b = predict_ball(ball, t1 + 1.0, belief);
  EXPECT_NEAR(b.vel.y(), 3.05 - 0.6, 1e-12);
  EXPECT_NEAR(b.pos.y(), d1 + 3.05 - 0.3, 1e-12);
}

TEST(BallPrediction, TrajectoryLine) {
  const Segment s = ball_trajectory(BallMotion{Vec2(1, 2), Vec2(0, -2), 0.0}, 36.0);
  EXPECT_NEAR(s.b.x(), 1.0, 1e-15);
  EXPECT_NEAR(s.b.y(), -34.0, 1e-15);
}

TEST(BallPrediction, InterceptByAStandingRobot) {
  // A ball rolling at 4 m/s at BDF -0.5 straight at a robot 5 m away with reach 0.4 m and no
  // motion (amax = 0): it arrives at 4.6 m: 4 t - 0.25 t^2 = 4.6.
  const BallMotion ball{Vec2(0, 0), Vec2(4, 0), 0.0};
  const RobotReach robot{Vec2(5, 0), Vec2::Zero(), 0.4, 0.0, 0.0};
  const BallIntercept hit = ball_intercept(ball, BallBelief{-0.5}, robot, 5.0, 0.01);
  ASSERT_TRUE(hit.found);
  EXPECT_NEAR(hit.t, (4 - std::sqrt(16 - 4.6)) / 0.5, 1e-9);
  EXPECT_NEAR(hit.point.x(), 4.6, 1e-9);
  // A robot 0.3 m off the line with amax 1 meets the ball before it passes by, at the edge of
  // its reach 0.4 + t^2 / 2.
  const RobotReach mover{Vec2(1.5, 0.3), Vec2::Zero(), 0.4, 3.0, 1.0};
  const BallIntercept m = ball_intercept(ball, BallBelief{-0.5}, mover, 5.0, 0.01);
  ASSERT_TRUE(m.found);
  const double grow = 0.5 * m.t * m.t;
  EXPECT_NEAR((m.point - mover.pos).norm(), 0.4 + grow, 1e-6);
}

// The plain definition of the scan: every sample's gap evaluated with predict_ball, the first
// closed one refined by 60 halvings.
BallIntercept every_sample_intercept(const BallMotion& ball, const BallBelief& belief,
                                     const RobotReach& robot, double horizon, double step) {
  auto gap = [&](double t) {
    const double tv = robot.amax > 0.0 ? robot.vmax / robot.amax : 0.0;
    const double grow =
        t <= tv ? 0.5 * robot.amax * t * t : 0.5 * robot.amax * tv * tv + robot.vmax * (t - tv);
    return (predict_ball(ball, t, belief).pos - (robot.pos + robot.vel * t)).norm() -
           (robot.reach_radius + grow);
  };
  BallIntercept out;
  double prev = 0.0;
  if (gap(0.0) <= 0.0) {
    out.found = true;
  } else {
    for (double t = step; t <= horizon + 1e-12; t += step) {
      if (gap(t) <= 0.0) {
        double lo = prev, hi = t;
        for (int i = 0; i < 60; ++i) {
          const double mid = 0.5 * (lo + hi);
          (gap(mid) <= 0.0 ? hi : lo) = mid;
        }
        out.found = true;
        out.t = hi;
        break;
      }
      prev = t;
    }
  }
  if (out.found) out.point = predict_ball(ball, out.t, belief).pos;
  return out;
}

TEST(BallPrediction, InterceptSkipsOnlySamplesThatCannotClose) {
  // The scan skips samples the gap cannot have closed by and stops halving once the bracket's
  // ends are adjacent: the same first sample and the same time, bit for bit, as evaluating
  // every sample, for both ball models, robots standing and moving, met and missed balls.
  test::Rng rng(20261217);
  int found = 0;
  for (int k = 0; k < 1000; ++k) {
    BallBelief belief{rng.uniform(-1.5, -0.3)};
    BallMotion ball{rng.vec(-6.0, 6.0), rng.vec(-8.0, 8.0), 0.0};
    if (k % 3 == 0) {
      belief.model = BallModel::SlideThenRoll;
      ball.roll_speed = belief.slide_to_roll * ball.vel.norm();
    }
    const RobotReach robot{rng.vec(-6.0, 6.0), rng.vec(-3.0, 3.0), rng.uniform(0.2, 0.5),
                           k % 5 == 0 ? 0.0 : rng.uniform(1.0, 5.0),
                           k % 7 == 0 ? 0.0 : rng.uniform(0.5, 3.0)};
    const double horizon = ball_stop_time(ball, belief);
    const double step = k % 2 == 0 ? 0.02 : 0.01;
    const BallIntercept a = ball_intercept(ball, belief, robot, horizon, step);
    const BallIntercept b = every_sample_intercept(ball, belief, robot, horizon, step);
    ASSERT_EQ(a.found, b.found) << "case " << k;
    EXPECT_EQ(a.t, b.t) << "case " << k;
    EXPECT_EQ(a.point.x(), b.point.x()) << "case " << k;
    EXPECT_EQ(a.point.y(), b.point.y()) << "case " << k;
    found += a.found;
  }
  // Both kinds of case are covered.
  EXPECT_GT(found, 100);
  EXPECT_LT(found, 900);
}

}  // namespace
}  // namespace mslsim::strategy
