// The ball handler: captures only with the mouth towards the ball and below the speed
// threshold (certain up to 3 m/s, linear to 0 at 7 m/s), holds within the with-ball limits,
// loses the ball otherwise, and the kicker.
#include <gtest/gtest.h>

#include "engine_test_support.h"

namespace mslsim::engine::testing {
namespace {

// A ball rolled from `distance` at bearing `bearing` (robot frame, robot at the origin facing
// +x) straight at the robot centre with `speed`. Returns whether it was captured.
bool roll_at_robot(double bearing, double speed, std::uint64_t seed = 1, bool handler = true,
                   double distance = 1.0) {
  World w(quiet_params(), seed);
  clear_robots(w);
  add_robot(w, Team::Home, 1, {0.0, 0.0, 0.0});
  DriveCommand cmd;
  cmd.handler_on = handler;
  w.command(Team::Home, 1, cmd);
  w.place_ball(distance * std::cos(bearing), distance * std::sin(bearing), 0.0,
               -speed * std::cos(bearing), -speed * std::sin(bearing));
  for (int k = 0; k < 1000; ++k) {
    w.step();
    if (w.robot(Team::Home, 1).has_ball) return true;
  }
  return false;
}

TEST(BallHandler, CapturesASlowBallArrivingInTheMouth) {
  World w(quiet_params(), 1);
  clear_robots(w);
  add_robot(w, Team::Home, 1, {0.0, 0.0, 0.0});
  w.command(Team::Home, 1, DriveCommand{});
  w.place_ball(2.0, 0.0, 0.0, -2.0, 0.0);
  bool capture_event = false;
  for (int k = 0; k < 1000 && !w.robot(Team::Home, 1).has_ball; ++k) {
    w.step();
    for (const Event& e : w.events())
      capture_event |= e.kind == EventKind::Touch && e.how == TouchHow::Capture;
  }
  ASSERT_TRUE(w.robot(Team::Home, 1).has_ball);
  EXPECT_TRUE(capture_event);
  const auto holder = w.ball_holder();
  ASSERT_TRUE(holder);
  EXPECT_EQ(holder->first, Team::Home);
  // At the mouth, handler_depth inside the front face (at most 1/3 of the diameter: rule).
  const EngineParams& p = w.params();
  EXPECT_NEAR(w.state().ball.x, kMouth.x + p.ball.radius - p.robot.handler_depth, 1e-6);
  EXPECT_LE(p.robot.handler_depth, 2.0 * p.ball.radius / 3.0);
  EXPECT_NEAR(w.state().ball.y, 0.0, 1e-6);
}

TEST(BallHandler, CapturesOnlyWithTheMouthTowardsTheBall) {
  for (double deg : {0.0, 8.0, -12.0, 17.0})
    EXPECT_TRUE(roll_at_robot(deg * kPi / 180, 2.0)) << deg;
  for (double deg : {30.0, -45.0, 90.0, 180.0, -135.0})
    EXPECT_FALSE(roll_at_robot(deg * kPi / 180, 2.0)) << deg;
  EXPECT_FALSE(roll_at_robot(0.0, 2.0, 1, /*handler=*/false));
}

TEST(BallHandler, CapturesOnlyBelowTheSpeedThreshold) {
  EXPECT_TRUE(roll_at_robot(0.0, 1.0));
  EXPECT_TRUE(roll_at_robot(0.0, 2.8));
  for (std::uint64_t seed = 1; seed <= 20; ++seed) EXPECT_FALSE(roll_at_robot(0.0, 7.5, seed));
  // Half-way between 3 and 7 m/s the probability is about one half (entry speed ~4.94 m/s:
  // (7 - 4.94) / 4 = 0.51).
  int captured = 0;
  const int n = 200;
  for (std::uint64_t seed = 1; seed <= n; ++seed) captured += roll_at_robot(0.0, 5.0, seed);
  EXPECT_NEAR(static_cast<double>(captured) / n, 0.51, 0.12);
}

TEST(BallHandler, HoldsTheBallWithinTheWithBallLimits) {
  World w(quiet_params(), 1);
  clear_robots(w);
  give_ball(w, Team::Home, 1, {0.0, -5.0, kPi / 2});
  ASSERT_TRUE(w.robot(Team::Home, 1).has_ball);
  const EngineParams& p = w.params();
  DriveCommand fast;
  fast.vx = 4.0;     // more than the 1.5 m/s allowed with the ball
  fast.omega = 0.5;  // a curve of 1.5 m/s x 0.5 rad/s needs 0.75 m/s^2, within the 1 m/s^2
  w.command(Team::Home, 1, fast);
  double prev = 0.0;
  for (int k = 0; k < 1500; ++k) {
    w.step();
    const RobotState& r = w.robot(Team::Home, 1);
    ASSERT_TRUE(r.has_ball) << "step " << k;
    const double speed = std::hypot(r.vx, r.vy);
    EXPECT_LE(speed, p.robot.with_ball_forward + 1e-5);
    EXPECT_LE(speed - prev, p.robot.with_ball_accel * p.dt + 1e-5);
    prev = speed;
    // The ball stays at the mouth.
    const double d = std::hypot(w.state().ball.x - r.x, w.state().ball.y - r.y);
    EXPECT_NEAR(d, kMouth.x + p.ball.radius - p.robot.handler_depth, 1e-5);
  }
}

TEST(BallHandler, AHandlerSwitchedOnCapturesABallWaitingInTheMouth) {
  World w(quiet_params(), 1);
  clear_robots(w);
  add_robot(w, Team::Home, 1, {0.0, 0.0, 0.0});
  DriveCommand off;
  off.handler_on = false;
  w.command(Team::Home, 1, off);
  w.place_ball(kMouth.x + w.params().ball.radius + 0.01, 0.0);
  for (int k = 0; k < 50; ++k) w.step();
  EXPECT_FALSE(w.robot(Team::Home, 1).has_ball);
  w.command(Team::Home, 1, DriveCommand{});
  w.step();
  EXPECT_TRUE(w.robot(Team::Home, 1).has_ball);
}

TEST(BallHandler, HandlerOffReleasesTheBall) {
  World w(quiet_params(), 1);
  clear_robots(w);
  give_ball(w, Team::Home, 1, {0.0, 0.0, 0.0});
  ASSERT_TRUE(w.robot(Team::Home, 1).has_ball);
  DriveCommand off;
  off.handler_on = false;
  w.command(Team::Home, 1, off);
  w.step();
  EXPECT_TRUE(has_event(w, EventKind::Release));
  EXPECT_FALSE(w.robot(Team::Home, 1).has_ball);
  EXPECT_FALSE(w.ball_holder());
}

TEST(BallHandler, ACollisionBeyondTheLimitsLosesTheBall) {
  World w(quiet_params(), 1);
  clear_robots(w);
  give_ball(w, Team::Home, 1, {0.0, 0.0, kPi / 2});
  ASSERT_TRUE(w.robot(Team::Home, 1).has_ball);
  add_robot(w, Team::Away, 1, {-1.2, 0.0, 0.0}, {4.0, 0.0});
  DriveCommand ram;
  ram.vx = 4.0;
  w.command(Team::Away, 1, ram);
  bool released = false, contact = false;
  for (int k = 0; k < 500 && !released; ++k) {
    w.step();
    released |= has_event(w, EventKind::Release);
    if (const Event* e = find_event(w, EventKind::RobotContact)) {
      contact = true;
      EXPECT_GT(e->closing_speed, 3.0);
    }
  }
  EXPECT_TRUE(contact);
  EXPECT_TRUE(released);
}

TEST(BallHandler, AnotherHousingReachingAHeldBallKnocksItLoose) {
  World w(quiet_params(), 1);
  clear_robots(w);
  give_ball(w, Team::Home, 1, {0.0, 0.0, 0.0});
  ASSERT_TRUE(w.robot(Team::Home, 1).has_ball);
  // An opponent drives its flat back into the held ball from the front.
  add_robot(w, Team::Away, 3, {0.308 + 0.11 + 0.259 + 0.3, 0.0, 0.0});
  DriveCommand back;
  back.vx = -1.0;
  w.command(Team::Away, 3, back);
  bool released = false, away_touch = false;
  for (int k = 0; k < 1000 && !away_touch; ++k) {
    w.step();
    released |= has_event(w, EventKind::Release);
    for (const Event& e : w.events())
      away_touch |= e.kind == EventKind::Touch && e.team == Team::Away;
  }
  EXPECT_TRUE(released);
  EXPECT_TRUE(away_touch);
  EXPECT_FALSE(w.ball_holder());
}

TEST(BallHandler, KicksAtTheCommandedSpeedPlusTheRobotsMotion) {
  for (double forward : {0.0, 1.0}) {
    World w(quiet_params(), 1);
    clear_robots(w);
    give_ball(w, Team::Home, 1, {0.0, -6.0, kPi / 2});
    DriveCommand drive;
    drive.vx = forward;
    w.command(Team::Home, 1, drive);
    for (int k = 0; k < 1500; ++k) w.step();  // at speed
    ASSERT_TRUE(w.robot(Team::Home, 1).has_ball);
    ASSERT_NEAR(w.robot(Team::Home, 1).vy, forward, 1e-4);
    drive.kick = true;
    drive.kick_speed = 6.0;
    w.command(Team::Home, 1, drive);
    w.step();
    const Event* e = find_event(w, EventKind::Touch);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->how, TouchHow::Kick);
    EXPECT_NEAR(w.state().ball.vy, 6.0 + forward, 1e-3);
    EXPECT_NEAR(w.state().ball.vx, 0.0, 1e-3);
    EXPECT_FALSE(w.robot(Team::Home, 1).has_ball);
    // Fired once: no recapture and no second kick while the ball leaves.
    for (int k = 0; k < 100; ++k) {
      w.step();
      EXPECT_FALSE(has_event(w, EventKind::Touch));
    }
  }
}

// robot.kick_speed_noise / kick_angle_noise: a standing robot's kicks spread with the configured
// standard deviations about the commanded speed and its heading (sample moments of 400 kicks,
// one world each: the kick stream is seeded per world); without them, exact.
TEST(BallHandler, KickSpreadHasTheConfiguredStandardDeviations) {
  constexpr int kKicks = 400;
  constexpr double kSpeed = 6.0, kSpeedSd = 0.05, kAngleSd = 0.03;
  double sum_s = 0.0, sum_s2 = 0.0, sum_a = 0.0, sum_a2 = 0.0;
  for (int k = 0; k < kKicks; ++k) {
    EngineParams p = quiet_params();
    p.robot.kick_speed_noise = kSpeedSd;
    p.robot.kick_angle_noise = kAngleSd;
    World w(p, static_cast<std::uint64_t>(k + 1));
    clear_robots(w);
    give_ball(w, Team::Home, 1, {0.0, -6.0, kPi / 2});
    w.command(Team::Home, 1, kick_command(kSpeed));
    w.step();
    ASSERT_TRUE(find_event(w, EventKind::Touch));
    const double vx = w.state().ball.vx, vy = w.state().ball.vy;
    const double rel = std::hypot(vx, vy) / kSpeed - 1.0;
    const double angle = std::atan2(vy, vx) - kPi / 2;
    sum_s += rel;
    sum_s2 += rel * rel;
    sum_a += angle;
    sum_a2 += angle * angle;
  }
  const double n = kKicks;
  // Standard error of a mean sd/sqrt(400) = sd/20; of an sd about sd/sqrt(800).
  EXPECT_NEAR(sum_s / n, 0.0, 4.0 * kSpeedSd / 20.0);
  EXPECT_NEAR(sum_a / n, 0.0, 4.0 * kAngleSd / 20.0);
  EXPECT_NEAR(std::sqrt(sum_s2 / n), kSpeedSd, 4.0 * kSpeedSd / std::sqrt(800.0));
  EXPECT_NEAR(std::sqrt(sum_a2 / n), kAngleSd, 4.0 * kAngleSd / std::sqrt(800.0));
}

TEST(BallHandler, AKickCommandRepeatedEveryStepFiresOncePerBall) {
  World w(quiet_params(), 1);
  clear_robots(w);
  give_ball(w, Team::Home, 1, {0.0, 0.0, 0.0});
  const DriveCommand kick = kick_command(3.0);
  int kicks = 0;
  for (int k = 0; k < 500; ++k) {
    w.command(Team::Home, 1, kick);  // as an agent would, every tick
    w.step();
    for (const Event& e : w.events())
      kicks += e.kind == EventKind::Touch && e.how == TouchHow::Kick;
  }
  EXPECT_EQ(kicks, 1);
  EXPECT_NEAR(w.state().ball.vx, 3.0 + w.params().ball.bdf * (w.time() - 0.002 * 2), 0.02);
}

TEST(BallHandler, KickSpeedIsCappedAndAnArmedKickerFiresWhenTheBallArrives) {
  World w(quiet_params(), 1);
  clear_robots(w);
  add_robot(w, Team::Home, 1, {0.0, 0.0, 0.0});
  DriveCommand kick = kick_command(25.0);
  kick.handler_on = false;
  w.command(Team::Home, 1, kick);
  w.place_ball(1.5, 0.0, 0.0, -1.5, 0.0);
  bool kicked = false;
  for (int k = 0; k < 1000 && !kicked; ++k) {
    w.step();
    if (const Event* e = find_event(w, EventKind::Touch)) kicked = e->how == TouchHow::Kick;
  }
  ASSERT_TRUE(kicked);
  EXPECT_NEAR(w.state().ball.vx, w.params().robot.max_kick_speed, 1e-3);
}

}  // namespace
}  // namespace mslsim::engine::testing
