// What a corner batch is asked to play (docs/design.md §5 `mslsim corners`): the configuration,
// the master seed, the number of situations, the strategies each is played with, the two teams,
// and how the work is run (threads, a shard of it, logs, progress).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agents/params.h"
#include "matches/config/config.h"
#include "matches/config/default_team.h"

namespace mslsim {

struct Shard {
  int index = 1;  // 1..count
  int count = 1;
};

// push, handle, auto: every strategy, in the order results list them. (Out of line: GCC 12 at -O3
// takes an inlined initializer list here for uninitialized, -Wmaybe-uninitialized.)
std::vector<agents::CornerStrategy> all_corner_strategies();

// Which episodes' logs --log-dir keeps (--log-only, matches/corners/corner_logs.h): an episode is
// kept when its strategy, its outcome and its chosen skill are each in their list (an empty list:
// any).
struct CornerLogFilter {
  std::vector<std::string> strategies;
  std::vector<std::string> outcomes;
  std::vector<std::string> chosen;
};

// Auto's corner play chosen by code of one's own (docs/design.md §5d, the Python module's
// `selector`): given the decision (corner_decision_json without "chosen", plus "episode", "seed"
// the batch's and "noise_seed" the episode's noise streams'), push or pass. Called once per auto
// episode from the batch's threads at once; forced strategies never call it. What it throws ends
// the batch: throw OwnCodeError (matches/own_code_error.h) to have the cause rethrown as it was.
using CornerSelector = std::function<agents::Skill(const nlohmann::json& decision)>;

struct CornerRequest {
  Config config;
  std::uint64_t seed = 1;
  int episodes = 100;
  // Noise draws of every situation (--draws): draw d of episode k is episode k with
  // corner.noise_draw = d (on top of the configured corner.noise_draw).
  int draws = 1;
  std::vector<agents::CornerStrategy> strategies = all_corner_strategies();
  std::string home{kDefaultTeam};  // preset name or team file
  std::string away{kDefaultTeam};
  int threads = 1;
  Shard shard;
  std::optional<std::string> log_dir;
  bool log_gzip = false;     // --log-gz: corner_K_S.log.gz
  CornerLogFilter log_only;  // --log-only
  bool progress = false;     // a progress line on stderr
  bool trace = false;  // each episode record carries its trace (matches/corners/corner_trace.h)
  // --no-episodes (false): the result without its per-episode lists ("episode_results",
  // "situations"), the records streamed to the ledger or the table instead of held, memory flat
  // in the episodes (matches/corners/corner_tally.h).
  bool episode_results = true;
  CornerSelector selector;  // auto's corner play of one's own (empty: the skill selector's)
};

}  // namespace mslsim
