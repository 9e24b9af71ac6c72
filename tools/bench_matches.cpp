// `mslsim bench --only matches`: the full stack (engine, referee, ten agents, the match loop)
// on paired corner episodes and on normal play from a match, against bare Box2D stepping the
// same bodies at the same step, side by side in one run (the goal: the full stack at most
// 1.5x, never more than 3x, bare Box2D's time per simulated second). Ratios come from CPU time
// (robust on a shared machine); the wall-clock figures are reported beside them.
#include <cmath>

#include "agents/corner_features.h"
#include "agents/scene.h"
#include "agents/skill_rankings.h"
#include "engine/box2d_baseline.h"
#include "matches/config/agent_params.h"
#include "matches/corners/corner_benchmark.h"
#include "matches/config/default_team.h"
#include "matches/config/engine_params.h"
#include "matches/match/match_runner.h"
#include "matches/tournament/tournament.h"
#include "tools/bench.h"

namespace mslsim::tools {

Box2dFloor measure_box2d_floor(const Config& config, double min_time_s) {
  const engine::EngineParams p = engine_params(config);
  engine::Box2dBaseline bare(p);
  long steps = 0;
  auto run = [&](int n) {
    for (int k = 0; k < n; ++k, ++steps) {
      const double t = static_cast<double>(steps) * p.dt;
      for (int i = 0; i < 2 * kRobotsPerTeam; ++i)
        bare.set_robot_velocity(i, 2.0 * std::sin(0.7 * t + i), 1.5 * std::cos(0.4 * t + 2 * i),
                                1.5 * std::sin(0.3 * t + 0.5 * i));
      bare.step();
    }
  };
  run(200);  // warm-up
  steps = 0;
  const Stopwatch watch;
  do run(1000);
  while (watch.wall_s() < min_time_s);
  Box2dFloor f;
  f.cpu_us_per_step = 1e6 * watch.cpu_s() / static_cast<double>(steps);
  f.wall_us_per_step = 1e6 * watch.wall_s() / static_cast<double>(steps);
  f.steps = steps;
  if (!std::isfinite(bare.checksum())) f.cpu_us_per_step = f.wall_us_per_step = -1.0;
  return f;
}

namespace {

// The decision-time features (agents/corner_features.h) of a corner as the taker sees it: the
// ball at the right corner, the receiver 3 m before the goal, the keeper and four defenders.
// Made once per corner episode; microseconds a call, on this thread's CPU clock.
double corner_features_cpu_us(const Config& config, double min_time_s) {
  const agents::AgentParams p = agent_params(config);
  const FieldGeometry field = *field_preset(config.text("field.preset"));
  agents::Scene s;
  s.field = &field;
  s.params = &p;
  s.self_id = 4;
  s.bdf = p.model.bdf;
  const double hl = field.half_length(), hw = field.half_width();
  const agents::V2 ball(hw - 0.25, hl - 0.25), spot(1.0, hl - 3.0);
  s.self.pos = ball + agents::V2(0.3, 0.3);
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    s.mates[static_cast<std::size_t>(i)].id = i + 1;
    s.mates[static_cast<std::size_t>(i)].valid = true;
    s.mates[static_cast<std::size_t>(i)].pos = agents::V2(-2.0 + i, -2.0);
  }
  s.mates[4].pos = spot;
  for (const agents::V2& o :
       {agents::V2(0.0, hl - 0.6), agents::V2(-1.5, hl - 2.5), agents::V2(1.5, hl - 2.5),
        agents::V2(3.0, hl - 4.0), agents::V2(-1.0, hl - 5.5)})
    s.opponents.push_back({o, p.robot.radius});
  s.obstacles = s.opponents;
  s.obstacles.push_back({spot, p.robot.radius});
  const agents::PushPlan push = agents::plan_push(s, ball, s.self_id, s.mates[4], false);
  double sink = 0.0;
  long calls = 0;
  const Stopwatch watch;
  do {
    for (int k = 0; k < 100; ++k, ++calls)
      sink +=
          agents::corner_features({s, ball, spot, spot, 5, push, 0.5, 0.5, 0.5}).open_goal_width;
  } while (watch.wall_s() < min_time_s);
  const double us = 1e6 * watch.cpu_s() / static_cast<double>(calls);
  return std::isfinite(sink) ? us : -1.0;
}

}  // namespace

