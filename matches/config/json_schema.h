// A small JSON Schema validator for the subset mslsim's own schemas use (docs/schemas/*.json,
// docs/schemas.md): "type" (a name or a list of names: object, array, string, number, integer,
// boolean, null), "required", "properties", "additionalProperties" (false, or a schema for the
// other keys), "items", "minItems", "maxItems", "enum", "minimum", "maximum" and "$ref" to
// "#/definitions/NAME" of the same document. Anything else in a schema is ignored (as "title"
// and "description" are). Recursion follows the schema, whose depth is ours; the value's depth is
// bounded by the guarded reader (guarded_json.h).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace mslsim {

// The first violation of `schema` by `value`, as "PATH: what is wrong" (PATH like
// "strategies.push.goals" or "episode_results[3].outcome"; "(top level)" for the document);
// nothing when the value is valid.
std::optional<std::string> schema_violation(const nlohmann::json& value,
                                            const nlohmann::json& schema);
// A schema prepared once for many values (a log's lines): its keywords looked up and its "$ref"s
// resolved when made, with the answers of schema_violation. It refers to `schema`, which must
// outlive it; std::logic_error for an unresolved "$ref" or an unknown type name.
class JsonSchema {
 public:
  explicit JsonSchema(const nlohmann::json& schema);
  ~JsonSchema();
  JsonSchema(const JsonSchema&) = delete;
  JsonSchema& operator=(const JsonSchema&) = delete;
  std::optional<std::string> violation(const nlohmann::json& value) const;
  // Against the schema's definitions/DEFINITION; std::out_of_range when there is none.
  std::optional<std::string> violation(const nlohmann::json& value,
                                       std::string_view definition) const;
  bool has_definition(std::string_view definition) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The schema docs/schemas/NAME.json embedded in the binary ("corners", "sweep", "tournament",
// "standings", "log_header", "log_frame", "log_event"); std::out_of_range for another name.
const nlohmann::json& embedded_schema(std::string_view name);
// The same, prepared once (thread-safe).
const JsonSchema& embedded_json_schema(std::string_view name);

// The embedded schema for a result's "schema" string ("mslsim.corners/1"), if there is one.
const nlohmann::json* schema_for_result(std::string_view schema);

}  // namespace mslsim
