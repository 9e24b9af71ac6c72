// The presets say what they are: each is thesis2013 with exactly the changes its
// description names, and every preset describes itself.
#include <map>

#include <gtest/gtest.h>

#include "matches/config/team_file.h"

namespace mslsim {
namespace {

using nlohmann::json;

// The agents.* keys in which team `a` differs from team `b`, with a's values.
std::map<std::string, json> differences(const std::string& a, const std::string& b) {
  const Config base = Config::defaults();
  const TeamSpec ta = load_team(a, base), tb = load_team(b, base);
  std::map<std::string, json> out;
  for (const auto& k : Config::schema())
    if (k.key.starts_with("agents.") && ta.config.value(k.key) != tb.config.value(k.key))
      out[k.key] = ta.config.value(k.key);
  return out;
}

TEST(TeamPresets, EveryPresetDescribesItself) {
  for (const auto& f : team_preset_files()) {
    const json doc = json::parse(f.text, nullptr, true, true);
    EXPECT_FALSE(doc.value("description", "").empty()) << f.name;
  }
}

// The thesis' future work and nothing else: the rigid impact belief and the §6.2 planner.
TEST(TeamPresets, RigidPlannerIsThesis2013WithTheRigidBeliefAndTheTimeVelocityPlanner) {
  EXPECT_EQ(load_team("rigid_planner", Config::defaults()).extends,
            std::vector<std::string>{"thesis2013"});
  const std::map<std::string, json> expected{{"agents.model.impact", "rigid"},
                                             {"agents.motion.planner", "time_velocity"}};
  EXPECT_EQ(differences("rigid_planner", "thesis2013"), expected);
}

// One default team: what --home plays when none is given is the embedded defaults,
// which `config dump` shows; thesis2013 names its values and changes none of them.
TEST(TeamPresets, Thesis2013IsTheEmbeddedDefaults) {
  EXPECT_EQ(kDefaultTeam, "thesis2013");
  const TeamSpec t = load_team("thesis2013", Config::defaults());
  EXPECT_TRUE(t.extends.empty());
  EXPECT_EQ(t.config, Config::defaults());
  for (const auto& f : team_preset_files()) {
    if (std::string(f.name) != "thesis2013.json") continue;
    EXPECT_FALSE(json::parse(f.text, nullptr, true, true)["parameters"].empty())
        << "it names its values";
  }
}

TEST(TeamPresets, PushAverseIsThesis2013WithBallHandlingFirst) {
  EXPECT_EQ(load_team("push_averse", Config::defaults()).extends,
            std::vector<std::string>{"thesis2013"});
  const std::map<std::string, json> expected{{"agents.skill_selector.weights.pass", 1.2},
                                             {"agents.skill_selector.weights.push", 0.1},
                                             {"agents.skill_selector.weights.receive", 1.2}};
  EXPECT_EQ(differences("push_averse", "thesis2013"), expected);
}

TEST(TeamPresets, HeadingPredictionIsThesis2013WithThePassFromTheHeadingAWideDsAndPushWeightOne) {
  EXPECT_EQ(load_team("heading_prediction", Config::defaults()).extends,
            std::vector<std::string>{"thesis2013"});
  const std::map<std::string, json> expected{{"agents.push.poi_min_dist", 0.6},
                                             {"agents.push.poi_max_dist", 2.0},
                                             {"agents.push.pass_prediction", "kick_heading"},
                                             {"agents.skill_selector.weights.push", 1.0}};
  EXPECT_EQ(differences("heading_prediction", "thesis2013"), expected);
}

}  // namespace
}  // namespace mslsim
