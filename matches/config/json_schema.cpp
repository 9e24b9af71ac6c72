#include "matches/config/json_schema.h"

#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <vector>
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

// The type names a schema's "type" may list, as bits of a mask.
enum TypeBit : unsigned {
  kObject = 1,
  kArray = 2,
  kString = 4,
  kBoolean = 8,
  kNull = 16,
  kInteger = 32,
  kNumber = 64
};

unsigned type_bit(const std::string& name) {
  static const std::map<std::string, unsigned, std::less<>> bits = {
      {"object", kObject}, {"array", kArray},     {"string", kString}, {"boolean", kBoolean},
      {"null", kNull},     {"integer", kInteger}, {"number", kNumber}};
  const auto it = bits.find(name);
  if (it == bits.end()) throw std::logic_error("json schema: unknown type '" + name + "'");
  return it->second;
}

bool has_type(const json& v, unsigned mask) {
  if ((mask & kNumber) && v.is_number()) return true;
  if ((mask & kInteger) &&
      (v.is_number_integer() ||
       (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>())))
    return true;
  switch (v.type()) {
    case json::value_t::object: return mask & kObject;
    case json::value_t::array: return mask & kArray;
    case json::value_t::string: return mask & kString;
    case json::value_t::boolean: return mask & kBoolean;
    case json::value_t::null: return mask & kNull;
    default: return false;
  }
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

}  // namespace

// Nodes live in a deque (stable addresses); a definition is compiled once, its node made before
// its body so that a definition may refer to itself.
struct JsonSchema::Impl {
  // One schema object with its keywords looked up once and its "$ref"s resolved to nodes.
  struct Node {
    unsigned types = 0;      // 0: any type
    std::string type_names;  // "integer or null", for the message
    const json* enumeration = nullptr;
    const json* minimum = nullptr;
    const json* maximum = nullptr;
    const json* min_items = nullptr;
    const json* max_items = nullptr;
    std::vector<std::string> required;
    std::map<std::string, const Node*, std::less<>> properties;
    enum class Extra { any, forbidden, schema } extra = Extra::any;
    const Node* extra_node = nullptr;
    const Node* items = nullptr;
  };

  explicit Impl(const json& schema) : root(schema) {
    if (root.is_object() && root.contains("definitions"))
      for (const auto& [name, body] : root["definitions"].items()) definition(name, body);
    top = compile(root);
  }

  const Node* definition(const std::string& name, const json& body) {
    if (const auto it = definitions.find(name); it != definitions.end()) return it->second;
    Node* n = &nodes.emplace_back();
    definitions.emplace(name, n);
    fill(*n, body);
    return n;
  }

  const Node* compile(const json& s) {
    if (s.is_object() && s.contains("$ref")) {
      const std::string ref = s["$ref"].get<std::string>();
      const std::string prefix = "#/definitions/";
      const std::string name = ref.rfind(prefix, 0) == 0 ? ref.substr(prefix.size()) : "";
      if (name.empty() || !root.contains("definitions") || !root["definitions"].contains(name))
        throw std::logic_error("json schema: unresolved $ref '" + ref + "'");
      return definition(name, root["definitions"][name]);
    }
    Node* n = &nodes.emplace_back();
    fill(*n, s);
    return n;
  }

  void fill(Node& n, const json& s) {
    if (!s.is_object()) return;  // anything goes
    if (const auto t = s.find("type"); t != s.end())
      for (const auto& name : t->is_array() ? *t : json::array({*t})) {
        n.types |= type_bit(name.get<std::string>());
        n.type_names += (n.type_names.empty() ? "" : " or ") + name.get<std::string>();
      }
    auto keyword = [&](const char* k) {
      const auto it = s.find(k);
      return it == s.end() ? nullptr : &*it;
    };
    n.enumeration = keyword("enum");
    n.minimum = keyword("minimum");
    n.maximum = keyword("maximum");
    n.min_items = keyword("minItems");
    n.max_items = keyword("maxItems");
    if (const json* r = keyword("required"))
      for (const auto& key : *r) n.required.push_back(key.get<std::string>());
    if (const json* props = keyword("properties"))
      for (const auto& [key, value] : props->items()) n.properties.emplace(key, compile(value));
    if (const json* extra = keyword("additionalProperties")) {
      if (extra->is_boolean()) {
        n.extra = extra->get<bool>() ? Node::Extra::any : Node::Extra::forbidden;
      } else {
        n.extra = Node::Extra::schema;
        n.extra_node = compile(*extra);
      }
    }
    if (const json* items = keyword("items")) n.items = compile(*items);
  }

