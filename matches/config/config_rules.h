// Relations between two configuration keys (docs/design.md §5): "must not exceed", "at most",
// "at least", declared as data beside the keys. A schema fragment may carry a top-level
//   "rules": [{"key": "agents.push.poi_min_dist", "at_most": "agents.push.poi_max_dist",
//              "source": "..."}]
// ("at_least" for the other direction). Every resolved configuration (the world's after --config
// and --set, each team's after its file and its side's values, each grid point's) is checked.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "matches/config/config.h"

namespace mslsim {

struct ConfigRule {
  std::string key;          // the key bounded, e.g. "agents.push.poi_min_dist"
  std::string bound;        // the key it is bounded by, e.g. "agents.push.poi_max_dist"
  bool at_most = true;      // key <= bound (false: key >= bound)
  std::string source;       // why the relation holds
  std::string fragment;     // the schema fragment that declares it
  bool world_only() const;  // neither key is a team's (agents.*)
};

// Every rule of the embedded schema, in fragment order; a rule naming an unknown or non-numeric
// key is a schema error (std::logic_error) at first use.
const std::vector<ConfigRule>& config_rules();

// The first broken rule's message, naming both keys and their values, or "" when all hold.
// `world_only`: only the rules between two world keys (a base configuration whose agents.* a
// team file may still change).
std::string broken_config_rule(const Config& config, bool world_only = false);

// InputError "<origin>: <broken rule>" when a rule is broken.
void check_config_rules(const Config& config, std::string_view origin, bool world_only = false);

}  // namespace mslsim
