// What `mslsim learn corner-selector` learns from (docs/corners.md "A selector that learns"):
// the (situation, draw) units of corners results that hold both forced plays, each with the
// decision-time features every forced play's robots knew and the two plays' outcomes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mslsim {

struct TrainingUnit {
  int situation = 0;  // (result, episode) numbered in order of appearance
  int draw = 0;
  std::vector<double> push_x, handle_x;  // each forced play's features (NaN: not measured)
  bool push_goal = false, handle_goal = false;
  std::optional<bool> auto_goal;  // when the result has auto too
};

struct TrainingSet {
  std::vector<std::string> features;  // agents::corner_feature_fields() names, in order
  std::vector<TrainingUnit> units;    // in the results' order, then episode, then draw
  int situations = 0;
  nlohmann::json inputs = nlohmann::json::array();  // per result: path, seed, episodes, draws, ..
};

// The units of `results` (parsed corners results, mslsim.corners/1, with their paths for
// messages). InputError naming the file when one is not a corners result, lacks forced push or
// forced handle, or has an episode of either without decision-time features.
struct NamedResult {
  std::string path;
  nlohmann::json result;
};
TrainingSet corner_training_set(const std::vector<NamedResult>& results);

}  // namespace mslsim
