// `mslsim sweep` (issue 6, mslsim.sweep/1): a grid over configuration keys, each setting played
// on the same paired corner episodes, with the best setting named.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/corner_benchmark.h"

namespace mslsim {

struct SweepParam {
  std::string key;
  std::vector<nlohmann::json> values;
};

// "key=v1,v2,..." -> a parameter; every value is validated against the schema (InputError
// naming the flag, --param or the tournament's --vary, and the key).
SweepParam parse_sweep_param(const std::string& text, const Config& base, const std::string& flag = "--param");

// Every combination, the first parameter varying slowest.
std::vector<std::vector<std::pair<std::string, nlohmann::json>>> sweep_grid(const std::vector<SweepParam>& params);

// Runs `base` (its config, seed, episodes, strategies, teams, threads) once per grid point.
nlohmann::json run_sweep(const CornerRequest& base, const std::vector<SweepParam>& params);

std::string sweep_table(const nlohmann::json& result);

}  // namespace mslsim
