// `mslsim bench --only matches`: the full stack (engine, referee, ten agents) on corner episodes
// against bare Box2D stepping the same bodies at the same step, in one run (issue 6: goal 1.5x,
// at most 3x per simulated second).
#include <chrono>
#include <cmath>

#include "engine/box2d_baseline.h"
#include "matches/engine_params.h"
#include "tools/bench.h"

#include "matches/corner_benchmark.h"

namespace mslsim::tools {

nlohmann::json bench_matches(const BenchOptions& options) {
  using Clock = std::chrono::steady_clock;
  const engine::EngineParams p = engine_params(options.config);
  // Bare Box2D: simulated seconds per wall second at the same step.
  engine::Box2dBaseline bare(p);
  long steps = 0;
  const auto b0 = Clock::now();
  double bare_wall = 0.0;
  do {
    for (int k = 0; k < 1000; ++k, ++steps) {
      const double t = static_cast<double>(steps) * p.dt;
      for (int i = 0; i < 2 * kRobotsPerTeam; ++i)
        bare.set_robot_velocity(i, 2.0 * std::sin(0.7 * t + i), 1.5 * std::cos(0.4 * t + 2 * i),
                                1.5 * std::sin(0.3 * t + 0.5 * i));
      bare.step();
    }
    bare_wall = std::chrono::duration<double>(Clock::now() - b0).count();
  } while (bare_wall < options.min_time_s);
  const double bare_sim_per_wall = static_cast<double>(steps) * p.dt / bare_wall;

  // The full stack: paired corner episodes on one thread (per-core figures, like the baseline).
  CornerRequest req;
  req.config = options.config;
  req.seed = options.seed;
  req.episodes = options.quick ? 2 : 20;
  req.threads = 1;
  const auto c0 = Clock::now();
  const nlohmann::json r = run_corners(req);
  const double wall = std::chrono::duration<double>(Clock::now() - c0).count();
  const double simulated = r["timing"]["simulated_s"].get<double>();
  const double stack_sim_per_wall = simulated / wall;
  const double episodes = static_cast<double>(req.episodes) * static_cast<double>(req.strategies.size());
  return {{"dt", p.dt},
          {"corner_episodes", episodes},
          {"corner_episodes_per_s", episodes / wall},
          {"stack_simulated_s_per_wall_s", stack_sim_per_wall},
          {"box2d_simulated_s_per_wall_s", bare_sim_per_wall},
          {"stack_over_box2d", bare_sim_per_wall / stack_sim_per_wall},
          {"mean_episode_simulated_s", simulated / episodes},
          {"projected_10000_paired_corners_s_on_2_threads", 10000.0 * static_cast<double>(req.strategies.size()) /
                                                               (2.0 * episodes / wall)}};
}

}  // namespace mslsim::tools
