// The configuration mechanism every part of mslsim uses (docs/design.md §5): one JSON document of
// named values with embedded defaults, each with its unit, range and source. Strict: unknown
// keys (with a did-you-mean), wrong types, out-of-range values, NaN and infinity are errors
// that name the file and line, or the key.
//
// The schema lives in matches/config/*.json (one fragment per part of the simulator), embedded
// at build time. A fragment maps a dotted key to its description:
//   "ball.bdf": {"default": -0.6, "unit": "m/s^2", "max": 0, "max_exclusive": true,
//                "source": "turf roll tests", "doc": "rolling deceleration of the truth"}
// Types come from the default (number, bool, string) or "type": "integer"; strings may list
// "choices". A key that cannot change a result (how often progress is printed) says
// "display_only": true: configuration hashes leave it out. "default_from": "other.key" makes a key
// follow another one's value unless it is set itself (an agents' rule distance reads the referee's
// by default); its "default" must equal the other key's. The resolved configuration is nested
// JSON: {"ball": {"bdf": -0.6}, ...}.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace mslsim {

// Bad usage, configuration or input: the command exits with code 2 and prints what().
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ConfigType : std::uint8_t { Number, Integer, Bool, String };

struct ConfigKey {
  std::string key;  // dotted, e.g. "impact.e_n"
  ConfigType type = ConfigType::Number;
  nlohmann::json default_value;
  std::optional<double> min, max;
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::vector<std::string> choices;  // allowed strings (String only); empty = any
  std::string unit, source, doc;
  std::string fragment;       // which schema fragment declares it
  bool display_only = false;  // cannot change a result: left out of hashes
  std::string default_from;   // a key whose value this one follows unless set itself ("" = none)
};

// One team's side (docs/design.md §5b): "home.agents.K" and "away.agents.K" set agents.K
// for that team only; "agents.K" sets it for both.
enum class TeamScope : std::uint8_t { Home, Away };
std::string_view to_string(TeamScope scope);  // "home", "away"

// A key as --set, a sweep's --param and a tournament's --vary take it: a schema key, or a
// scope and an agents.* schema key.
struct ScopedKey {
  std::optional<TeamScope> scope;  // none: a world key, or agents.* for both teams
  std::string key;                 // the schema key, e.g. "agents.push.poi_min_dist"
  std::string spelled() const;     // as given: "home.agents.push.poi_min_dist"
};
// InputError naming the key (and `origin`): a scope other than home or away ("hme.agents.K"),
// a one-team key outside agents.* ("home.ball.bdf"), an unknown key (with a did-you-mean).
ScopedKey parse_scoped_key(std::string_view key, std::string_view origin);

// FNV-1a 64 of a JSON value's compact dump, as 16 hex digits: the configuration hashes of results.
std::string config_hash_of(const nlohmann::json& value);

class Config {
 public:
  // Every key of the embedded schema, sorted by key.
  static const std::vector<ConfigKey>& schema();
  static const ConfigKey* find_key(std::string_view key);

  // The embedded defaults.
  static Config defaults();

  // Merge a nested JSON file over the current values. Errors name the file and line. At the
  // top, "home": {"agents": {..}} and "away": {..} are one team's values, as --set home.agents.K.
  void merge_file(const std::string& path);
  // Merge a nested JSON object (a team file's parameters, a test's overrides). `origin` names
  // where it came from in error messages; `prefix` restricts it below a key ("agents").
  void merge_json(const nlohmann::json& doc, std::string_view origin, std::string_view prefix = "");
  // One --set assignment "dotted.key=value"; the value is JSON (a bare word is a string). The
  // key may be scoped to one team ("home.agents.K=V").
  void set(std::string_view assignment);
  // Set one key (scoped or not) to a JSON value, validated. `origin` names the source in errors.
  void set_value(std::string_view key, const nlohmann::json& value, std::string_view origin);
  // What set_value checks, without a configuration to store into: throws the same InputError.
  static void validate(std::string_view key, const nlohmann::json& value, std::string_view origin);
  // A value given as text for `key` (scoped or not), as --set reads it, validated and stored
  // the way the schema stores it (an integer 10 for a number key is 10.0).
  static nlohmann::json parse_value(std::string_view key, std::string_view text,
                                    std::string_view origin);

  double number(std::string_view key) const;  // Number or Integer keys
  int integer(std::string_view key) const;
  bool flag(std::string_view key) const;
  const std::string& text(std::string_view key) const;
  const nlohmann::json& value(std::string_view key) const;

  // One team's own values (--set home.agents.K=V), by schema key. A team's resolved
  // configuration applies them last: over its team file and over the values for both teams.
  const std::map<std::string, nlohmann::json, std::less<>>& team_values(TeamScope scope) const {
    return team_values_[static_cast<std::size_t>(scope)];
  }
  // Forget both teams' own values (a team's configuration, once its side's are applied).
  void drop_team_values();

  // The resolved configuration as nested JSON (what `config dump` prints and logs carry); one
  // team's own values, if any, under "home": {"agents": ..} and "away".
  nlohmann::json to_json() const;
  // The same without the display-only keys: every value that can change a result.
  nlohmann::json result_json() const;
  // config_hash_of(result_json()): identifies what a configuration plays, whatever it displays.
  std::string hash() const;

  // Keys given a value since defaults() (by a file, --set or set_value), in order of key. Team
  // files apply below them: what a user sets explicitly wins over a team preset. A key that
  // follows another (default_from) and was not set itself is not explicit.
  const std::set<std::string, std::less<>>& explicit_keys() const { return explicit_; }

  // Two configurations are equal when every value is; how a value got there does not matter.
  friend bool operator==(const Config& a, const Config& b) {
    return a.values_ == b.values_ && a.team_values_ == b.team_values_;
  }

 private:
  std::map<std::string, nlohmann::json, std::less<>> values_;
  std::array<std::map<std::string, nlohmann::json, std::less<>>, 2> team_values_;
  std::set<std::string, std::less<>> explicit_;
};

// "Did you mean" suggestion for an unknown key: the closest schema key, if close enough.
std::optional<std::string> closest_config_key(std::string_view key);

}  // namespace mslsim
