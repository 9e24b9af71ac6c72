#include "matches/config/team_file.h"
#include "matches/config/guarded_json.h"

#include "matches/config/agent_params.h"
#include "matches/config/config_rules.h"
#include "matches/config/corner_model_file.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "matches/batch/ledger_digest.h"
#include "matches/plugin/plugin_library.h"

namespace mslsim {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// One team of a chain, as read: where it came from and its fields.
struct TeamLayer {
  std::string origin;  // the preset's name or the file's path
  std::string label;   // "team preset 'x'" or "team file 'p'", for errors
  std::string id;      // what a cycle is judged by: the preset's name or the file's canonical path
  bool preset = false;
  std::optional<fs::path> dir;  // a file's folder: where its relative `extends` is found
  json doc;
};

std::string preset_list() {
  std::string names;
  for (const auto& n : team_preset_names()) names += (names.empty() ? "" : ", ") + n;
  return names;
}

json parse_team(const std::string& text, const std::string& label) {
  const json doc = read_guarded_json(text, label, {.comments = true});
  if (!doc.is_object()) throw InputError(label + ": expected a JSON object");
  for (const auto& [key, _] : doc.items())
    if (key != "name" && key != "description" && key != "extends" && key != "parameters" &&
        key != "plugin")
      throw InputError(label + ": unknown field '" + key +
                       "' (expected name, description, extends, parameters, plugin)");
  if (!doc.contains("name") || !doc["name"].is_string() || doc["name"].get<std::string>().empty())
    throw InputError(label + ": \"name\" must be a non-empty string");
  if (doc.contains("description") && !doc["description"].is_string())
    throw InputError(label + ": \"description\" must be a string");
  if (doc.contains("extends") &&
      (!doc["extends"].is_string() || doc["extends"].get<std::string>().empty()))
    throw InputError(label + ": \"extends\" must name a preset or a team file");
  if (doc.contains("parameters") && !doc["parameters"].is_object())
    throw InputError(label + ": \"parameters\" must be an object");
  if (doc.contains("plugin") &&
      (!doc["plugin"].is_string() || doc["plugin"].get<std::string>().empty()))
    throw InputError(
        label + ": \"plugin\" must name a shared library (PATH.so, relative to the team file)");
  return doc;
}

// A preset by name, else a file (relative to `dir` when given and the path is relative).
std::optional<TeamLayer> read_layer(std::string_view name_or_path,
                                    const std::optional<fs::path>& dir) {
  for (const auto& f : team_preset_files())
    if (std::string(f.name) == std::string(name_or_path) + ".json") {
      const std::string name(name_or_path);
      const std::string label = "team preset '" + name + "'";
      return TeamLayer{name, label,        "preset:" + name,
                       true, std::nullopt, parse_team(std::string(f.text), label)};
    }
  fs::path path{std::string(name_or_path)};
  if (dir && path.is_relative()) path = *dir / path;
  path = path.lexically_normal();
  std::ifstream in(path, std::ios::binary);
  if (!in || fs::is_directory(path)) return std::nullopt;
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  const std::string label = "team file '" + path.string() + "'";
  return TeamLayer{path.string(),
                   label,
                   "file:" + (ec ? path : canonical).string(),
                   false,
                   path.parent_path(),
                   parse_team(buffer.str(), label)};
}

// The chain of `name_or_path`, the team itself first.
std::vector<TeamLayer> read_chain(std::string_view name_or_path) {
  std::vector<TeamLayer> chain;
  std::optional<TeamLayer> layer = read_layer(name_or_path, std::nullopt);
  if (!layer)
    throw InputError("team '" + std::string(name_or_path) + "': neither a preset (" +
                     preset_list() + ") nor a readable file");
  while (true) {
    const auto seen = std::find_if(chain.begin(), chain.end(),
                                   [&](const TeamLayer& l) { return l.id == layer->id; });
    if (seen != chain.end()) {
      std::string cycle;
      for (auto it = seen; it != chain.end(); ++it) cycle += it->origin + " -> ";
      throw InputError(chain.front().label + ": its extends chain is a cycle: " + cycle +
                       layer->origin);
    }
    chain.push_back(std::move(*layer));
    const TeamLayer& child = chain.back();
    if (!child.doc.contains("extends")) return chain;
    const std::string parent = child.doc["extends"];
    // A preset extends presets only: it is embedded, so it has no folder to find a file in.
    layer = read_layer(parent, child.dir);
    if (!layer || (child.preset && !layer->preset)) {
      std::string what = "neither a preset (" + preset_list() + ")";
      if (!child.preset)
        what += " nor a readable file (relative to '" +
                (child.dir->empty() ? std::string(".") : child.dir->string()) + "')";
      throw InputError(child.label + ": extends '" + parent + "', " + what);
    }
  }
}

TeamSpec resolve_team(std::string_view name_or_path, const Config& base,
                      std::optional<TeamScope> side) {
  const std::vector<TeamLayer> chain = read_chain(name_or_path);
  TeamSpec team{
      chain.front().doc["name"].get<std::string>(), base, chain.front().origin, {}, {}, {}};
  for (std::size_t i = 1; i < chain.size(); ++i) team.extends.push_back(chain[i].origin);
  // The nearest plugin of the chain (a preset has none: it has no folder), loaded once to check it.
  for (const TeamLayer& layer : chain)
    if (layer.doc.contains("plugin")) {
      if (layer.preset) throw InputError(layer.label + ": a preset cannot name a plugin");
      fs::path path{layer.doc["plugin"].get<std::string>()};
      if (path.is_relative()) path = *layer.dir / path;
      team.plugin = path.lexically_normal().string();
      check_plugin(team.plugin, layer.label);
      const auto digest = file_digest(team.plugin);
      if (!digest) throw InputError(layer.label + ": plugin '" + team.plugin + "': cannot be read");
      team.plugin_digest = *digest;
      break;
    }
  // The root first: each team overrides only what it names.
  for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    if (it->doc.contains("parameters"))
      team.config.merge_json(it->doc["parameters"], it->label, "agents");
  // A corner model named by a team file is relative to that file's folder (the nearest that
  // names it wins, as its value does); one named by the user, to the working folder.
  for (const TeamLayer& layer : chain) {
    if (!layer.doc.contains("parameters")) continue;
    Config probe = Config::defaults();
    probe.merge_json(layer.doc["parameters"], layer.label, "agents");
    if (!probe.explicit_keys().contains(kCornerModelKey)) continue;
    fs::path path{probe.text(kCornerModelKey)};
    if (!path.empty() && path.is_relative() && layer.dir) path = *layer.dir / path;
    team.config.set_value(kCornerModelKey, path.lexically_normal().string(), layer.label);
    break;
  }
  // What the user set for both teams (--config, --set, a sweep's --param) wins over the chain,
  for (const auto& key : base.explicit_keys())
    team.config.set_value(key, base.value(key), "explicit setting");
  // and what the user set for this team wins over that.
  if (side)
    for (const auto& [key, value] : base.team_values(*side))
      team.config.set_value(key, value, std::string(to_string(*side)) + ".agents setting");
  team.config.drop_team_values();
  // Relations between keys hold for the team as it plays (the schema's "rules").
  const std::string label =
      "team '" + team.name + "'" + (side ? " (" + std::string(to_string(*side)) + ")" : "");
  check_config_rules(team.config, label);
  check_push_maxima(team.config, label);
  // Its corner model, read once here so that a bad one is named with the team before any play.
  if (const std::string& model = team.config.text(kCornerModelKey); !model.empty())
    load_corner_model(model, label + " " + std::string(kCornerModelKey));
  return team;
}

}  // namespace

