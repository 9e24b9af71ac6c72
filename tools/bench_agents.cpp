// `mslsim bench --only agents`: what both TeamAgents' ticks cost per simulated second, in a
// corner episode and in normal play from a match, side by side with bare Box2D stepping the
// same bodies at the same step, and the rest of the tick broken down: engine step (Box2D,
// the engine's own laws and the vision capture), observation delivery, referee, logging.
//
// The ticks are MatchLoop's own (matches/match/match_loop.h): a PhaseTimer, the loop's
// TickObserver, reads the steady clock (cheap) as each phase ends; the figures are scaled by the
// run's thread CPU time over its wall time, so time spent waiting for a core on a shared machine is
// not charged.
#include <array>
#include <chrono>
#include <cmath>

#include "matches/corners/corner_benchmark.h"
#include "matches/config/engine_params.h"
#include "matches/match/match_log.h"
#include "matches/match/match_loop.h"
#include "matches/config/team_file.h"
#include "tools/bench.h"

namespace mslsim::tools {

namespace {

using Clock = std::chrono::steady_clock;

// Seconds spent in each phase of every tick it was told about.
class PhaseTimer final : public TickObserver {
 public:
  void tick_begins() override {
    ++ticks;
    last_ = Clock::now();
  }
  void phase_ends(TickPhase p) override {
    const auto now = Clock::now();
    phase_s[static_cast<std::size_t>(p)] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  std::array<double, kTickPhaseCount> phase_s{};
  long ticks = 0;

 private:
  Clock::time_point last_;
};

struct Breakdown {
  std::array<double, kTickPhaseCount> us_per_tick{};
  double tick_us = 0.0;
  double cpu_over_wall = 0.0;
  double simulated_s = 0.0;
  long ticks = 0;
};

Breakdown finish(const PhaseTimer& timer, double simulated, double cpu, double wall) {
  Breakdown b;
  b.ticks = timer.ticks;
  b.simulated_s = simulated;
  b.cpu_over_wall = wall > 0.0 ? std::min(1.0, cpu / wall) : 1.0;
  double sum = 0.0;
  for (int p = 0; p < kTickPhaseCount; ++p) {
    const auto i = static_cast<std::size_t>(p);
    b.us_per_tick[i] = 1e6 * timer.phase_s[i] * b.cpu_over_wall / static_cast<double>(timer.ticks);
    sum += b.us_per_tick[i];
  }
  b.tick_us = sum;
  return b;
}

// Corner episodes 0, 1, ... of the corner benchmark (auto strategy, thesis2013 against itself)
// until min_time of wall time. The robots walk to their set-play places (no fast positioning),
// as this benchmark has always measured a corner.
Breakdown corner_breakdown(const BenchOptions& o) {
  CornerRequest req;
  req.config = o.config;
  req.config.set_value("corner.fast_positioning", false, "bench: the walk is simulated");
  req.seed = o.seed;
  const CornerTeams teams = load_corner_teams(req);
  PhaseTimer timer;
  double simulated = 0.0;
  const Stopwatch watch;
  for (int episode = 0; episode == 0 || watch.wall_s() < o.min_time_s; ++episode)
    simulated +=
        play_corner_episode(req, teams, episode, agents::CornerStrategy::Auto, &timer).simulated_s;
  return finish(timer, simulated, watch.cpu_s(), watch.wall_s());
}

// Normal play: a match from its kick-off for `seconds` of simulated time (the first seconds
// are the kick-off's positioning, as in any match), logged to /dev/null.
Breakdown match_breakdown(const BenchOptions& o, double seconds) {
  const MatchSpec spec{o.config, o.seed, 0, load_team(kDefaultTeam, o.config, TeamScope::Home),
                       load_team(kDefaultTeam, o.config, TeamScope::Away)};
  MatchLoop loop(spec);
  MatchLogWriter log("/dev/null", spec.seed, spec.config, loop.world().field());
  loop.attach_log(&log);
  PhaseTimer timer;
  loop.set_tick_observer(&timer);
  loop.begin_match();
  const Stopwatch watch;
  while (loop.time() < seconds) loop.tick();
  return finish(timer, loop.time(), watch.cpu_s(), watch.wall_s());
}

nlohmann::json report(const Breakdown& b, const Box2dFloor& floor) {
  nlohmann::json phases = nlohmann::json::object();
  for (int p = 0; p < kTickPhaseCount; ++p)
    phases[std::string(to_string(static_cast<TickPhase>(p)))] =
        b.us_per_tick[static_cast<std::size_t>(p)];
  const auto us = [&](TickPhase p) { return b.us_per_tick[static_cast<std::size_t>(p)]; };
  const double agents_us = us(TickPhase::AgentsHome) + us(TickPhase::AgentsAway);
  return {{"ticks", b.ticks},
          {"simulated_s", b.simulated_s},
          {"us_per_tick", phases},
          {"tick_us", b.tick_us},
          {"agents_us_per_tick", agents_us},
          {"agents_us_per_simulated_s", agents_us * static_cast<double>(b.ticks) / b.simulated_s},
          {"box2d_us_per_simulated_s",
           floor.cpu_us_per_step * static_cast<double>(b.ticks) / b.simulated_s},
          {"agents_over_box2d", agents_us / floor.cpu_us_per_step},
          {"engine_step_over_box2d", us(TickPhase::EngineStep) / floor.cpu_us_per_step},
          {"stack_over_box2d", b.tick_us / floor.cpu_us_per_step},
          {"cpu_over_wall", b.cpu_over_wall}};
}

}  // namespace

nlohmann::json bench_agents(const BenchOptions& options) {
  const Box2dFloor floor = measure_box2d_floor(options.config, options.min_time_s);
  const double match_s = options.quick ? 2.0 : 30.0;
  // Logging costs nothing unless a log is attached: the corner benchmark runs without one,
  // matches usually with one (here to /dev/null).
  return {{"dt", engine_params(options.config).dt},
          {"clock", "phases: steady clock x (thread CPU / wall); box2d: thread CPU"},
          {"box2d_step_us", floor.cpu_us_per_step},
          {"corner", report(corner_breakdown(options), floor)},
          {"match", report(match_breakdown(options, match_s), floor)}};
}

}  // namespace mslsim::tools
