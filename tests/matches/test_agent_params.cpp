#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>

#include "engine/engine.h"
#include "matches/config/agent_params.h"
#include "matches/config/team_file.h"
#include "tests/param_binding_checks.h"

using namespace mslsim;

TEST(AgentParams, DefaultsAreTheDocumentedValues) {
  const agents::AgentParams p = agent_params(Config::defaults());
  // docs/design.md §5 fixed keys with the thesis' values.
  EXPECT_DOUBLE_EQ(p.model.bdf, -0.6);
  EXPECT_DOUBLE_EQ(p.model.e_n, 0.71);
  EXPECT_DOUBLE_EQ(p.model.e_t, 0.8);
  EXPECT_EQ(p.model.impact, agents::ImpactBelief::Thesis);
  EXPECT_DOUBLE_EQ(p.rates.worldmodel_hz, 10.0);
  EXPECT_DOUBLE_EQ(p.rates.strategy_hz, 1000.0);
  EXPECT_DOUBLE_EQ(p.worldmodel.packet_loss, 0.05);
  EXPECT_DOUBLE_EQ(p.push.accuracy_offset, 0.14);
  EXPECT_EQ(p.motion.planner, agents::MotionPlanner::VelocityLimiting);
  // (3.3): the three push maxima sum to at most 1.
  EXPECT_LE(p.push.dist.lambda_max + p.push.push_angle.lambda_max + p.push.orientation.lambda_max,
            1.0);
}

TEST(AgentParams, TheDesignKeysExist) {
  for (const char* k : {"agents.model.bdf", "agents.model.e_n", "agents.model.e_t",
                        "agents.model.impact", "agents.skill_selector.hysteresis"})
    EXPECT_NE(Config::find_key(k), nullptr) << k;
  for (const char* m : {"dist", "push_angle", "orientation"})
    for (const char* f : {"lambda_max", "zero_at"}) {
      const std::string key = std::string("agents.push.ranking.") + m + "." + f;
      EXPECT_NE(Config::find_key(key), nullptr) << key;
    }
  for (int s = 0; s < agents::kSkillCount; ++s) {
    const std::string key = "agents.skill_selector.weights." +
                            std::string(agents::to_string(static_cast<agents::Skill>(s)));
    EXPECT_NE(Config::find_key(key), nullptr) << key;
  }
}

TEST(AgentParams, EveryAgentsKeyHasUnitAndSource) {
  int n = 0;
  for (const ConfigKey& k : Config::schema()) {
    if (k.key.rfind("agents.", 0) != 0) continue;
    ++n;
    EXPECT_FALSE(k.source.empty()) << k.key;
    EXPECT_FALSE(k.doc.empty()) << k.key;
    if (k.type == ConfigType::Number || k.type == ConfigType::Integer) {
      EXPECT_FALSE(k.unit.empty()) << k.key;
    }
  }
  EXPECT_GT(n, 100);
}

TEST(AgentParams, OverridesReachTheStruct) {
  Config c = Config::defaults();
  c.set("agents.skill_selector.weights.push=2.5");
  c.set("agents.model.impact=rigid");
  c.set("agents.motion.planner=time_velocity");
  c.set("agents.push.ranking.dist.zero_at=4");
  c.set("agents.roles.goalkeeper_id=3");
  const agents::AgentParams p = agent_params(c);
  EXPECT_DOUBLE_EQ(p.skill_selector.weights[static_cast<int>(agents::Skill::Push)], 2.5);
  EXPECT_DOUBLE_EQ(p.skill_selector.weights[static_cast<int>(agents::Skill::Shoot)], 1.0);
  EXPECT_EQ(p.model.impact, agents::ImpactBelief::Rigid);
  EXPECT_EQ(p.motion.planner, agents::MotionPlanner::TimeVelocity);
  EXPECT_DOUBLE_EQ(p.push.dist.zero_at, 4.0);
  EXPECT_EQ(p.roles.goalkeeper_id, 3);
}

// (3.3) counts the keeper partial's maximum (docs/design.md §4): at the thesis' 0.4 + 0.3 + 0.3
// there is no room for it, and a team makes room by lowering the other maxima.
TEST(AgentParams, TheKeeperMaximumCountsInTheSumOfMaxima) {
  Config full = Config::defaults();
  full.set("agents.push.ranking.keeper.lambda_max=0.2");  // 0.4 + 0.3 + 0.3 + 0.2 = 1.2
  try {
    (void)agent_params(full);
    ADD_FAILURE() << "the sum 1.2 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lambda_max"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1.2"), std::string::npos) << e.what();
  }
  Config room = full;
  room.set("agents.push.ranking.dist.lambda_max=0.2");  // 0.2 + 0.3 + 0.3 + 0.2 = 1
  const agents::AgentParams p = agent_params(room);
  EXPECT_DOUBLE_EQ(p.push.keeper.lambda_max, 0.2);
  EXPECT_DOUBLE_EQ(p.push.keeper.zero_at, 1.0);  // the schema's default, m
  EXPECT_DOUBLE_EQ(agent_params(Config::defaults()).push.keeper.lambda_max, 0.0);  // the thesis'
}