std::vector<std::string> team_preset_names() {
  std::vector<std::string> names;
  for (const auto& f : team_preset_files()) {
    std::string n(f.name);
    if (n.ends_with(".json")) n.resize(n.size() - 5);
    names.push_back(n);
  }
  return names;
}

TeamSpec load_team(std::string_view name_or_path, const Config& base) {
  return resolve_team(name_or_path, base, std::nullopt);
}

TeamSpec load_team(std::string_view name_or_path, const Config& base, TeamScope side) {
  return resolve_team(name_or_path, base, side);
}

json team_agents_json(const TeamSpec& team) {
  json all = team.config.result_json();
  json j = {{"agents", all["agents"]}};
  // A corner model's file is its content: two different models never share a hash.
  if (const std::string& model = team.config.text(kCornerModelKey); !model.empty())
    j["corner_model_digest"] = load_corner_model(model, kCornerModelKey).digest;
  return j;
}

std::string team_config_hash(const TeamSpec& team) {
  return config_hash_of(team_agents_json(team));
}

json team_json(const TeamSpec& team) {
  json j = {{"name", team.name},
            {"origin", team.origin},
            {"extends", team.extends},
            {"config_hash", team_config_hash(team)}};
  if (!team.plugin.empty()) {
    j["plugin"] = team.plugin;
    j["plugin_digest"] = team.plugin_digest;
  }
  return j;
}

json teams_json(const TeamSpec& home, const TeamSpec& away) {
  return {{"home", team_json(home)}, {"away", team_json(away)}};
}

json without_plugin_digests(json teams) {
  if (teams.is_object()) {
    teams.erase("plugin_digest");
    for (auto& [key, value] : teams.items()) value = without_plugin_digests(std::move(value));
  } else if (teams.is_array()) {
    for (auto& value : teams) value = without_plugin_digests(std::move(value));
  }
  return teams;
}

namespace {

void collect_plugin_digests(const json& j, json& digests) {
  if (j.is_object()) {
    if (j.contains("plugin_digest") && j.contains("name") && j["name"].is_string())
      digests[j["name"].get<std::string>()] = j["plugin_digest"];
    for (const auto& [key, value] : j.items()) collect_plugin_digests(value, digests);
  } else if (j.is_array()) {
    for (const auto& value : j) collect_plugin_digests(value, digests);
  }
}

}  // namespace

json plugin_digests(const json& teams) {
  json digests = json::object();
  collect_plugin_digests(teams, digests);
  return digests;
}

namespace {

// The world's keys: the agents.* of the teams are in their resolutions; the base's are what they
// were laid over.
json world_json(const Config& config) {
  json world = config.result_json();
  for (const char* key : {"agents", "home", "away"}) world.erase(key);
  return world;
}

}  // namespace

json run_configuration_json(const Config& config, const TeamSpec& home, const TeamSpec& away) {
  return {{"world", world_json(config)},
          {"home", team_agents_json(home)},
          {"away", team_agents_json(away)}};
}

std::string run_config_hash(const Config& config, const TeamSpec& home, const TeamSpec& away) {
  return config_hash_of(run_configuration_json(config, home, away));
}

std::string run_config_hash(const Config& config, const std::vector<TeamSpec>& teams) {
  json resolved = json::array();
  for (const auto& t : teams) resolved.push_back(team_agents_json(t));
  return config_hash_of({{"world", world_json(config)}, {"teams", resolved}});
}

}  // namespace mslsim
