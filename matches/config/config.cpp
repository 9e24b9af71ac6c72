#include "matches/config/config.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "matches/config/guarded_json.h"
#include "matches/config/config_fragments.h"

namespace mslsim {
namespace {

using nlohmann::json;

std::string type_name(ConfigType t) {
  switch (t) {
    case ConfigType::Number: return "a number";
    case ConfigType::Integer: return "an integer";
    case ConfigType::Bool: return "true or false";
    case ConfigType::String: return "a string";
  }
  return "?";
}

std::string describe(const json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

ConfigKey parse_spec(const std::string& key, const json& spec, const std::string& fragment) {
  auto fail = [&](const std::string& what) {
    throw std::logic_error("config schema " + fragment + ": key '" + key + "': " + what);
  };
  if (!spec.is_object()) fail("description must be an object");
  static const std::vector<std::string> allowed = {
      "default",       "type",    "unit",   "min", "max",          "min_exclusive",
      "max_exclusive", "choices", "source", "doc", "display_only", "default_from"};
  for (const auto& [field, _] : spec.items())
    if (std::find(allowed.begin(), allowed.end(), field) == allowed.end())
      fail("unknown field '" + field + "'");
  if (!spec.contains("default")) fail("missing default");
  if (!spec.contains("source") || !spec.contains("doc")) fail("missing source or doc");
  ConfigKey k;
  k.key = key;
  k.fragment = fragment;
  k.default_value = spec.at("default");
  const json& d = k.default_value;
  std::string declared = spec.value("type", "");
  if (declared == "integer")
    k.type = ConfigType::Integer;
  else if (!declared.empty())
    fail("unknown type '" + declared + "'");
  else if (d.is_boolean())
    k.type = ConfigType::Bool;
  else if (d.is_string())
    k.type = ConfigType::String;
  else if (d.is_number())
    k.type = ConfigType::Number;
  else
    fail("default must be a number, bool or string");
  if ((k.type == ConfigType::Number || k.type == ConfigType::Integer) && !spec.contains("unit"))
    fail("numbers need a unit (use \"1\" for dimensionless)");
  k.unit = spec.value("unit", "");
  k.source = spec.at("source").get<std::string>();
  k.doc = spec.at("doc").get<std::string>();
  if (spec.contains("min")) k.min = spec.at("min").get<double>();
  if (spec.contains("max")) k.max = spec.at("max").get<double>();
  k.min_exclusive = spec.value("min_exclusive", false);
  k.max_exclusive = spec.value("max_exclusive", false);
  if (spec.contains("choices")) k.choices = spec.at("choices").get<std::vector<std::string>>();
  if (spec.contains("display_only") && !spec.at("display_only").is_boolean())
    fail("display_only must be true or false");
  k.display_only = spec.value("display_only", false);
  if (spec.contains("default_from")) k.default_from = spec.at("default_from").get<std::string>();
  return k;
}

// Validate `v` for `k`; returns the normalised value or an error text (empty when fine).
std::string check_value(const ConfigKey& k, json& v) {
  switch (k.type) {
    case ConfigType::Bool:
      if (!v.is_boolean()) return "expected true or false, got " + describe(v);
      return {};
    case ConfigType::String:
      if (!v.is_string()) return "expected a string, got " + describe(v);
      if (!k.choices.empty() &&
          std::find(k.choices.begin(), k.choices.end(), v.get<std::string>()) == k.choices.end()) {
        std::string list;
        for (const auto& c : k.choices) list += (list.empty() ? "" : ", ") + c;
        return "expected one of " + list + ", got " + describe(v);
      }
      return {};
    case ConfigType::Number:
    case ConfigType::Integer: break;
  }
  if (!v.is_number()) return "expected " + type_name(k.type) + ", got " + describe(v);
  const double x = v.get<double>();
  if (!std::isfinite(x)) return "NaN and infinity are not allowed";
  if (k.type == ConfigType::Integer) {
    if (std::floor(x) != x || std::fabs(x) > 2e9) return "expected an integer, got " + describe(v);
    v = static_cast<std::int64_t>(x);
  } else {
    v = x;  // store every Number as a double, so dumps and hashes do not depend on spelling
  }
  std::ostringstream range;
  if (k.min && (x < *k.min || (k.min_exclusive && x == *k.min)))
    range << "must be " << (k.min_exclusive ? "> " : ">= ") << *k.min;
  else if (k.max && (x > *k.max || (k.max_exclusive && x == *k.max)))
    range << "must be " << (k.max_exclusive ? "< " : "<= ") << *k.max;
  if (!range.str().empty())
    return range.str() + (k.unit.empty() || k.unit == "1" ? "" : " " + k.unit) + ", got " +
           describe(v);
  return {};
}

std::vector<ConfigKey> load_schema() {
  std::vector<ConfigKey> keys;
  for (const auto& fragment : config_fragments()) {
    json doc;
    try {
      doc = read_guarded_json(fragment.text, "config schema " + std::string(fragment.name),
                              {.comments = true});
    } catch (const InputError& e) {
      throw std::logic_error("config schema " + std::string(fragment.name) + ": " + e.what());
    }
    for (const auto& [key, spec] : doc.items()) {
      if (key == "rules") continue;  // relations between keys (config_rules.h)
      keys.push_back(parse_spec(key, spec, std::string(fragment.name)));
      json v = keys.back().default_value;
      if (std::string err = check_value(keys.back(), v); !err.empty())
        throw std::logic_error("config schema " + std::string(fragment.name) + ": default of '" +
                               key + "': " + err);
      keys.back().default_value = v;
    }
  }
  std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.key < b.key; });
  for (std::size_t i = 1; i < keys.size(); ++i) {
    if (keys[i].key == keys[i - 1].key)
      throw std::logic_error("config schema: key '" + keys[i].key + "' declared in " +
                             keys[i - 1].fragment + " and " + keys[i].fragment);
    // A key may not also be a prefix of another ("a.b" and "a.b.c").
    if (keys[i].key.starts_with(keys[i - 1].key + "."))
      throw std::logic_error("config schema: key '" + keys[i - 1].key + "' is also a section");
  }
  // A key that follows another: the other exists, is of its type, follows nobody itself, and has
  // the same default (so that the defaults are the same whichever is read).
  for (const ConfigKey& k : keys) {
    if (k.default_from.empty()) continue;
    const auto from =
        std::lower_bound(keys.begin(), keys.end(), k.default_from,
                         [](const ConfigKey& a, const std::string& s) { return a.key < s; });
    if (from == keys.end() || from->key != k.default_from)
      throw std::logic_error("config schema: key '" + k.key + "' follows the unknown key '" +
                             k.default_from + "'");
    if (from->type != k.type || !from->default_from.empty() ||
        from->default_value != k.default_value)
      throw std::logic_error("config schema: key '" + k.key +
                             "' must have the type and default of '" + k.default_from +
                             "', which follows no other key");
  }
  return keys;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

bool is_section(std::string_view prefix) {
  const auto& keys = Config::schema();
  const std::string p = std::string(prefix) + ".";
  auto it = std::lower_bound(keys.begin(), keys.end(), p,
                             [](const ConfigKey& k, const std::string& s) { return k.key < s; });
  return it != keys.end() && it->key.starts_with(p);
}

std::string unknown_key_message(std::string_view key) {
  std::string msg = "unknown configuration key '" + std::string(key) + "'";
  // One team's key ("home.agents.K") is suggested under its team.
  std::string_view scope;
  if (key.starts_with("home.") || key.starts_with("away.")) scope = key.substr(0, 5);
  const auto near = closest_config_key(key.substr(scope.size()));
  if (!near) return msg;
  if (Config::find_key(*near)) return msg + " (did you mean '" + std::string(scope) + *near + "'?)";
  // A section: name a few of its keys.
  std::string keys;
  int shown = 0;
  for (const auto& k : Config::schema())
    if (k.key.starts_with(*near + ".") && shown++ < 4)
      keys += (keys.empty() ? "" : ", ") + k.key.substr(near->size() + 1);
  return msg + " (did you mean a key of '" + std::string(scope) + *near + "': " + keys +
         (shown > 4 ? ", ...?)" : "?)");
}

// 1-based line of the byte offset `pos` in `text`.
std::size_t line_of(std::string_view text, std::size_t pos) {
  pos = std::min(pos, text.size());
  return 1 + static_cast<std::size_t>(
                 std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

// Where the nested key path appears in the raw JSON text: each component is searched as a
// quoted object key after the previous one. Good enough to point a person at the line.
std::size_t line_of_key(std::string_view text, const std::vector<std::string>& path) {
  std::size_t pos = 0;
  for (const auto& part : path) {
    const std::string quoted = "\"" + part + "\"";
    std::size_t found = pos;
    while (true) {
      found = text.find(quoted, found);
      if (found == std::string_view::npos) return line_of(text, pos);
      std::size_t after = found + quoted.size();
      while (after < text.size() && std::isspace(static_cast<unsigned char>(text[after]))) ++after;
      if (after < text.size() && text[after] == ':') break;
      found += quoted.size();
    }
    pos = found;
  }
  return line_of(text, pos);
}

std::vector<std::string> split_dots(std::string_view key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.emplace_back(key.substr(start, dot - start));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return parts;
}

}  // namespace

const std::vector<ConfigKey>& Config::schema() {
  static const std::vector<ConfigKey> keys = load_schema();
  return keys;
}

const ConfigKey* Config::find_key(std::string_view key) {
  const auto& keys = schema();
  auto it = std::lower_bound(keys.begin(), keys.end(), key,
                             [](const ConfigKey& k, std::string_view s) { return k.key < s; });
  return (it != keys.end() && it->key == key) ? &*it : nullptr;
}

// The suggestion may be a section (a key's dotted prefix, "agents.skill_selector.weights"):
// unknown_key_message then names a few of its keys.
std::optional<std::string> closest_config_key(std::string_view key) {
  // Whole dotted keys and their sections ("agents.skill_selector.weights") are ranked by edit
  // distance; a tie goes to the one under the typed key's own parent, then to the right leaf
  // under another section ("ball.e_n" for "impact.e_n"), then by name.
  const auto parent_of = [](std::string_view k) {
    const auto dot = k.rfind('.');
    return dot == std::string_view::npos ? std::string_view() : k.substr(0, dot);
  };
  const auto leaf_of = [](std::string_view k) {
    const auto dot = k.rfind('.');
    return dot == std::string_view::npos ? k : k.substr(dot + 1);
  };
  const std::size_t limit = std::max<std::size_t>(2, key.size() / 4);
  std::set<std::string> candidates;
  for (const auto& k : Config::schema())
    for (std::string_view c = k.key; !c.empty(); c = parent_of(c)) candidates.emplace(c);
  struct Rank {
    std::size_t distance, whole;  // with the right-leaf shortcut; of the whole dotted key
    bool other_parent, other_leaf;
    std::string name;
    auto operator<=>(const Rank&) const = default;
  };
  std::optional<Rank> best;
  for (const std::string& c : candidates) {
    const std::size_t whole = edit_distance(key, c);
    const bool same_leaf = leaf_of(c) == leaf_of(key);
    // The right leaf under the wrong section: a key's, not a section's.
    const std::size_t d =
        same_leaf && Config::find_key(c) ? std::min<std::size_t>(whole, 2) : whole;
    if (d > limit) continue;
    const Rank r{d, whole, parent_of(c) != parent_of(key), !same_leaf, c};
    if (!best || r < *best) best = r;
  }
  if (!best) return std::nullopt;
  return best->name;
}

Config Config::defaults() {
  Config c;
  for (const auto& k : schema()) c.values_.emplace(k.key, k.default_value);
  return c;
}

std::string_view to_string(TeamScope scope) { return scope == TeamScope::Home ? "home" : "away"; }

std::string ScopedKey::spelled() const {
  return scope ? std::string(to_string(*scope)) + "." + key : key;
}

ScopedKey parse_scoped_key(std::string_view key, std::string_view origin) {
  const std::string where = origin.empty() ? "" : " (" + std::string(origin) + ")";
  const std::size_t dot = key.find('.');
  const std::string_view head = key.substr(0, dot);
  const std::string_view rest =
      dot == std::string_view::npos ? std::string_view() : key.substr(dot + 1);
  std::optional<TeamScope> scope;
  if (head == "home")
    scope = TeamScope::Home;
  else if (head == "away")
    scope = TeamScope::Away;
  if (!scope) {
    if (Config::find_key(key)) return {std::nullopt, std::string(key)};
    // "hme.agents.K": a misspelt team rather than an unknown section.
    if (!rest.empty() && !is_section(head) && rest.starts_with("agents."))
      throw InputError("configuration key '" + std::string(key) + "'" + where + ": unknown team '" +
                       std::string(head) +
                       "' (one team's key is home.agents.KEY or away.agents.KEY)");
    throw InputError(unknown_key_message(key) + where);
  }
  if (!rest.starts_with("agents."))
    throw InputError("configuration key '" + std::string(key) + "'" + where +
                     ": only agents.* keys belong to one team (expected " + std::string(head) +
                     ".agents.KEY)");
  if (!Config::find_key(rest)) throw InputError(unknown_key_message(key) + where);
  return {scope, std::string(rest)};
}

namespace {
// The value as the schema stores it; throws on a bad value. `spelled`: the key as given.
json checked(const ConfigKey& k, std::string_view spelled, const json& value,
             std::string_view origin) {
  const std::string where = origin.empty() ? "" : " (" + std::string(origin) + ")";
  json v = value;
  if (std::string err = check_value(k, v); !err.empty())
    throw InputError("configuration key '" + std::string(spelled) + "'" + where + ": " + err);
  return v;
}
}  // namespace

void Config::set_value(std::string_view key, const json& value, std::string_view origin) {
  const ScopedKey sk = parse_scoped_key(key, origin);
  const ConfigKey& k = *find_key(sk.key);
  json v = checked(k, key, value, origin);
  if (sk.scope) {
    team_values_[static_cast<std::size_t>(*sk.scope)].insert_or_assign(sk.key, std::move(v));
    return;
  }
  // The keys that follow this one and were not set themselves take its value (checked against
  // their own range first, so that a bad value changes nothing).
  std::vector<std::pair<std::string, json>> followers;
  for (const ConfigKey& f : schema())
    if (f.default_from == k.key && !explicit_.contains(f.key))
      followers.emplace_back(
          f.key, checked(f, f.key, v, std::string(origin) + ", followed from '" + k.key + "'"));
  values_.insert_or_assign(k.key, std::move(v));
  explicit_.insert(k.key);
  for (auto& [f, fv] : followers) values_.insert_or_assign(f, std::move(fv));
}

void Config::validate(std::string_view key, const json& value, std::string_view origin) {
  checked(*find_key(parse_scoped_key(key, origin).key), key, value, origin);
}

void Config::drop_team_values() {
  for (auto& values : team_values_) values.clear();
}

void Config::merge_json(const json& doc, std::string_view origin, std::string_view prefix) {
  // Walk nested objects; a leaf is any non-object value. Dotted keys inside a level are allowed.
  // `scope` spells one team's values (the schema paths are walked, the keys set with it).
  struct Walker {
    Config& config;
    std::string_view origin;
    std::string scope;  // "" or "home." / "away."
    void walk(const json& node, const std::string& path) {
      if (!node.is_object()) {
        if (path.empty()) throw InputError(std::string(origin) + ": expected a JSON object");
        if (is_section(path) && !find_key(path))
          throw InputError("configuration section '" + scope + path + "' (" + std::string(origin) +
                           "): expected an object of keys, got " + describe(node));
        config.set_value(scope + path, node, origin);
        return;
      }
      if (!path.empty() && find_key(path))
        throw InputError("configuration key '" + scope + path + "' (" + std::string(origin) +
                         "): expected " + type_name(find_key(path)->type) + ", got an object");
      if (!path.empty() && !is_section(path))
        throw InputError(unknown_key_message(scope + path) + " (" + std::string(origin) + ")");
      for (const auto& [k, v] : node.items()) walk(v, path.empty() ? k : path + "." + k);
    }
  };
  if (!prefix.empty() || !doc.is_object()) {
    Walker{*this, origin, ""}.walk(doc, std::string(prefix));
    return;
  }
  json world = json::object();
  for (const auto& [k, v] : doc.items()) {
    if (k != "home" && k != "away") {
      world[k] = v;
      continue;
    }
    // One team's values: {"agents": {..}} only.
    if (!v.is_object() || v.size() != 1 || !v.contains("agents"))
      throw InputError("configuration section '" + k + "' (" + std::string(origin) +
                       "): one team's values, expected {\"agents\": {..}}");
    Walker{*this, origin, k + "."}.walk(v["agents"], "agents");
  }
  Walker{*this, origin, ""}.walk(world, "");
}

void Config::merge_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("config file '" + path + "': cannot be read");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const json doc = read_guarded_json(text, "config file '" + path + "'", {.comments = true});
  if (!doc.is_object()) throw InputError("config file '" + path + "': expected a JSON object");
  Config trial = *this;  // all or nothing: a bad file changes no value
  try {
    trial.merge_json(doc, "file '" + path + "'");
  } catch (const InputError& e) {
    // Point at the line of the offending key: find the quoted key path named in the message.
    std::string msg = e.what();
    const auto q1 = msg.find('\'');
    const auto q2 = q1 == std::string::npos ? q1 : msg.find('\'', q1 + 1);
    if (q2 != std::string::npos) {
      const std::string key = msg.substr(q1 + 1, q2 - q1 - 1);
      const std::string tag = "(file '" + path + "')";
      if (auto t = msg.find(tag); t != std::string::npos)
        msg.replace(
            t, tag.size(),
            "in file '" + path + "' line " + std::to_string(line_of_key(text, split_dots(key))));
    }
    throw InputError(msg);
  }
  *this = std::move(trial);
}

json Config::parse_value(std::string_view key, std::string_view text, std::string_view origin) {
  const ConfigKey* k = find_key(parse_scoped_key(key, origin).key);
  const std::string named = std::string(origin) + " " + std::string(key);
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "nan" || lower == "-nan" || lower == "inf" || lower == "-inf" ||
      lower == "infinity" || lower == "-infinity")
    throw InputError(named + ": NaN and infinity are not allowed");
  json value;
  if (k->type == ConfigType::String && (text.empty() || text.front() != '"')) {
    value = std::string(text);
  } else {
    try {
      value = read_guarded_json(text, named);
    } catch (const InputError&) {
      // A bare word: let the type check say what was expected; anything else is refused as read.
      if (text.empty() || !std::isalpha(static_cast<unsigned char>(text.front()))) throw;
      value = std::string(text);
    }
  }
  return checked(*k, key, value, origin);
}

void Config::set(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw InputError("--set '" + std::string(assignment) + "': expected dotted.key=value");
  const std::string_view key = assignment.substr(0, eq);
  set_value(key, parse_value(key, assignment.substr(eq + 1), "--set"), "--set");
}

const json& Config::value(std::string_view key) const {
  auto it = values_.find(key);
  if (it == values_.end())
    throw std::logic_error("configuration key '" + std::string(key) + "' is not in the schema");
  return it->second;
}

double Config::number(std::string_view key) const {
  const json& v = value(key);
  if (!v.is_number())
    throw std::logic_error("configuration key '" + std::string(key) + "' is not a number");
  return v.get<double>();
}

int Config::integer(std::string_view key) const {
  const json& v = value(key);
  if (!v.is_number_integer())
    throw std::logic_error("configuration key '" + std::string(key) + "' is not an integer");
  return v.get<int>();
}

bool Config::flag(std::string_view key) const {
  const json& v = value(key);
  if (!v.is_boolean())
    throw std::logic_error("configuration key '" + std::string(key) + "' is not a bool");
  return v.get<bool>();
}

const std::string& Config::text(std::string_view key) const {
  const json& v = value(key);
  if (!v.is_string())
    throw std::logic_error("configuration key '" + std::string(key) + "' is not a string");
  return v.get_ref<const std::string&>();
}

namespace {
json nested(const std::map<std::string, json, std::less<>>& values, bool with_display_only) {
  json out = json::object();
  for (const auto& [key, v] : values) {
    if (!with_display_only) {
      const ConfigKey* k = Config::find_key(key);
      if (k && k->display_only) continue;
    }
    json* node = &out;
    const auto parts = split_dots(key);
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) node = &(*node)[parts[i]];
    (*node)[parts.back()] = v;
  }
  return out;
}
}  // namespace

json Config::to_json() const {
  json out = nested(values_, true);
  for (TeamScope scope : {TeamScope::Home, TeamScope::Away})
    if (!team_values(scope).empty())
      out[std::string(to_string(scope))] = nested(team_values(scope), true);
  return out;
}

json Config::result_json() const {
  json out = nested(values_, false);
  for (TeamScope scope : {TeamScope::Home, TeamScope::Away})
    if (!team_values(scope).empty())
      out[std::string(to_string(scope))] = nested(team_values(scope), false);
  return out;
}

std::string config_hash_of(const json& value) {
  const std::string text = value.dump();
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  static const char* digits = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) out[static_cast<std::size_t>(i)] = digits[h & 0xf];
  return out;
}

std::string Config::hash() const { return config_hash_of(result_json()); }

}  // namespace mslsim
