// One match or episode: the tick of docs/design.md §1 that every runner shares (match, corners,
// experiments, regression tests):
//   engine.observe -> agents (worldmodel .. motion) -> DriveCommand -> engine step
//   -> engine events -> referee -> RefboxCommand -> agents (next tick)
// with an optional mslsim.log/2 log of frames and events (matches/match/log_events.h).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "agents/agents.h"
#include "engine/engine.h"
#include "matches/config/config.h"
#include "matches/match/goal_line_crossing.h"
#include "matches/match/log_events.h"
#include "matches/match/match_log.h"
#include "referee/referee.h"

namespace mslsim {

// A team: its name, its own resolved configuration (matches/config/team_file.h: the base
// configuration with the team chain's `agents.*` parameters, then the user's, merged over it) and
// where it came from.
struct TeamSpec {
  std::string name;
  Config config;
  std::string origin;                // the preset's name or the team file's path
  std::vector<std::string> extends;  // the presets and files it extends, nearest first
  std::string plugin;         // a plugin team's shared library (docs/plugins.md), checked; "" none
  std::string plugin_digest;  // FNV-1a 64 of that library's bytes (16 hex digits); "" none
};

struct MatchSpec {
  Config config;  // engine, referee and log keys are read from here
  std::uint64_t seed = 1;
  std::uint64_t episode = 0;
  TeamSpec home;
  TeamSpec away;
};

// The parameters a match loop reads from its configurations, resolved: a batch of episodes
// resolves them once and copies them into each episode's loop (no per-episode parsing).
struct ResolvedMatch {
  engine::EngineParams physics;
  referee::RefereeParams referee;
  agents::AgentParams home;
  agents::AgentParams away;
  double log_rate_hz = 0.0;
  std::string home_plugin, away_plugin;  // TeamSpec::plugin of each side
  std::string home_name, away_name;      // TeamSpec::name of each side (a plugin's crash names it)
};
ResolvedMatch resolve_match(const Config& config, const TeamSpec& home, const TeamSpec& away);

// The phases of one tick, in the order they run (docs/design.md §1).
enum class TickPhase : std::uint8_t {
  Observation,
  AgentsHome,
  AgentsAway,
  EngineStep,
  Referee,
  Logging
};
inline constexpr int kTickPhaseCount = 6;
std::string_view to_string(TickPhase phase);  // "observation", "agents_home", ... "logging"

// Told when a tick begins and as each of its phases ends (a benchmark's phase timer). It only
// watches: the tick is the same with or without one.
class TickObserver {
 public:
  virtual ~TickObserver() = default;
  virtual void tick_begins() = 0;
  virtual void phase_ends(TickPhase phase) = 0;
};

class MatchLoop {
 public:
  explicit MatchLoop(const MatchSpec& spec);
  // The same loop from parameters already resolved (resolve_match of the spec's parts).
  MatchLoop(const ResolvedMatch& params, std::uint64_t seed, std::uint64_t episode);
  ~MatchLoop();
  MatchLoop(const MatchLoop&) = delete;
  MatchLoop& operator=(const MatchLoop&) = delete;

  // Write frames (at log.rate_hz) and events to `log` from now on; the loop does not own it.
  void attach_log(MatchLogWriter* log);
  // Tell `observer` about every tick from now on (nullptr: nobody); the loop does not own it.
  void set_tick_observer(TickObserver* observer);

  // Starts: a whole match (FIRST_HALF, kick-off), or an episode at a set piece.
  void begin_match();
  void begin_set_piece(RefboxCommandKind kind, std::optional<Team> team, Vec2 ball);

  // One fixed step of sim.dt.
  void tick();

  double time() const;
  engine::World& world();
  const engine::World& world() const;
  const referee::Referee& referee() const;
  agents::TeamAgent& team(Team team);
  const agents::TeamAgent& team(Team team) const;

  // What the last tick (or begin_*) produced.
  std::span<const referee::RefereeEvent> referee_events() const;
  std::span<const engine::Event> engine_events() const;

  // The log's summary line content: score and duration.
  nlohmann::json summary() const;

  // What the log makes of the last tick's events (docs/design.md §5c): a referee event as logged (a
  // goal with where the ball's centre crossed the line), and a touch's or impact's `how` (push only
  // for a robot doing the push action, logged_touch_how).
  nlohmann::json event_json(const referee::RefereeEvent& event) const;
  std::string_view touch_how(const engine::Event& touch) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mslsim
