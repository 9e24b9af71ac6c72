// Vision: frames at the vision rate, delivered after the latency; with noise 0 exactly the
// truth at capture time; with noise, the CAMBADA ball sigma(d) and the self/robot sigmas.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "engine_test_support.h"

namespace mslsim::engine::testing {
namespace {

TEST(Sensors, PerfectFramesAreTheTruthAtCaptureAfterTheLatency) {
  EngineParams p = quiet_params();
  World w(p, 1);
  clear_robots(w);
  add_robot(w, Team::Home, 1, {0.0, 0.0, 0.3});
  add_robot(w, Team::Home, 2, {2.0, 1.0, 1.0});
  add_robot(w, Team::Away, 4, {-2.0, 3.0, -1.0});
  DriveCommand c;
  c.vx = 1.0;
  c.omega = 0.5;
  w.command(Team::Home, 1, c);
  w.command(Team::Away, 4, c);
  w.place_ball(3.0, -2.0, 0.0, -0.5, 1.0);
  std::map<long long, WorldState> truth;  // by step index
  int frames = 0;
  double last_capture = -1.0;
  for (int k = 0; k < static_cast<int>(3.0 / p.dt); ++k) {
    w.step();
    truth[std::llround(w.time() / p.dt)] = w.state();
    const auto o = w.observe(Team::Home, 1);
    if (!o) continue;
    ++frames;
    EXPECT_GE(w.time() - o->t_capture, p.sensors.latency - 1e-9);
    EXPECT_LT(w.time() - o->t_capture, p.sensors.latency + p.dt + 1e-9);
    EXPECT_GT(o->t_capture, last_capture);
    last_capture = o->t_capture;
    const WorldState& s = truth.at(std::llround(o->t_capture / p.dt));
    EXPECT_EQ(o->self.x, s.robots[0].x);
    EXPECT_EQ(o->self.y, s.robots[0].y);
    EXPECT_EQ(o->self.theta, s.robots[0].theta);
    EXPECT_EQ(o->self_velocity.x, s.robots[0].vx);
    EXPECT_TRUE(o->ball_seen);
    EXPECT_EQ(o->ball.x, s.ball.x);
    EXPECT_EQ(o->ball.y, s.ball.y);
    ASSERT_EQ(o->robots.size(), 2u);
    for (const ObservedRobot& r : o->robots) {
      const RobotState& rs = s.robots[(r.team == Team::Home ? 0 : kRobotsPerTeam) + r.id - 1];
      EXPECT_EQ(r.x, rs.x);
      EXPECT_EQ(r.y, rs.y);
      EXPECT_EQ(r.theta, r.team == Team::Home ? rs.theta : 0.0);  // opponents' heading unseen
    }
  }
  // About 68 frames per second, the first one latency late.
  EXPECT_NEAR(frames, p.sensors.rate_hz * (3.0 - p.sensors.latency), 2.0);
}

TEST(Sensors, NoiseFollowsTheConfiguredSigmas) {
  EngineParams p = default_params();
  World w(p, 77);
  clear_robots(w);
  add_robot(w, Team::Home, 1, {0.0, 0.0, 0.0});
  add_robot(w, Team::Away, 1, {0.0, 5.0, 0.0});
  const double d = 3.0;
  w.place_ball(d, 0.0);
  double sx = 0, sxx = 0, rx = 0, rxx = 0, ex = 0, exx = 0;
  int n = 0;
  for (int k = 0; k < static_cast<int>(40.0 / p.dt); ++k) {
    w.step();
    if (auto o = w.observe(Team::Home, 1)) {
      const double bx = o->ball.x - d, ox = o->robots.at(0).y - 5.0, self = o->self.x;
      sx += bx;
      sxx += bx * bx;
      rx += ox;
      rxx += ox * ox;
      ex += self;
      exx += self * self;
      ++n;
    }
  }
  ASSERT_GT(n, 2500);
  auto sd = [n](double s, double ss) { return std::sqrt(ss / n - (s / n) * (s / n)); };
  const double sigma_ball = 0.01 * d * d - 0.01 * d + 0.039;  // CAMBADA, docs/design.md §3
  EXPECT_NEAR(sd(sx, sxx), sigma_ball, 0.1 * sigma_ball);
  EXPECT_NEAR(sx / n, 0.0, 0.01);
  EXPECT_NEAR(sd(rx, rxx), p.sensors.robot_sigma, 0.1 * p.sensors.robot_sigma);
  EXPECT_NEAR(sd(ex, exx), p.sensors.self_sigma, 0.1 * p.sensors.self_sigma);
}

TEST(Sensors, NoiseScaleMultipliesEverySigma) {
  EngineParams p = default_params();
  p.sensors.noise = 2.0;
  World w(p, 78);
  clear_robots(w);
  add_robot(w, Team::Home, 1, {0.0, 0.0, 0.0});
  w.place_ball(1.0, 0.0);
  double s = 0, ss = 0;
  int n = 0;
  for (int k = 0; k < static_cast<int>(30.0 / p.dt); ++k) {
    w.step();
    if (auto o = w.observe(Team::Home, 1)) {
      s += o->ball.y;
      ss += o->ball.y * o->ball.y;
      ++n;
    }
  }
  EXPECT_NEAR(std::sqrt(ss / n - (s / n) * (s / n)), 2.0 * 0.039, 0.1 * 2.0 * 0.039);
}

TEST(Sensors, ARarelyObservedRobotGetsTheNewestDeliveredFrame) {
  EngineParams p = quiet_params();
  World w(p, 1);
  clear_robots(w);
  add_robot(w, Team::Home, 1, {0.0, 0.0, 0.0});
  w.place_ball(2.0, 0.0, 0.0, 1.0, 0.0);
  for (int k = 0; k < static_cast<int>(5.0 / p.dt); ++k) w.step();  // nobody observes
  const auto o = w.observe(Team::Home, 1);
  ASSERT_TRUE(o);
  EXPECT_LE(w.time() - o->t_capture, p.sensors.latency + 1.0 / p.sensors.rate_hz + 1e-9);
  EXPECT_GE(w.time() - o->t_capture, p.sensors.latency - 1e-9);
  EXPECT_FALSE(w.observe(Team::Home, 1));  // once
}

TEST(Sensors, NothingIsSeenBeyondTheRange) {
  EngineParams p = quiet_params();
  World w(p, 1);
  clear_robots(w);
  add_robot(w, Team::Home, 1, {0.0, -5.0, 0.0});
  add_robot(w, Team::Away, 1, {0.0, 2.9, 0.0});  // 7.9 m away
  add_robot(w, Team::Away, 2, {0.0, 3.1, 0.0});  // 8.1 m away
  w.place_ball(0.0, 3.5);
  std::optional<Observation> o;
  for (int k = 0; k < 200; ++k) {
    w.step();
    if (auto f = w.observe(Team::Home, 1)) o = f;
  }
  ASSERT_TRUE(o);
  EXPECT_FALSE(o->ball_seen);
  ASSERT_EQ(o->robots.size(), 1u);
  EXPECT_EQ(o->robots[0].id, 1);
  // Inactive robots observe nothing.
  EXPECT_FALSE(w.observe(Team::Home, 3));
}

}  // namespace
}  // namespace mslsim::engine::testing
