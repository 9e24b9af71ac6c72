#include <gtest/gtest.h>

#include <set>
#include <string>

#include "matches/agent_params.h"

using namespace mslsim;

TEST(AgentParams, DefaultsAreTheDocumentedValues) {
  const agents::AgentParams p = agent_params(Config::defaults());
  // DESIGN §5 fixed keys with the thesis' values.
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
  EXPECT_LE(p.push.dist.lambda_max + p.push.push_angle.lambda_max + p.push.orientation.lambda_max, 1.0);
}

TEST(AgentParams, TheDesignKeysExist) {
  for (const char* k : {"agents.model.bdf", "agents.model.e_n", "agents.model.e_t", "agents.model.impact",
                        "agents.skill_selector.hysteresis"})
    EXPECT_NE(Config::find_key(k), nullptr) << k;
  for (const char* m : {"dist", "push_angle", "orientation"})
    for (const char* f : {"lambda_max", "zero_at"}) {
      const std::string key = std::string("agents.push.ranking.") + m + "." + f;
      EXPECT_NE(Config::find_key(key), nullptr) << key;
    }
  for (int s = 0; s < agents::kSkillCount; ++s) {
    const std::string key =
        "agents.skill_selector.weights." + std::string(agents::to_string(static_cast<agents::Skill>(s)));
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

TEST(AgentParams, InconsistentValuesAreInputErrors) {
  Config c = Config::defaults();
  c.set("agents.push.ranking.dist.lambda_max=0.9");  // 0.9 + 0.3 + 0.3 > 1 (3.3)
  EXPECT_THROW(agent_params(c), InputError);
  Config d = Config::defaults();
  EXPECT_THROW(d.set("agents.model.bdf=0.5"), InputError);  // a BDF is negative
  EXPECT_THROW(d.set("agents.model.impact=elastic"), InputError);
}