nlohmann::json bench_matches(const BenchOptions& options) {
  const double dt = engine_params(options.config).dt;
  const Box2dFloor floor = measure_box2d_floor(options.config, options.min_time_s);
  const double box2d_sim_per_cpu = 1e6 * dt / floor.cpu_us_per_step;
  const double box2d_sim_per_wall = 1e6 * dt / floor.wall_us_per_step;

  // Paired corner episodes on a pool of one thread (per-core figures, like the baseline).
  CornerRequest req;
  req.config = options.config;
  req.seed = options.seed;
  req.episodes = options.quick ? 2 : 20;
  req.threads = 1;
  const Stopwatch corner_watch(Stopwatch::Cpu::Process);
  const nlohmann::json r = run_corners(req);
  const double c_wall = corner_watch.wall_s(), c_cpu = corner_watch.cpu_s();
  const double simulated = r["timing"]["simulated_s"].get<double>();
  const double episodes =
      static_cast<double>(req.episodes) * static_cast<double>(req.strategies.size());
  const double mean_episode = simulated / episodes;
  const double corner_sim_per_cpu = simulated / c_cpu;
  const double episode_cpu_us = 1e6 * c_cpu / episodes;
  const double features_us = corner_features_cpu_us(options.config, options.quick ? 0.02 : 0.2);

  // Normal play: a match from its kick-off (both halves short), on this thread.
  Config match_config = options.config;
  const double half = options.quick ? 2.0 : 20.0;
  match_config.set_value("referee.half_duration", half, "bench");
  const Stopwatch match_watch(Stopwatch::Cpu::Process);
  const nlohmann::json m = play_match({match_config, options.seed, std::string(kDefaultTeam),
                                       std::string(kDefaultTeam), std::nullopt});
  const double m_wall = match_watch.wall_s(), m_cpu = match_watch.cpu_s();
  const double m_sim = m["simulated_s"].get<double>();
  const double match_sim_per_cpu = m_sim / m_cpu;

  // A tournament of the same short matches (two teams, both orders) through the batch runner
  // on a pool of one thread: KPIs, records and standings included, it should cost what the
  // matches cost (tournament_over_match about 1).
  TournamentRequest tour;
  tour.config = match_config;
  tour.seed = options.seed;
  tour.teams = {"thesis2013", "push_averse"};
  tour.games = options.quick ? 1 : 2;
  tour.threads = 1;
  const Stopwatch tour_watch(Stopwatch::Cpu::Process);
  const nlohmann::json t = run_tournament(tour);
  const double t_cpu = tour_watch.cpu_s();
  const double t_sim = t["timing"]["simulated_s"].get<double>();
  const double t_games = static_cast<double>(t["games_played"].get<std::int64_t>());
  const double tour_sim_per_cpu = t_sim / t_cpu;
  // A full-length game: two halves of the configured referee.half_duration and the break.
  const double full_game_s = 2.0 * options.config.number("referee.half_duration") +
                             options.config.number("referee.half_time_break");

  // The stack over bare Box2D in each deliberation mode (docs/design.md §1), on the same corners
  // and the same match: the configured mode's figures are the ones above, the other's are run.
  const std::string configured = options.config.text("agents.rates.deliberation");
  nlohmann::json deliberation = {{"configured", configured}};
  for (const char* mode : {"every_tick", "on_events"}) {
    double corner_rate = corner_sim_per_cpu, match_rate = match_sim_per_cpu;
    if (configured != mode) {
      CornerRequest q = req;
      q.config.set_value("agents.rates.deliberation", mode, "bench");
      const Stopwatch qc(Stopwatch::Cpu::Process);
      const nlohmann::json qr = run_corners(q);
      corner_rate = qr["timing"]["simulated_s"].get<double>() / qc.cpu_s();
      Config mc = match_config;
      mc.set_value("agents.rates.deliberation", mode, "bench");
      const Stopwatch qm(Stopwatch::Cpu::Process);
      const nlohmann::json qmr = play_match(
          {mc, options.seed, std::string(kDefaultTeam), std::string(kDefaultTeam), std::nullopt});
      match_rate = qmr["simulated_s"].get<double>() / qm.cpu_s();
    }
    deliberation[mode] = {{"corner_stack_over_box2d", box2d_sim_per_cpu / corner_rate},
                          {"match_stack_over_box2d", box2d_sim_per_cpu / match_rate},
                          {"corner_tick_cpu_us", 1e6 * dt / corner_rate}};
  }

  // Two cores, each running whole episodes: episodes of n simulated seconds per second.
  auto per_s_on_2 = [&](double n) { return 2.0 * corner_sim_per_cpu / n; };
  nlohmann::json out = {
      {"dt", dt},
      {"clock", "ratios from CPU time; *_wall from the wall clock (includes waiting for a core)"},
      {"box2d_step_cpu_us", floor.cpu_us_per_step},
      {"box2d_simulated_s_per_cpu_s", box2d_sim_per_cpu},
      {"box2d_simulated_s_per_wall_s", box2d_sim_per_wall},
      {"corner_episodes", episodes},
      {"corner_episodes_per_cpu_s", episodes / c_cpu},
      {"corner_episodes_per_s", episodes / c_wall},
      {"corner_stack_simulated_s_per_cpu_s", corner_sim_per_cpu},
      {"corner_stack_simulated_s_per_wall_s", simulated / c_wall},
      {"corner_stack_over_box2d", box2d_sim_per_cpu / corner_sim_per_cpu},
      {"corner_tick_cpu_us", 1e6 * c_cpu * dt / simulated},
      {"mean_episode_simulated_s", mean_episode},
      {"corner_episode_cpu_us", episode_cpu_us},
      {"corner_features_cpu_us", features_us},
      {"corner_features_over_episode", features_us / episode_cpu_us},
      {"match_simulated_s", m_sim},
      {"match_stack_simulated_s_per_cpu_s", match_sim_per_cpu},
      {"match_stack_simulated_s_per_wall_s", m_sim / m_wall},
      {"match_stack_over_box2d", box2d_sim_per_cpu / match_sim_per_cpu},
      {"match_tick_cpu_us", 1e6 * m_cpu * dt / m_sim},
      {"tournament_games", t_games},
      {"tournament_game_simulated_s", t_sim / t_games},
      {"tournament_stack_simulated_s_per_cpu_s", tour_sim_per_cpu},
      {"tournament_over_match", match_sim_per_cpu / tour_sim_per_cpu},
      {"tournament_games_per_cpu_hour", 3600.0 * t_games / t_cpu},
      {"tournament_full_games_per_cpu_hour", 3600.0 * tour_sim_per_cpu / full_game_s},
      {"projected_episodes_per_s_2_threads", per_s_on_2(mean_episode)},
      {"projected_episodes_per_s_2_threads_10s", per_s_on_2(10.0)},
      {"projected_10000_paired_corners_s_on_2_threads",
       10000.0 * static_cast<double>(req.strategies.size()) / per_s_on_2(mean_episode)},
      {"deliberation", std::move(deliberation)}};
  out.update(bench_ledger(r["episode_results"], c_cpu / episodes, options.min_time_s));
  return out;
}

}  // namespace mslsim::tools
