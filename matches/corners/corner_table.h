// The corner benchmark's terminal table: a row per strategy (episodes, goals, success with its
// 95% interval, every outcome, time to goal), auto's choices, and the paired comparisons.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace mslsim {

std::string corner_table(const nlohmann::json& result);  // of an mslsim.corners/1 result
// "home (attacking): A, away (defending): B\n" of a result's "teams" ("" when it has none).
std::string corner_sides_line(const nlohmann::json& result);

}  // namespace mslsim
