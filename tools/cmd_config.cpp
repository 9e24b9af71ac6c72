#include <iostream>

#include "tools/commands.h"

#include "matches/config/config_rules.h"
#include "matches/config/default_team.h"
#include "matches/config/team_file.h"

namespace mslsim::tools {

namespace {

nlohmann::json schema_json() {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& k : Config::schema()) {
    nlohmann::json d = {{"default", k.default_value}, {"source", k.source}, {"doc", k.doc}};
    if (!k.unit.empty()) d["unit"] = k.unit;
    if (k.min) d["min"] = *k.min;
    if (k.max) d["max"] = *k.max;
    if (k.min_exclusive) d["min_exclusive"] = true;
    if (k.max_exclusive) d["max_exclusive"] = true;
    if (!k.choices.empty()) d["choices"] = k.choices;
    if (k.display_only) d["display_only"] = true;
    out[k.key] = d;
  }
  // The relations between two keys (matches/config/config_rules.h), as the fragments declare them.
  nlohmann::json rules = nlohmann::json::array();
  for (const ConfigRule& r : config_rules())
    rules.push_back(
        {{"key", r.key}, {r.at_most ? "at_most" : "at_least", r.bound}, {"source", r.source}});
  out["rules"] = rules;
  return out;
}

// The world's keys and the default team's resolved agents.* (what --home plays when
// none is given); one team's own values, if any were set, under "home" and "away" as given.
nlohmann::json world_and_default_team(const Config& config) {
  nlohmann::json out = load_team(kDefaultTeam, config).config.to_json();
  const nlohmann::json given = config.to_json();
  for (const char* side : {"home", "away"})
    if (given.contains(side)) out[side] = given[side];
  return out;
}

}  // namespace

void add_config_command(CLI::App& app) {
  auto* config = app.add_subcommand("config", "inspect the configuration");
  config->require_subcommand(1);

  auto* dump = config->add_subcommand(
      "dump", "print the fully resolved configuration as JSON: the world and the default team (" +
                  std::string(kDefaultTeam) +
                  "), after --config and --set; or one team's agents.* (--team)");
  auto options = std::make_shared<CommonOptions>();
  dump->add_option("--config", options->config_files, "JSON configuration file(s)")
      ->type_name("FILE");
  dump->add_option("--set", options->sets, "override one key: dotted.key=value (repeatable)")
      ->type_name("KEY=VALUE");
  auto describe = std::make_shared<bool>(false);
  auto team = std::make_shared<std::string>();
  dump->add_flag("--describe", *describe,
                 "print the schema instead: every key with its default, unit, range and source");
  dump->add_option("--team", *team,
                   "print this team's resolved agents.* (a preset name or a team file)")
      ->type_name("TEAM");
  dump->callback([options, describe, team] {
    if (*describe) {
      std::cout << schema_json().dump(2) << "\n";
      return;
    }
    const Config resolved = resolve_config(*options);
    if (team->empty()) {
      std::cout << world_and_default_team(resolved).dump(2) << "\n";
      return;
    }
    for (TeamScope side : {TeamScope::Home, TeamScope::Away})
      if (!resolved.team_values(side).empty())
        throw InputError("config dump --team: --set " + std::string(to_string(side)) +
                         ".agents.K sets one side of a match; the team shown takes agents.K");
    std::cout << team_agents_json(load_team(*team, resolved)).dump(2) << "\n";
  });
}

}  // namespace mslsim::tools
