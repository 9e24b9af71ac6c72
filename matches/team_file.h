// Teams as JSON files over the configuration (issue 5): {"name": "..", "description": "..",
// "parameters": {<agents.* keys, nested, without the "agents" prefix>}}. Built-in presets live
// in matches/teams/*.json and are embedded; --home/--away take a preset name or a file path.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "matches/config.h"
#include "matches/config_fragments.h"
#include "matches/match_loop.h"

namespace mslsim {

// The embedded presets (generated from matches/teams/*.json).
std::span<const ConfigFragment> team_preset_files();
std::vector<std::string> team_preset_names();

// A preset name ("thesis2013") or a path to a team file; the team's parameters are merged over
// `base`. InputError naming the file (and line, for malformed JSON) or the key on bad input.
TeamSpec load_team(std::string_view name_or_path, const Config& base);

}  // namespace mslsim
