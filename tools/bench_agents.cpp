// `mslsim bench --only agents`: what both TeamAgents' ticks cost per simulated second, in a
// corner episode and in normal play from a match, side by side with bare Box2D stepping the
// same bodies at the same step, and the rest of the tick broken down: engine step (Box2D,
// the engine's own laws and the vision capture), observation delivery, referee, logging.
//
// The tick is MatchLoop::tick (matches/match_loop.cpp) written out phase by phase with a
// timer between phases; the benchmark checks that its replica ends in the same truth state
// (World::state_hash) as MatchLoop itself and reports it ("replica_matches_loop").
// Phases are timed with the steady clock (cheap to read) and scaled by the run's thread CPU
// time over its wall time, so time spent waiting for a core on a shared machine is not charged.
#include <array>
#include <cmath>
#include <optional>

#include "agents/agents.h"
#include "engine/engine.h"
#include "engine/seed_mix.h"
#include "matches/agent_params.h"
#include "matches/corner_benchmark.h"
#include "matches/engine_params.h"
#include "matches/match_log.h"
#include "matches/match_loop.h"
#include "matches/referee_params.h"
#include "matches/team_file.h"
#include "referee/referee.h"
#include "referee/rules.h"
#include "tools/bench.h"

namespace mslsim::tools {

namespace {

using Clock = std::chrono::steady_clock;

// The agents' seeds as MatchLoop derives them (matches/match_loop.cpp); the replica check
// below fails loudly if the two drift apart.
std::uint64_t agent_seed(std::uint64_t seed, std::uint64_t episode, std::uint64_t stream) {
  return mix64(seed * kGoldenGamma ^ (episode + 0x632BE59BD9B4E019ull) * 0xBF58476D1CE4E5B9ull ^
               (stream + 1) * 0x94D049BB133111EBull);
}

enum Phase { kObservation, kAgentsHome, kAgentsAway, kEngineStep, kReferee, kLogging, kPhases };
constexpr const char* kPhaseNames[kPhases] = {"observation", "agents_home", "agents_away",
                                              "engine_step", "referee", "logging"};

// MatchLoop's tick, phase by phase.
struct ReplicaLoop {
  ReplicaLoop(const MatchSpec& spec, bool with_log)
      : physics(engine_params(spec.config)),
        world(physics, spec.seed, spec.episode),
        referee(referee_params(spec.config), physics),
        home(Team::Home, agent_params(spec.home.config), physics.field, agent_seed(spec.seed, spec.episode, 101)),
        away(Team::Away, agent_params(spec.away.config), physics.field, agent_seed(spec.seed, spec.episode, 102)),
        log_period(1.0 / spec.config.number("log.rate_hz")) {
    if (with_log) log.emplace("/dev/null", spec.seed, spec.config, physics.field);
  }

  agents::TeamAgent& team(Team t) { return t == Team::Home ? home : away; }

  void deliver(std::span<const referee::RefereeEvent> events) {
    referee_events.assign(events.begin(), events.end());
    for (const auto& e : referee_events) {
      if (e.kind != referee::RefereeEventKind::Refbox) continue;
      home.on_refbox(e.command);
      away.on_refbox(e.command);
    }
  }

  void log_tick() {
    if (!log) return;
    for (const auto& d : home.decisions()) log->event(decision_event_json(Team::Home, d));
    for (const auto& d : away.decisions()) log->event(decision_event_json(Team::Away, d));
    for (const auto& e : world.events())
      if (e.kind == engine::EventKind::Touch) log->event(touch_event_json(e));
    for (const auto& e : referee_events) log->event(referee_event_json(e));
    const double t = world.time();
    if (t + 1e-9 < next_frame) return;
    next_frame += log_period;
    while (next_frame <= t) next_frame += log_period;
    nlohmann::json robots = nlohmann::json::array();
    for (const auto& r : world.state().robots) {
      if (!r.active) continue;
      const agents::RobotStatus status = team(r.team).status(r.id);
      robots.push_back(robot_json(r, &status));
    }
    log->frame({{"t", t},
                {"play_mode", std::string(to_string(referee.play_mode()))},
                {"ball", ball_json(world.state().ball)},
                {"robots", std::move(robots)}});
  }

