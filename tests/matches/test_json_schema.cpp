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

TEST(JsonSchema, ItemCountsAreBoundsInclusive) {
  const json pair = {{"type", "array"}, {"minItems", 2}, {"maxItems", 2}};
  EXPECT_EQ(violation(json::array({1, 2}), pair), "");
  EXPECT_EQ(violation(json::array({1}), pair), "(top level): expected at least 2 items, got 1");
  EXPECT_EQ(violation(json::array({1, 2, 3}), pair),
            "(top level): expected at most 2 items, got 3");
  EXPECT_EQ(violation("ab", pair), "(top level): expected array, got string \"ab\"");
  EXPECT_EQ(violation("ab", {{"minItems", 3}}), "") << "item counts apply to arrays only";
}

TEST(JsonSchema, PreparedOnceAnswersAsTheOneOffCheck) {
  // A definition that refers to itself (a tree of nodes), checked as a whole and by definition.
  const json schema = {
      {"definitions",
       {{"node",
         {{"type", "object"},
          {"required", {"id"}},
          {"properties",
           {{"id", {{"type", "integer"}, {"minimum", 0}}},
            {"children", {{"type", "array"}, {"items", {{"$ref", "#/definitions/node"}}}}}}}}}}},
      {"properties", {{"root", {{"$ref", "#/definitions/node"}}}}}};
  const JsonSchema prepared(schema);
  const json good = {{"root", {{"id", 1}, {"children", {{{"id", 2}}, {{"id", 3}}}}}}};
  json bad = good;
  bad["root"]["children"][1]["children"] = {{{"id", -4}}};
  EXPECT_EQ(prepared.violation(good), std::nullopt);
  EXPECT_EQ(prepared.violation(bad).value_or(""),
            "root.children[1].children[0].id: must be >= 0, got -4");
  EXPECT_EQ(prepared.violation(bad), schema_violation(bad, schema));
  EXPECT_EQ(prepared.violation(json{{"children", json::array()}}, "node").value_or(""),
            "(top level): missing required key \"id\"");
  EXPECT_TRUE(prepared.has_definition("node"));
  EXPECT_FALSE(prepared.has_definition("leaf"));
  EXPECT_THROW(prepared.violation(good, "leaf"), std::out_of_range);
  EXPECT_THROW(JsonSchema(json{{"type", "float"}}), std::logic_error) << "not a JSON Schema type";
  // The embedded schemas prepared once: the same object each time.
  EXPECT_EQ(&embedded_json_schema("log_frame"), &embedded_json_schema("log_frame"));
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
