// Teams (docs/design.md §5b; the format in docs/teams.md). A team is a preset
// (matches/config/teams/*.json, embedded) or a file, both
//   {"name": "..", "description": "..", "extends": "<preset or file>", "parameters": {<agents.*>}}
// `parameters` are agents.* keys, nested, without the "agents" prefix, and override only what
// they name. `extends` names a preset or a file (a relative path is relative to the extending
// file); chains are allowed, a cycle is an error naming its files. A team without `extends` is
// laid over the embedded defaults, which are the default team's values (default_team.h).
//
// A team's resolved agents.*, lowest first: the embedded defaults, the team chain (its root
// first), --config files and --set agents.K (both teams, in command order), then the team's
// own side's values (--set home.agents.K, --param away.agents.K, ...).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/config/config.h"
#include "matches/config/config_fragments.h"
#include "matches/config/default_team.h"
#include "matches/match/match_loop.h"

namespace mslsim {

// The embedded presets (generated from matches/config/teams/*.json).
std::span<const ConfigFragment> team_preset_files();
std::vector<std::string> team_preset_names();

// A preset name ("thesis2013") or a path to a team file, resolved over `base` (its both-teams
// values win over the chain). InputError naming the file (and line, for malformed JSON), the key,
// a missing parent or the files of a cycle on bad input.
TeamSpec load_team(std::string_view name_or_path, const Config& base);
// The same for one side: `base`'s values for that team (--set home.agents.K) applied last.
TeamSpec load_team(std::string_view name_or_path, const Config& base, TeamScope side);

// A team's resolved agents.* as nested JSON ({"agents": {..}}), and its hash.
nlohmann::json team_agents_json(const TeamSpec& team);
std::string team_config_hash(const TeamSpec& team);

// {"name", "origin", "extends", "config_hash"} of a team, with "plugin" and "plugin_digest" for a
// plugin team; {"home": .., "away": ..} of both.
nlohmann::json team_json(const TeamSpec& team);
nlohmann::json teams_json(const TeamSpec& home, const TeamSpec& away);
// A teams block (or any JSON holding team blocks) without the plugins' digests: what a ledger's
// identity keeps, so that a rebuilt plugin resumes its ledger (docs/plugins.md "Plugins and the
// ledger").
nlohmann::json without_plugin_digests(nlohmann::json teams);
// {team name: plugin_digest} of every team block in `teams` with a plugin (an empty object: none).
nlohmann::json plugin_digests(const nlohmann::json& teams);

// The run's configuration hash (results' "config_hash"): the world's keys and both teams'
// resolved agents.*, no display-only key. Equal resolutions hash equal however they were spelled.
std::string run_config_hash(const Config& config, const TeamSpec& home, const TeamSpec& away);
// The same for a tournament's entrants: the world's keys and each team's resolved agents.*, in
// order.
std::string run_config_hash(const Config& config, const std::vector<TeamSpec>& teams);
// What that hash covers, as results carry it ("configuration"): {"world": {the world's keys},
// "home": {"agents": {..}}, "away": {"agents": {..}}}, every value resolved.
nlohmann::json run_configuration_json(const Config& config, const TeamSpec& home,
                                      const TeamSpec& away);

}  // namespace mslsim
