// `corners --table F.csv[.gz]` (docs/corners.md "The episode table"): one row per played
// episode, for pandas or a spreadsheet: episode, draw, strategy, outcome, goal (1 or 0), chosen,
// then every decision-time feature in agents::corner_feature_fields() order, then push_failed.
// A feature not measured, or an episode without a decision, is an empty cell.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mslsim {

std::vector<std::string> corner_csv_columns();
std::string corner_csv_row(const nlohmann::json& episode_record);

// InputError naming `option` and the path when a file cannot be made there (a missing folder,
// no permission): checked before a batch starts; nothing is left behind.
void check_corner_csv_path(const std::string& path, const std::string& option);
// The table of `episode_results`, gzip when the path ends in .gz, written to a temporary beside
// the path and renamed: never half-written under its name. InputError naming `option`.
void write_corner_csv(const std::string& path, const nlohmann::json& episode_results,
                      const std::string& option);

}  // namespace mslsim
