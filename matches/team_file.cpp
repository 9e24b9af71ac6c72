#include "matches/team_file.h"

#include <fstream>
#include <sstream>

namespace mslsim {

using nlohmann::json;

namespace {

TeamSpec team_from_json(const std::string& text, const std::string& origin, const Config& base) {
  json doc;
  try {
    doc = json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    const std::size_t byte = e.byte == 0 ? 0 : e.byte - 1;
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(std::min(byte, text.size())), '\n');
    throw InputError(origin + " line " + std::to_string(line) + ": malformed JSON: " + e.what());
  }
  if (!doc.is_object()) throw InputError(origin + ": expected a JSON object");
  for (const auto& [key, _] : doc.items())
    if (key != "name" && key != "description" && key != "parameters")
      throw InputError(origin + ": unknown field '" + key + "' (expected name, description, parameters)");
  if (!doc.contains("name") || !doc["name"].is_string() || doc["name"].get<std::string>().empty())
    throw InputError(origin + ": \"name\" must be a non-empty string");
  TeamSpec team{doc["name"].get<std::string>(), base};
  if (doc.contains("parameters")) {
    if (!doc["parameters"].is_object()) throw InputError(origin + ": \"parameters\" must be an object");
    team.config.merge_json(doc["parameters"], origin, "agents");
  }
  // What the user set explicitly (--config, --set, a sweep's --param) wins over the team file.
  for (const auto& key : base.explicit_keys()) team.config.set_value(key, base.value(key), "explicit setting");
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
  for (const auto& f : team_preset_files())
    if (std::string(f.name) == std::string(name_or_path) + ".json")
      return team_from_json(std::string(f.text), "team preset '" + std::string(name_or_path) + "'", base);
  std::ifstream in{std::string(name_or_path), std::ios::binary};
  if (!in) {
    std::string names;
    for (const auto& n : team_preset_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("team '" + std::string(name_or_path) + "': neither a preset (" + names +
                     ") nor a readable file");
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return team_from_json(buffer.str(), "team file '" + std::string(name_or_path) + "'", base);
}

}  // namespace mslsim