  std::optional<std::string> check(const json& v, const Node& n, const std::string& path) const {
    auto fail = [&](const std::string& what) {
      return (path.empty() ? std::string("(top level)") : path) + ": " + what;
    };
    if (n.types && !has_type(v, n.types))
      return fail("expected " + n.type_names + ", got " + type_of(v) + " " + shown(v));
    if (n.enumeration) {
      bool ok = false;
      for (const auto& allowed : *n.enumeration) ok = ok || allowed == v;
      if (!ok) return fail("expected one of " + shown(*n.enumeration) + ", got " + shown(v));
    }
    if (v.is_number()) {
      if (n.minimum && v.get<double>() < n.minimum->get<double>())
        return fail("must be >= " + n.minimum->dump() + ", got " + shown(v));
      if (n.maximum && v.get<double>() > n.maximum->get<double>())
        return fail("must be <= " + n.maximum->dump() + ", got " + shown(v));
    }
    if (v.is_object()) {
      for (const auto& key : n.required)
        if (!v.contains(key)) return fail("missing required key \"" + key + "\"");
      for (const auto& [key, value] : v.items()) {
        if (const auto p = n.properties.find(key); p != n.properties.end()) {
          if (auto bad = check(value, *p->second, member(path, key))) return bad;
        } else if (n.extra == Node::Extra::forbidden) {
          return fail("unknown key \"" + key + "\"");
        } else if (n.extra == Node::Extra::schema) {
          if (auto bad = check(value, *n.extra_node, member(path, key))) return bad;
        }
      }
    }
    if (v.is_array()) {
      if (n.min_items && v.size() < n.min_items->get<std::size_t>())
        return fail("expected at least " + n.min_items->dump() + " items, got " +
                    std::to_string(v.size()));
      if (n.max_items && v.size() > n.max_items->get<std::size_t>())
        return fail("expected at most " + n.max_items->dump() + " items, got " +
                    std::to_string(v.size()));
      if (n.items)
        for (std::size_t i = 0; i < v.size(); ++i)
          if (auto bad = check(v[i], *n.items, path + "[" + std::to_string(i) + "]")) return bad;
    }
    return std::nullopt;
  }

  const json& root;
  std::deque<Node> nodes;
  std::map<std::string, const Node*, std::less<>> definitions;
  const Node* top = nullptr;
};

JsonSchema::JsonSchema(const json& schema) : impl_(std::make_unique<Impl>(schema)) {}
JsonSchema::~JsonSchema() = default;

std::optional<std::string> JsonSchema::violation(const json& value) const {
  return impl_->check(value, *impl_->top, "");
}

std::optional<std::string> JsonSchema::violation(const json& value,
                                                 std::string_view definition) const {
  const auto it = impl_->definitions.find(definition);
  if (it == impl_->definitions.end())
    throw std::out_of_range("json schema: no definition '" + std::string(definition) + "'");
  return impl_->check(value, *it->second, "");
}

bool JsonSchema::has_definition(std::string_view definition) const {
  return impl_->definitions.contains(definition);
}

std::optional<std::string> schema_violation(const json& value, const json& schema) {
  return JsonSchema(schema).violation(value);
}

const JsonSchema& embedded_json_schema(std::string_view name) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<JsonSchema>, std::less<>> compiled;
  const std::lock_guard lock(mutex);
  auto it = compiled.find(name);
  if (it == compiled.end())
    it = compiled.emplace(name, std::make_unique<JsonSchema>(embedded_schema(name))).first;
  return *it->second;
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
