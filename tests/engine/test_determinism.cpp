// Determinism: a fixed scene gives the same state hash on every run (a golden value) and in
// two worlds side by side; perfect sensors do not depend on the seed.
#include <gtest/gtest.h>

#include <cstdio>

#include "engine_test_support.h"

namespace mslsim::engine::testing {
namespace {

constexpr double kSceneStep = 0.002;  // s

// Ten robots driving scripted patterns, a ball kicked around, impacts with noise, sensors on.
// With `recycle` the frames are read through observe(team, id, out) into one kept Observation,
// and each robot only every (robot index % 3 + 1)-th step (frames in between are superseded).
std::uint64_t run_scene(std::uint64_t seed, int steps, std::vector<Observation>* frames = nullptr,
                        double sensor_noise = 1.0, bool recycle = false, bool sparse = false) {
  EngineParams p = default_params();
  p.dt = kSceneStep;  // the golden hash is of this scene, whatever the configured default step
  p.impact.noise = 0.03;
  p.sensors.noise = sensor_noise;
  World w(p, seed, 3);
  for (int i = 0; i < 2 * kRobotsPerTeam; ++i) {
    const Team t = i < kRobotsPerTeam ? Team::Home : Team::Away;
    const int id = i % kRobotsPerTeam + 1;
    const double side = t == Team::Home ? -1.0 : 1.0;
    w.place_robot(t, id,
                  {-4.0 + 2.0 * (id - 1), side * (1.0 + 0.7 * id), side > 0 ? -kPi / 2 : kPi / 2});
  }
  w.place_ball(0.3, -0.2, 0.0, 1.0, 2.5);
  for (int k = 0; k < steps; ++k) {
    const double t = w.time();
    for (int i = 0; i < 2 * kRobotsPerTeam; ++i) {
      const Team team = i < kRobotsPerTeam ? Team::Home : Team::Away;
      const int id = i % kRobotsPerTeam + 1;
      DriveCommand c;
      c.vx = 2.0 * std::sin(0.7 * t + i);
      c.vy = 1.5 * std::cos(0.4 * t + 2 * i);
      c.omega = 1.5 * std::sin(0.3 * t + 0.5 * i);
      c.kick = (k % 400) == 200 + i;
      c.kick_speed = 6.0;
      c.kick_lob_angle = i % 3 == 0 ? 0.6 : 0.0;
      if ((k % 50) == 0 || c.kick) w.command(team, id, c);
      if (frames && (!sparse || k % (i % 3 + 1) == 0)) {
        if (recycle) {
          thread_local Observation out;
          if (w.observe(team, id, out)) frames->push_back(out);
        } else if (auto o = w.observe(team, id)) {
          frames->push_back(*o);
        }
      }
    }
    w.step();
  }
  return w.state_hash();
}

bool same_frame(const Observation& a, const Observation& b) {
  if (a.t_capture != b.t_capture || a.team != b.team || a.id != b.id || a.self.x != b.self.x ||
      a.self.y != b.self.y || a.self.theta != b.self.theta ||
      a.self_velocity.x != b.self_velocity.x || a.self_velocity.y != b.self_velocity.y ||
      a.self_omega != b.self_omega || a.has_ball != b.has_ball || a.ball_seen != b.ball_seen ||
      a.ball.x != b.ball.x || a.ball.y != b.ball.y || a.ball_z != b.ball_z ||
      a.robots.size() != b.robots.size())
    return false;
  for (std::size_t k = 0; k < a.robots.size(); ++k) {
    const ObservedRobot &p = a.robots[k], &q = b.robots[k];
    if (p.team != q.team || p.id != q.id || p.x != q.x || p.y != q.y || p.theta != q.theta)
      return false;
  }
  return true;
}

// Frames read into a kept Observation (their storage recycled, superseded ones dropped) are the
// frames observe() returns, field for field.
TEST(Determinism, RecycledFramesAreTheSameFrames) {
  for (bool sparse : {false, true}) {
    std::vector<Observation> fresh, recycled;
    const std::uint64_t h1 = run_scene(5, 1500, &fresh, 1.0, false, sparse);
    const std::uint64_t h2 = run_scene(5, 1500, &recycled, 1.0, true, sparse);
    EXPECT_EQ(h1, h2);
    ASSERT_EQ(fresh.size(), recycled.size()) << sparse;
    ASSERT_GT(fresh.size(), 1000u);
    for (std::size_t k = 0; k < fresh.size(); ++k)
      EXPECT_TRUE(same_frame(fresh[k], recycled[k])) << sparse << " " << k;
  }
}

TEST(Determinism, TwoRunsOfAFixedSceneAreIdentical) {
  EXPECT_EQ(run_scene(11, 3000), run_scene(11, 3000));
  EXPECT_NE(run_scene(11, 3000), run_scene(11, 2999));
}

TEST(Determinism, GoldenHashOfAFixedScene) {
  // Update this value only for an intended change of the physics, and say so in the commit.
  const std::uint64_t golden = 0xc8da57f42c4d1092ULL;
  const std::uint64_t h = run_scene(11, 3000);
  std::printf("golden scene hash: 0x%016llx\n", static_cast<unsigned long long>(h));
  EXPECT_EQ(h, golden);
}

TEST(Determinism, PerfectSensorsDoNotDependOnTheSeed) {
  // With no impact noise and certain captures only the sensor streams differ between seeds.
  auto frames_of = [](std::uint64_t seed) {
    EngineParams p = default_params();
    p.sensors.noise = 0.0;
    World w(p, seed);
    clear_robots(w);
    add_robot(w, Team::Home, 1, {0.0, 0.0, 0.0});
    add_robot(w, Team::Away, 2, {3.0, 1.0, kPi});
    w.place_ball(1.5, 0.5, 0.0, 0.3, -0.2);
    std::vector<Observation> out;
    for (int k = 0; k < 1000; ++k) {
      w.step();
      if (auto o = w.observe(Team::Home, 1)) out.push_back(*o);
    }
    return out;
  };
  const auto a = frames_of(1), b = frames_of(2);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 50u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].ball.x, b[i].ball.x);
    EXPECT_EQ(a[i].self.theta, b[i].self.theta);
    ASSERT_EQ(a[i].robots.size(), b[i].robots.size());
    EXPECT_EQ(a[i].robots[0].x, b[i].robots[0].x);
  }
}

TEST(Determinism, NoisySensorsDependOnTheSeed) {
  std::vector<Observation> fa, fb;
  run_scene(5, 600, &fa);
  run_scene(6, 600, &fb);
  ASSERT_EQ(fa.size(), fb.size());
  bool differ = false;
  for (std::size_t i = 0; i < fa.size(); ++i) differ |= fa[i].ball.x != fb[i].ball.x;
  EXPECT_TRUE(differ);
}

}  // namespace
}  // namespace mslsim::engine::testing
