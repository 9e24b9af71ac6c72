#include "matches/config/config_rules.h"

#include <charconv>
#include <stdexcept>

#include "matches/config/config_fragments.h"

namespace mslsim {
namespace {

using nlohmann::json;

std::string shortest(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

void check_numeric(const std::string& key, const std::string& fragment) {
  const ConfigKey* k = Config::find_key(key);
  if (!k)
    throw std::logic_error("config schema " + fragment + ": rule names the unknown key '" + key +
                           "'");
  if (k->type != ConfigType::Number && k->type != ConfigType::Integer)
    throw std::logic_error("config schema " + fragment + ": rule names the non-numeric key '" +
                           key + "'");
}

std::vector<ConfigRule> load_rules() {
  std::vector<ConfigRule> rules;
  for (const auto& fragment : config_fragments()) {
    const json doc = json::parse(fragment.text, nullptr, true, true);
    if (!doc.contains("rules")) continue;
    const std::string name(fragment.name);
    if (!doc["rules"].is_array())
      throw std::logic_error("config schema " + name + ": \"rules\" must be an array");
    for (const json& r : doc["rules"]) {
      if (!r.is_object() || !r.contains("key") || !r.contains("source") ||
          r.contains("at_most") == r.contains("at_least"))
        throw std::logic_error(
            "config schema " + name +
            ": a rule is {\"key\", \"at_most\" or \"at_least\", \"source\"}: " + r.dump());
      ConfigRule rule;
      rule.key = r["key"].get<std::string>();
      rule.at_most = r.contains("at_most");
      rule.bound = r[rule.at_most ? "at_most" : "at_least"].get<std::string>();
      rule.source = r["source"].get<std::string>();
      rule.fragment = name;
      check_numeric(rule.key, name);
      check_numeric(rule.bound, name);
      rules.push_back(std::move(rule));
    }
  }
  return rules;
}

bool is_team_key(std::string_view key) { return key.starts_with("agents."); }

}  // namespace

bool ConfigRule::world_only() const { return !is_team_key(key) && !is_team_key(bound); }

const std::vector<ConfigRule>& config_rules() {
  static const std::vector<ConfigRule> rules = load_rules();
  return rules;
}

std::string broken_config_rule(const Config& config, bool world_only) {
  for (const ConfigRule& r : config_rules()) {
    if (world_only && !r.world_only()) continue;
    const double a = config.number(r.key), b = config.number(r.bound);
    if (r.at_most ? a <= b : a >= b) continue;
    const auto unit = [](const std::string& key) {
      const ConfigKey& k = *Config::find_key(key);
      return k.unit.empty() || k.unit == "1" ? std::string() : " " + k.unit;
    };
    return "configuration key '" + r.key + "' = " + shortest(a) + unit(r.key) +
           (r.at_most ? " must not exceed '" : " must be at least '") + r.bound +
           "' = " + shortest(b) + unit(r.bound) + " (" + r.source + ")";
  }
  return {};
}

void check_config_rules(const Config& config, std::string_view origin, bool world_only) {
  if (std::string broken = broken_config_rule(config, world_only); !broken.empty())
    throw InputError(origin.empty() ? broken : std::string(origin) + ": " + broken);
}

}  // namespace mslsim
