// A grid over configuration keys (`sweep --param`, `tournament --vary`; docs/design.md §5b): each
// key with its values, every combination a grid point. A key is a schema key, agents.K for both
// teams, or home.agents.K / away.agents.K for one team (config.h ScopedKey); the values are
// stored as the schema stores them (tools/grid_options.h reads them from the command line).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace mslsim {

struct GridParam {
  std::string key;  // as given, e.g. "home.agents.skill_selector.weights.push"
  std::vector<nlohmann::json> values;
};

// One grid point: a value for every key, in the order of the parameters.
using GridPoint = std::vector<std::pair<std::string, nlohmann::json>>;

// Every combination, the first parameter varying slowest.
std::vector<GridPoint> grid_points(const std::vector<GridParam>& params);

// "key=value,key=value" of a grid point, in its order (variant names, table rows), each value
// as it is typed: strings bare, numbers in their shortest exact text (2, 0.25).
std::string grid_point_label(const GridPoint& point);

}  // namespace mslsim
