// `mslsim bench --only engine`: the step cost of the 11-body world (10 robots, the ball, the
// field with posts) through World::step against bare Box2D stepping the same bodies with no
// engine logic, in one run; both with the engine's b2Timer override (the default) and with the
// packaged timer's wall-clock reads switched back on (docs/design.md §6).
#include <chrono>
#include <cmath>

#include "engine/box2d_baseline.h"
#include "engine/box2d_overrides/box2d_overrides.h"
#include "engine/engine.h"
#include "matches/config/engine_params.h"
#include "tools/bench.h"

namespace mslsim::tools {

namespace {

using Clock = std::chrono::steady_clock;

// The same scripted drive for both (global frame, within every limit: at most 2.5 m/s,
// 1.4 m/s^2, 1.5 rad/s), so that both worlds move their bodies alike.
void drive(int i, double t, double& vx, double& vy, double& omega) {
  vx = 2.0 * std::sin(0.7 * t + i);
  vy = 1.5 * std::cos(0.4 * t + 2 * i);
  omega = 1.5 * std::sin(0.3 * t + 0.5 * i);
}

// Microseconds per call of `one_step`, over at least `min_time` s (after a warm-up).
template <class F>
double time_per_step(F&& one_step, double min_time, long& steps_out) {
  for (int k = 0; k < 200; ++k) one_step();
  long steps = 0;
  const auto start = Clock::now();
  double elapsed = 0.0;
  do {
    for (int k = 0; k < 500; ++k) one_step();
    steps += 500;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < min_time);
  steps_out = steps;
  return 1e6 * elapsed / static_cast<double>(steps);
}

struct Pair {
  double world_us = 0.0, box2d_us = 0.0;
  long world_steps = 0, box2d_steps = 0;
};

Pair measure(const engine::EngineParams& p, std::uint64_t seed, double min_time) {
  Pair r;
  engine::World world(p, seed);
  for (int i = 0; i < 2 * kRobotsPerTeam; ++i) {
    const Team team = i < kRobotsPerTeam ? Team::Home : Team::Away;
    const int id = i % kRobotsPerTeam + 1;
    world.place_robot(
        team, id,
        {-4.0 + 2.0 * (id - 1), (team == Team::Home ? -1.0 : 1.0) * (2.0 + 0.5 * i), 0.0});
  }
  world.place_ball(0.0, 0.0, 0.0, 1.0, 2.0);
  r.world_us = time_per_step(
      [&] {
        const double t = world.time();
        for (int i = 0; i < 2 * kRobotsPerTeam; ++i) {
          const Team team = i < kRobotsPerTeam ? Team::Home : Team::Away;
          const int id = i % kRobotsPerTeam + 1;
          double vx, vy;
          DriveCommand c;
          drive(i, t, vx, vy, c.omega);
          const double th = world.robot(team, id).theta;  // commands are in the robot frame
          c.vx = std::cos(th) * vx + std::sin(th) * vy;
          c.vy = -std::sin(th) * vx + std::cos(th) * vy;
          world.command(team, id, c);
        }
        world.step();
        for (int i = 0; i < 2 * kRobotsPerTeam; ++i)
          (void)world.observe(i < kRobotsPerTeam ? Team::Home : Team::Away, i % kRobotsPerTeam + 1);
        if (std::abs(world.state().ball.x) > 20.0) world.place_ball(0.0, 0.0, 0.0, 1.0, 2.0);
      },
      min_time, r.world_steps);

  engine::Box2dBaseline bare(p);
  double t = 0.0;
  r.box2d_us = time_per_step(
      [&] {
        for (int i = 0; i < 2 * kRobotsPerTeam; ++i) {
          double vx, vy, om;
          drive(i, t, vx, vy, om);
          bare.set_robot_velocity(i, vx, vy, om);
        }
        bare.step();
        t += p.dt;
      },
      min_time, r.box2d_steps);
  if (!std::isfinite(bare.checksum())) r.box2d_us = -1.0;
  return r;
}

}  // namespace

nlohmann::json bench_engine(const BenchOptions& options) {
  const engine::EngineParams p = engine_params(options.config);
  const double min_time = options.min_time_s;
  engine::set_box2d_wall_clock_timer(false);
  const Pair fast = measure(p, options.seed, min_time);
  engine::set_box2d_wall_clock_timer(true);
  const Pair packaged = measure(p, options.seed, min_time);
  engine::set_box2d_wall_clock_timer(false);
  return {
      {"bodies", "10 robots, ball, 4 posts, nets, barrier"},
      {"dt", p.dt},
      {"world_step_us", fast.world_us},
      {"box2d_step_us", fast.box2d_us},
      {"world_over_box2d", fast.world_us / fast.box2d_us},
      {"world_realtime_factor", 1e6 * p.dt / fast.world_us},
      {"world_steps", fast.world_steps},
      {"box2d_steps", fast.box2d_steps},
      {"packaged_timer_world_step_us", packaged.world_us},
      {"packaged_timer_box2d_step_us", packaged.box2d_us},
      {"timer_override_speedup_box2d", packaged.box2d_us / fast.box2d_us},
      {"timer_override_speedup_world", packaged.world_us / fast.world_us},
  };
}

}  // namespace mslsim::tools