  void tick() {
    auto t0 = Clock::now();
    auto lap = [&](Phase p) {
      const auto t1 = Clock::now();
      phase_s[p] += std::chrono::duration<double>(t1 - t0).count();
      t0 = t1;
    };
    for (Team t : {Team::Home, Team::Away})
      for (int id = 1; id <= kRobotsPerTeam; ++id)
        if (world.robot(t, id).active)
          if (auto obs = world.observe(t, id)) team(t).on_observation(*obs);
    lap(kObservation);
    const double now = world.time();
    const auto home_cmds = home.tick(now);
    lap(kAgentsHome);
    const auto away_cmds = away.tick(now);
    lap(kAgentsAway);
    for (int id = 1; id <= kRobotsPerTeam; ++id) {
      world.command(Team::Home, id, home_cmds[static_cast<std::size_t>(id - 1)]);
      world.command(Team::Away, id, away_cmds[static_cast<std::size_t>(id - 1)]);
    }
    world.step();
    lap(kEngineStep);
    deliver(referee.update(world));
    lap(kReferee);
    log_tick();
    lap(kLogging);
    ++ticks;
  }

  engine::EngineParams physics;
  engine::World world;
  referee::Referee referee;
  agents::TeamAgent home;
  agents::TeamAgent away;
  double log_period;
  double next_frame = 0.0;
  std::optional<MatchLogWriter> log;
  std::vector<referee::RefereeEvent> referee_events;
  std::array<double, kPhases> phase_s{};
  long ticks = 0;
};

// The corner episode's set-up and end (matches/corner_benchmark.cpp play_corner_episode).
struct CornerSetup {
  MatchSpec spec;
  CornerSituation situation;
};

CornerSetup corner_setup(const Config& config, std::uint64_t seed, int episode) {
  CornerSetup s{{config, seed, static_cast<std::uint64_t>(episode), load_team("thesis2013", config),
                 load_team("thesis2013", config)},
                corner_situation(config, seed, episode)};
  s.spec.home.config.set_value("agents.set_play.corner_receiver_dist", s.situation.receiver_dist, "corner situation");
  s.spec.home.config.set_value("agents.set_play.corner_receiver_x", s.situation.receiver_x, "corner situation");
  return s;
}

template <class Loop>
void begin_corner(Loop& loop, engine::World& world, const referee::Referee& referee, const CornerSituation& sit) {
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    world.place_robot(Team::Home, i + 1, sit.home_start[i]);
    world.place_robot(Team::Away, i + 1, sit.away_start[i]);
  }
  loop.team(Team::Home).set_corner_strategy(agents::CornerStrategy::Auto);
  const FieldGeometry& field = world.field();
  const Vec2 ball = referee::corner_spot(field, referee.params().corner_ball_inset, Team::Away,
                                         {sit.corner_x_sign * field.half_width(), field.half_length()});
  loop.begin_set_piece(RefboxCommandKind::Corner, Team::Home, ball);
}

// The episode is over (as the corner benchmark scores it): after START, a goal, out, a foul,
// an away touch, or corner.duration.
struct CornerEnd {
  std::optional<double> start;
  bool over = false;
  void see(std::span<const referee::RefereeEvent> referee_events, std::span<const engine::Event> engine_events,
           double now, double duration) {
    for (const auto& e : referee_events) {
      if (e.kind == referee::RefereeEventKind::Refbox && e.command.kind == RefboxCommandKind::Start && !start)
        start = e.t;
      else if (start && (e.kind == referee::RefereeEventKind::Goal || e.kind == referee::RefereeEventKind::Out ||
                         e.kind == referee::RefereeEventKind::Foul))
        over = true;
    }
    if (!start) return;
    for (const auto& e : engine_events)
      if (e.kind == engine::EventKind::Touch && e.team == Team::Away) over = true;
    if (now - *start >= duration) over = true;
  }
};

struct Breakdown {
  std::array<double, kPhases> us_per_tick{};
  double tick_us = 0.0;
  double cpu_over_wall = 0.0;
  double simulated_s = 0.0;
  long ticks = 0;
  bool replica_matches_loop = false;
};

Breakdown finish(const std::array<double, kPhases>& phase_s, long ticks, double simulated, double cpu, double wall,
                 bool replica_ok) {
  Breakdown b;
  b.ticks = ticks;
  b.simulated_s = simulated;
  b.cpu_over_wall = wall > 0.0 ? std::min(1.0, cpu / wall) : 1.0;
  double sum = 0.0;
  for (int p = 0; p < kPhases; ++p) {
    b.us_per_tick[p] = 1e6 * phase_s[p] * b.cpu_over_wall / static_cast<double>(ticks);
    sum += b.us_per_tick[p];
  }
  b.tick_us = sum;
  b.replica_matches_loop = replica_ok;
  return b;
}

// Corner episodes 0, 1, ... (auto strategy) until min_time of wall time, then episode 0 once
// more through MatchLoop itself for the replica check.
Breakdown corner_breakdown(const BenchOptions& o, bool with_log) {
  const double duration = o.config.number("corner.duration");
  std::array<double, kPhases> phase_s{};
  long ticks = 0;
  double simulated = 0.0;
  std::uint64_t replica_hash = 0;
  const Stopwatch watch;
  for (int episode = 0; episode == 0 || watch.wall_s() < o.min_time_s; ++episode) {
    const CornerSetup setup = corner_setup(o.config, o.seed, episode);
    ReplicaLoop loop(setup.spec, with_log);
    struct Begin {
      ReplicaLoop& l;
      agents::TeamAgent& team(Team t) { return l.team(t); }
      void begin_set_piece(RefboxCommandKind k, std::optional<Team> t, Vec2 b) {
        l.deliver(l.referee.begin_set_piece(l.world, k, t, b));
      }
    } begin{loop};
    begin_corner(begin, loop.world, loop.referee, setup.situation);
    const double cap = loop.referee.params().positioning_time + loop.referee.params().stop_duration + duration + 5.0;
    CornerEnd end;
    while (!end.over && loop.world.time() < cap) {
      loop.tick();
      end.see(loop.referee_events, loop.world.events(), loop.world.time(), duration);
    }
    if (episode == 0) replica_hash = loop.world.state_hash();
    for (int p = 0; p < kPhases; ++p) phase_s[p] += loop.phase_s[p];
    ticks += loop.ticks;
    simulated += loop.world.time();
  }
  const double cpu = watch.cpu_s(), wall = watch.wall_s();
  // The same episode through MatchLoop.
  const CornerSetup setup = corner_setup(o.config, o.seed, 0);
  MatchLoop real(setup.spec);
  begin_corner(real, real.world(), real.referee(), setup.situation);
  const double cap = real.referee().params().positioning_time + real.referee().params().stop_duration + duration + 5.0;
  CornerEnd end;
  while (!end.over && real.time() < cap) {
    real.tick();
    end.see(real.referee_events(), real.engine_events(), real.time(), duration);
  }
  return finish(phase_s, ticks, simulated, cpu, wall, real.world().state_hash() == replica_hash);
}

// Normal play: a match from its kick-off for `seconds` of simulated time (the first seconds
// are the kick-off's positioning, as in any match).
Breakdown match_breakdown(const BenchOptions& o, double seconds, bool with_log) {
  const MatchSpec spec{o.config, o.seed, 0, load_team("thesis2013", o.config), load_team("thesis2013", o.config)};
  ReplicaLoop loop(spec, with_log);
  loop.deliver(loop.referee.begin_match(loop.world));
  const Stopwatch watch;
  while (loop.world.time() < seconds) loop.tick();
  const double cpu = watch.cpu_s(), wall = watch.wall_s();
  MatchLoop real(spec);
  real.begin_match();
  while (real.time() < seconds) real.tick();
  return finish(loop.phase_s, loop.ticks, loop.world.time(), cpu, wall,
                real.world().state_hash() == loop.world.state_hash());
}

nlohmann::json report(const Breakdown& b, const Box2dFloor& floor) {
  nlohmann::json phases = nlohmann::json::object();
  for (int p = 0; p < kPhases; ++p) phases[kPhaseNames[p]] = b.us_per_tick[p];
  const double agents_us = b.us_per_tick[kAgentsHome] + b.us_per_tick[kAgentsAway];
  return {{"ticks", b.ticks},
          {"simulated_s", b.simulated_s},
          {"us_per_tick", phases},
          {"tick_us", b.tick_us},
          {"agents_us_per_tick", agents_us},
          {"agents_us_per_simulated_s", agents_us * static_cast<double>(b.ticks) / b.simulated_s},
          {"box2d_us_per_simulated_s", floor.cpu_us_per_step * static_cast<double>(b.ticks) / b.simulated_s},
          {"agents_over_box2d", agents_us / floor.cpu_us_per_step},
          {"engine_step_over_box2d", b.us_per_tick[kEngineStep] / floor.cpu_us_per_step},
          {"stack_over_box2d", b.tick_us / floor.cpu_us_per_step},
          {"cpu_over_wall", b.cpu_over_wall},
          {"replica_matches_loop", b.replica_matches_loop}};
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
          {"corner", report(corner_breakdown(options, false), floor)},
          {"match", report(match_breakdown(options, match_s, true), floor)}};
}

}  // namespace mslsim::tools
