// The JSON Schema subset validator (matches/config/json_schema.h): each keyword against the
// rule of JSON Schema (draft 7) it implements, worked by hand; then the embedded schemas.
#include <string>

#include <gtest/gtest.h>

#include "matches/config/json_schema.h"

namespace mslsim {
namespace {

using nlohmann::json;

std::string violation(const json& value, const json& schema) {
  return schema_violation(value, schema).value_or("");
}

TEST(JsonSchema, TypeNamesAndLists) {
  const json cases = json::array(
      {json::array({"object", json::object(), true}), json::array({"object", json::array(), false}),
       json::array({"array", json::array(), true}), json::array({"string", "s", true}),
       json::array({"string", 1, false}), json::array({"number", 1.5, true}),
       json::array({"number", 2, true}), json::array({"number", true, false}),
       json::array({"integer", 3, true}), json::array({"integer", 3.0, true}),
       json::array({"integer", 3.5, false}), json::array({"integer", false, false}),
       json::array({"boolean", true, true}), json::array({"boolean", 0, false}),
       json::array({"null", nullptr, true}), json::array({"null", 0, false})});
  for (const auto& c : cases)
    EXPECT_EQ(violation(c[1], {{"type", c[0]}}).empty(), c[2].get<bool>()) << c.dump();
  EXPECT_EQ(violation(nullptr, {{"type", {"number", "null"}}}), "");
  EXPECT_EQ(violation("x", {{"type", {"number", "null"}}}),
            "(top level): expected number or null, got string \"x\"");
}

TEST(JsonSchema, RequiredPropertiesAndAdditionalProperties) {
  const json schema = {{"type", "object"},
                       {"required", {"goals"}},
                       {"properties", {{"goals", {{"type", "integer"}}}}},
                       {"additionalProperties", false}};
  EXPECT_EQ(violation({{"goals", 1}}, schema), "");
  EXPECT_EQ(violation(json::object(), schema), "(top level): missing required key \"goals\"");
  EXPECT_EQ(violation({{"goals", true}}, schema), "goals: expected integer, got boolean true");
  EXPECT_EQ(violation({{"goals", 1}, {"x", 1}}, schema), "(top level): unknown key \"x\"");
  const json open = {{"additionalProperties", {{"type", "integer"}, {"minimum", 0}}}};
  EXPECT_EQ(violation({{"a", 1}, {"b", 2}}, open), "");
  EXPECT_EQ(violation({{"a", 1}, {"b", -2}}, open), "b: must be >= 0, got -2");
  EXPECT_EQ(violation({{"a", 1}}, json::object()), "") << "no additionalProperties: any other key";
}

TEST(JsonSchema, ItemsEnumMinimumMaximumAndNestedPaths) {
  const json schema =
      json::parse(R"({"properties": {"rows": {"type": "array", "items": {"properties": {
      "outcome": {"enum": ["goal", "saved"]}, "p": {"minimum": 0, "maximum": 1}}}}}})");
  EXPECT_EQ(violation(json::parse(R"({"rows": [{"outcome": "goal", "p": 0.5}]})"), schema), "");
  EXPECT_EQ(
      violation(json::parse(R"({"rows": [{"outcome": "goal"}, {"outcome": "won"}]})"), schema),
      "rows[1].outcome: expected one of [\"goal\",\"saved\"], got \"won\"");
  EXPECT_EQ(violation(json::parse(R"({"rows": [{"p": 1.5}]})"), schema),
            "rows[0].p: must be <= 1, got 1.5");
  EXPECT_EQ(violation(json::parse(R"({"rows": [{"p": -0.1}]})"), schema),
            "rows[0].p: must be >= 0, got -0.1");
  EXPECT_EQ(violation(json::parse(R"({"rows": [{"p": "x"}]})"), schema), "")
      << "minimum applies to numbers only";
}

TEST(JsonSchema, RefsToDefinitions) {
  const json schema = {{"definitions", {{"count", {{"type", "integer"}, {"minimum", 0}}}}},
                       {"properties", {{"goals", {{"$ref", "#/definitions/count"}}}}}};
  EXPECT_EQ(violation({{"goals", 2}}, schema), "");
  EXPECT_EQ(violation({{"goals", -1}}, schema), "goals: must be >= 0, got -1");
  EXPECT_THROW(violation({{"goals", 1}},
                         json{{"properties", {{"goals", {{"$ref", "#/definitions/none"}}}}}}),
               std::logic_error);
}

TEST(JsonSchema, EmbeddedSchemasAreThereAndMapResults) {
  for (const char* name :
       {"corners", "sweep", "tournament", "standings", "log_header", "log_frame", "log_event"})
    EXPECT_TRUE(embedded_schema(name).is_object()) << name;
  EXPECT_EQ(schema_for_result("mslsim.corners/1"), &embedded_schema("corners"));
  EXPECT_EQ(schema_for_result("mslsim.bench/1"), nullptr);
  // A corners result with swapped types is refused naming the field.
  const json bad = {{"schema", "mslsim.corners/1"},
                    {"seed", 1},
                    {"episodes", 1},
                    {"config_hash", "h"},
                    {"strategies",
                     {{"push",
                       {{"episodes", 1},
                        {"goals", true},
                        {"success_rate", 0},
                        {"ci95", {0, 1}},
                        {"outcomes", json::object()},
                        {"time_to_goal_s", json::object()}}}}},
                    {"paired", json::array()},
                    {"episode_results", json::array()}};
  EXPECT_EQ(violation(bad, embedded_schema("corners")),
            "strategies.push.goals: expected integer, got boolean true");
}

}  // namespace
}  // namespace mslsim
