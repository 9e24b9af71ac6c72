// `mslsim match`: one full match of two halves between two teams, as fast as the machine
// allows, with an optional mslsim.log/2 log.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "matches/config/config.h"
#include "matches/config/default_team.h"

namespace mslsim {

struct MatchRequest {
  Config config;
  std::uint64_t seed = 1;
  std::string home{kDefaultTeam};  // preset name or team file
  std::string away{kDefaultTeam};
  std::optional<std::string> log_path;
  bool progress = false;  // a progress line on stderr (matches/batch/batch_progress.h)
};

// Plays the match and returns the mslsim.match/1 result (wall-clock figures under "timing").
nlohmann::json play_match(const MatchRequest& request);

}  // namespace mslsim
