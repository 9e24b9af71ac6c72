#include "matches/config/json_schema.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "matches/config/config_fragments.h"
#include "matches/config/guarded_json.h"

namespace mslsim {

std::span<const ConfigFragment> result_schema_files();  // generated from docs/schemas/*.json

namespace {

using nlohmann::json;

std::string type_of(const json& v) {
  switch (v.type()) {
    case json::value_t::object: return "object";
    case json::value_t::array: return "array";
    case json::value_t::string: return "string";
    case json::value_t::boolean: return "boolean";
    case json::value_t::null: return "null";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "integer";
    default: return "number";
  }
}

bool has_type(const json& v, const std::string& name) {
  if (name == "number") return v.is_number();
  if (name == "integer")
    return v.is_number_integer() ||
           (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>());
  return type_of(v) == name;
}

// A short text of a value for a message: its JSON, cut when long.
std::string shown(const json& v) {
  std::string text = v.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

std::string member(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

class Validator {
 public:
  explicit Validator(const json& root) : root_(root) {}

  std::optional<std::string> check(const json& v, const json& schema,
                                   const std::string& path) const {
    const json& s = resolve(schema);
    if (!s.is_object()) return std::nullopt;
    auto fail = [&](const std::string& what) {
      return (path.empty() ? std::string("(top level)") : path) + ": " + what;
    };
    if (const auto t = s.find("type"); t != s.end()) {
      bool ok = false;
      std::string names;
      for (const auto& name : t->is_array() ? *t : json::array({*t})) {
        ok = ok || has_type(v, name.get<std::string>());
        names += (names.empty() ? "" : " or ") + name.get<std::string>();
      }
      if (!ok) return fail("expected " + names + ", got " + type_of(v) + " " + shown(v));
    }
    if (const auto e = s.find("enum"); e != s.end()) {
      bool ok = false;
      for (const auto& allowed : *e) ok = ok || allowed == v;
      if (!ok) return fail("expected one of " + shown(*e) + ", got " + shown(v));
    }
    if (v.is_number()) {
      if (const auto m = s.find("minimum"); m != s.end() && v.get<double>() < m->get<double>())
        return fail("must be >= " + m->dump() + ", got " + shown(v));
      if (const auto m = s.find("maximum"); m != s.end() && v.get<double>() > m->get<double>())
        return fail("must be <= " + m->dump() + ", got " + shown(v));
    }
    if (v.is_object()) {
      if (const auto r = s.find("required"); r != s.end())
        for (const auto& key : *r)
          if (!v.contains(key.get<std::string>()))
            return fail("missing required key \"" + key.get<std::string>() + "\"");
      const auto props = s.find("properties");
      const auto extra = s.find("additionalProperties");
      for (const auto& [key, value] : v.items()) {
        if (props != s.end() && props->contains(key)) {
          if (auto bad = check(value, (*props)[key], member(path, key))) return bad;
        } else if (extra != s.end()) {
          if (extra->is_boolean() && !extra->get<bool>())
            return fail("unknown key \"" + key + "\"");
          if (auto bad = check(value, *extra, member(path, key))) return bad;
        }
      }
    }
    if (v.is_array())
      if (const auto items = s.find("items"); items != s.end())
        for (std::size_t i = 0; i < v.size(); ++i)
          if (auto bad = check(v[i], *items, path + "[" + std::to_string(i) + "]")) return bad;
    return std::nullopt;
  }

 private:
  // A {"$ref": "#/definitions/NAME"} replaced by that definition of the same document.
  const json& resolve(const json& schema) const {
    if (!schema.is_object() || !schema.contains("$ref")) return schema;
    const std::string ref = schema["$ref"].get<std::string>();
    const std::string prefix = "#/definitions/";
    if (ref.rfind(prefix, 0) != 0 || !root_.contains("definitions") ||
        !root_["definitions"].contains(ref.substr(prefix.size())))
      throw std::logic_error("json schema: unresolved $ref '" + ref + "'");
    return root_["definitions"][ref.substr(prefix.size())];
  }
  const json& root_;
};

}  // namespace

std::optional<std::string> schema_violation(const json& value, const json& schema) {
  return Validator(schema).check(value, schema, "");
}

const json& embedded_schema(std::string_view name) {
  static const std::map<std::string, json, std::less<>> schemas = [] {
    std::map<std::string, json, std::less<>> out;
    for (const auto& f : result_schema_files()) {
      std::string file(f.name);
      file = file.substr(0, file.size() - 5);  // "corners.json" -> "corners"
      out.emplace(file, read_guarded_json(f.text, "schema docs/schemas/" + std::string(f.name)));
    }
    return out;
  }();
  const auto it = schemas.find(name);
  if (it == schemas.end())
    throw std::out_of_range("no embedded schema '" + std::string(name) + "'");
  return it->second;
}

const json* schema_for_result(std::string_view schema) {
  static const std::map<std::string, std::string, std::less<>> names = {
      {"mslsim.corners/1", "corners"},
      {"mslsim.sweep/1", "sweep"},
      {"mslsim.tournament/1", "tournament"},
      {"mslsim.standings/1", "standings"},
      {"mslsim.corner_model/1", "corner_model"}};
  const auto it = names.find(schema);
  return it == names.end() ? nullptr : &embedded_schema(it->second);
}

}  // namespace mslsim