// A team whose maxima break (3.3) is refused when it is loaded, named, before any play.
TEST(AgentParams, ATeamWhoseMaximaSumPastOneIsRefusedWhenLoaded) {
  const std::filesystem::path dir =
      std::filesystem::path(MSLSIM_TEST_TMPDIR) / "agent_params_keeper_team";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "keeper_full.json").string();
  std::ofstream(path) << R"({"name": "keeper_full", "extends": "thesis2013", "parameters":
      {"push": {"ranking": {"keeper": {"lambda_max": 0.2}}}}})";
  try {
    (void)load_team(path, Config::defaults());
    ADD_FAILURE() << "a team with maxima summing to 1.2 was loaded";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("keeper_full"), std::string::npos) << what;
    EXPECT_NE(what.find("lambda_max"), std::string::npos) << what;
  }
  std::ofstream(path) << R"({"name": "keeper_room", "extends": "thesis2013", "parameters":
      {"push": {"ranking": {"dist": {"lambda_max": 0.2}, "keeper": {"lambda_max": 0.2}}}}})";
  EXPECT_DOUBLE_EQ(agent_params(load_team(path, Config::defaults()).config).push.keeper.lambda_max,
                   0.2);
}

TEST(AgentParams, InconsistentValuesAreInputErrors) {
  Config c = Config::defaults();
  c.set("agents.push.ranking.dist.lambda_max=0.9");  // 0.9 + 0.3 + 0.3 > 1 (3.3)
  EXPECT_THROW(agent_params(c), InputError);
  Config d = Config::defaults();
  EXPECT_THROW(d.set("agents.model.bdf=0.5"), InputError);  // a BDF is negative
  EXPECT_THROW(d.set("agents.model.impact=elastic"), InputError);
}

namespace {

// The shared binding helpers (schema_key, other_value: down first, since several maxima sum to
// exactly 1, thesis (3.3); field_value) of tests/param_binding_checks.h.
using param_checks::field_value;
using param_checks::other_value;
using param_checks::schema_key;

}  // namespace

// The parameter structs' in-class defaults are the schema's embedded defaults, field by field:
// AgentParams{} is the team of matches/config/agents.json.
TEST(AgentParams, InClassDefaultsAreTheSchemaDefaults) {
  agents::AgentParams d;
  for (const AgentParamBinding& b : agent_param_bindings()) {
    const ConfigKey& k = schema_key(b.key);
    EXPECT_EQ(field_value(b, d), k.default_value) << b.key;
  }
  // Nothing divides by zero on defaults (the rates were 0 once).
  EXPECT_GT(d.rates.strategy_hz, 0.0);
  EXPECT_GT(d.rates.worldmodel_hz, 0.0);
  EXPECT_GT(d.rates.evaluation_hz, 0.0);
}

// Every agents.* key of the schema is bound to a field, once.
TEST(AgentParams, EverySchemaKeyIsBoundOnce) {
  std::set<std::string> bound;
  for (const AgentParamBinding& b : agent_param_bindings()) {
    EXPECT_TRUE(bound.insert(std::string(b.key)).second) << "bound twice: " << b.key;
    const int accessors =
        (b.number != nullptr) + (b.integer != nullptr) + (b.flag != nullptr) + (b.text != nullptr);
    EXPECT_EQ(accessors, 1) << b.key;
    EXPECT_EQ(b.text != nullptr, b.set_text != nullptr) << b.key;
  }
  std::set<std::string> schema;
  for (const ConfigKey& k : Config::schema())
    if (k.key.rfind("agents.", 0) == 0) schema.insert(k.key);
  EXPECT_EQ(bound, schema);
}

// Each key reaches its own field and no other: one key at a time set one step off its default,
// only that key's field changes, to that value.
TEST(AgentParams, EachKeyReachesItsOwnField) {
  // The thesis' push maxima sum to exactly 1 (3.3): the keeper partial's, 0 by default, has room
  // for its step only below a distance maximum lowered for every case alike.
  Config start = Config::defaults();
  start.set("agents.push.ranking.dist.lambda_max=0.39");
  agents::AgentParams base = agent_params(start);
  for (const AgentParamBinding& b : agent_param_bindings()) {
    const ConfigKey& k = schema_key(b.key);
    std::optional<agents::AgentParams> p;
    nlohmann::json v;
    for (bool up : {false, true}) {
      v = other_value(k, up);
      Config c = start;
      c.set_value(b.key, v, "test");
      try {
        p = agent_params(c);
        break;
      } catch (const InputError&) {
        // a cross-key rule (the push maxima, min <= max) forbids this side: try the other
      }
    }
    ASSERT_TRUE(p.has_value()) << b.key;
    EXPECT_EQ(field_value(b, *p), v) << b.key;
    for (const AgentParamBinding& other : agent_param_bindings()) {
      if (other.key == b.key) continue;
      EXPECT_EQ(field_value(other, *p), field_value(other, base))
          << b.key << " moved " << other.key;
    }
  }
}

// The housing the agents believe in is the engine's (docs/design.md §3 outline), in the parameters'
// defaults and through the configuration layer alike.
TEST(AgentParams, TheHousingIsTheEnginesOutline) {
  const agents::AgentParams d;
  const agents::AgentParams c = agent_params(Config::defaults());
  for (int i = 0; i < agents::kHousingVertices; ++i) {
    EXPECT_EQ(d.robot.housing[i][0], engine::kHousingOutline[i].x) << i;
    EXPECT_EQ(d.robot.housing[i][1], engine::kHousingOutline[i].y) << i;
    EXPECT_EQ(c.robot.housing[i], d.robot.housing[i]) << i;
  }
  // docs/design.md §3: the front face at x = +0.258 is agents.robot.front_offset.
  EXPECT_EQ(d.robot.housing[0][0], d.robot.front_offset);
}
