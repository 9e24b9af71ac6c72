// `mslsim match`: one full match of two halves between two teams, as fast as the machine
// allows, with an optional mslsim.log/2 log.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "matches/config/config.h"
#include "matches/config/default_team.h"

namespace mslsim {

class MatchLoop;

struct MatchRequest {
  Config config;
  std::uint64_t seed = 1;
  std::string home{kDefaultTeam};  // preset name or team file
  std::string away{kDefaultTeam};
  std::optional<std::string> log_path;
  bool progress = false;  // a progress line on stderr (matches/batch/batch_progress.h)
  // Called after begin_match and after every tick, to watch (a RefBox log's belief recorder).
  std::function<void(const MatchLoop&)> on_tick = nullptr;
};

// Plays the match and returns the mslsim.match/1 result (wall-clock figures under "timing").
nlohmann::json play_match(const MatchRequest& request);

}  // namespace mslsim
