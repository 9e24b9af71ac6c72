// Relations between two configuration keys (matches/config/config_rules.h): declared in the
// schema, every relation the schema's text states is a rule, and a broken one is an InputError
// naming both keys and both values, for the world, for one team, and for a grid point.
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "matches/config/config.h"
#include "matches/config/config_fragments.h"
#include "matches/config/config_rules.h"
#include "matches/config/default_team.h"
#include "matches/config/team_file.h"

namespace mslsim {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

bool has_rule(const std::string& key, const std::string& bound, bool at_most) {
  for (const ConfigRule& r : config_rules())
    if (r.key == key && r.bound == bound && r.at_most == at_most) return true;
  return false;
}

// The relations the schema states in words (a key's doc or source: "must not exceed K",
// "at most K", "below this fraction of K" is a scale, not a bound) and the pairs its names state
// (nearest / farthest, lowest / highest, slowest / fastest, min / max): each is a rule.
TEST(ConfigRules, DeclareEveryRelationTheSchemaStates) {
  EXPECT_TRUE(has_rule("agents.push.poi_min_dist", "agents.push.poi_max_dist", true));
  EXPECT_TRUE(has_rule("agents.defence.area_settle", "agents.defence.area_margin",
                       true));  // "must not exceed"
  EXPECT_TRUE(has_rule("agents.kick.pass_speed_min", "agents.kick.pass_speed_max", true));
  EXPECT_TRUE(has_rule("robot.min_lob_angle", "robot.max_lob_angle", true));
  EXPECT_TRUE(has_rule("robot.capture_speed_certain", "robot.capture_speed_max", true));
  EXPECT_TRUE(has_rule("referee.positioning_min_time", "referee.positioning_time", true));
  EXPECT_TRUE(has_rule("corner.receiver_dist_min", "corner.receiver_dist_max", true));
  EXPECT_TRUE(
      has_rule("agents.kick.hold_still_budget", "referee.ball_handling.max_hold_still_time", true));
  // Every "must not exceed K" / "at most K" naming another key in a description is a rule.
  const std::regex stated(
      R"((must not exceed|at most|not more than|at least|less than) ((agents|referee|robot|corner|ball|impact|sim)\.[a-z_.]+[a-z_]))");
  for (const ConfigKey& k : Config::schema())
    for (const std::string& text : {k.doc, k.source})
      for (std::sregex_iterator it(text.begin(), text.end(), stated), end; it != end; ++it) {
        const std::string other = (*it)[2];
        if (!Config::find_key(other)) continue;  // a section named in passing
        const bool at_most = (*it)[1] != "at least";
        EXPECT_TRUE(has_rule(k.key, other, at_most) || has_rule(other, k.key, !at_most))
            << k.key << " says '" << (*it)[0] << "' but the schema has no such rule";
      }
}

TEST(ConfigRules, HoldForTheDefaultsAndEveryPreset) {
  EXPECT_EQ(broken_config_rule(Config::defaults()), "");
  for (const auto& name : team_preset_names())
    EXPECT_NO_THROW(load_team(name, Config::defaults())) << name;
}

// Home's nearest POI distance above its farthest (each alone is in range).
TEST(ConfigRules, ABrokenTeamRuleNamesBothKeysAndValues) {
  Config c = Config::defaults();
  c.set("home.agents.push.poi_min_dist=1.8");
  c.set("home.agents.push.poi_max_dist=1.0");
  EXPECT_NO_THROW(load_team(kDefaultTeam, c, TeamScope::Away));  // away is untouched
  const std::string msg = error_of([&] { load_team(kDefaultTeam, c, TeamScope::Home); });
  EXPECT_NE(msg.find("'agents.push.poi_min_dist' = 1.8 m"), std::string::npos) << msg;
  EXPECT_NE(msg.find("must not exceed 'agents.push.poi_max_dist' = 1 m"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(home)"), std::string::npos) << msg;
}

TEST(ConfigRules, AreCheckedOnTheBoundaryAndAllowEquality) {
  Config c = Config::defaults();
  c.set("agents.defence.area_margin=0.3");
  c.set("agents.defence.area_settle=0.3");  // equal: allowed
  EXPECT_EQ(broken_config_rule(c), "");
  c.set("agents.defence.area_settle=0.30001");
  const std::string msg = broken_config_rule(c);
  EXPECT_NE(msg.find("agents.defence.area_settle"), std::string::npos);
  EXPECT_NE(msg.find("agents.defence.area_margin' = 0.3 m"), std::string::npos) << msg;
}

// A base configuration whose agents.* break a rule may still be mended by a team file: the world
// check leaves team keys to the team's own check.
TEST(ConfigRules, WorldOnlyChecksLeaveTeamKeysToTheTeams) {
  Config c = Config::defaults();
  c.set("agents.push.poi_min_dist=2.5");  // above the default team's 1.2 maximum
  EXPECT_EQ(broken_config_rule(c, /*world_only=*/true), "");
  EXPECT_NE(broken_config_rule(c), "");
  c.set("referee.positioning_time=0.2");  // below positioning_min_time 0.5 s
  const std::string msg = broken_config_rule(c, true);
  EXPECT_NE(msg.find("'referee.positioning_min_time' = 0.5 s must not exceed "
                     "'referee.positioning_time' = 0.2 s"),
            std::string::npos)
      << msg;
}

// Seeded random pairs of values for every rule: refused exactly when the order is wrong.
TEST(ConfigRules, RefuseExactlyTheWrongOrderOverRandomValues) {
  std::uint64_t state = 12345;
  const auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (const ConfigRule& r : config_rules()) {
    const ConfigKey& a = *Config::find_key(r.key);
    const ConfigKey& b = *Config::find_key(r.bound);
    const double lo = std::max(a.min.value_or(0.0), b.min.value_or(0.0)) + 1e-6;
    const double hi = std::min(a.max.value_or(10.0), b.max.value_or(10.0)) - 1e-6;
    for (int i = 0; i < 50; ++i) {
      const double x = lo + (hi - lo) * next(), y = lo + (hi - lo) * next();
      Config c = Config::defaults();
      c.set_value(r.key, x, "test");
      c.set_value(r.bound, y, "test");
      const bool holds = r.at_most ? x <= y : x >= y;
      EXPECT_EQ(broken_config_rule(c).empty(), holds)
          << r.key << "=" << x << " " << r.bound << "=" << y;
    }
  }
}

// "Did you mean" ranks whole dotted keys: a misspelt section suggests that section of the same
// parent, a misspelt leaf its own key, not a key that merely shares the leaf.
TEST(ConfigRules, DidYouMeanRanksWholeDottedKeys) {
  EXPECT_EQ(closest_config_key("agents.skill_selector.weigths"), "agents.skill_selector.weights");
  EXPECT_EQ(closest_config_key("agents.skill_selector.weigths.push"),
            "agents.skill_selector.weights.push");
  EXPECT_EQ(closest_config_key("agents.push.poi_min_dits"), "agents.push.poi_min_dist");
  EXPECT_EQ(closest_config_key("ball.e_n"), "impact.e_n");  // the right leaf under another section
  EXPECT_EQ(closest_config_key("completely.unrelated.words"), std::nullopt);
  Config c = Config::defaults();
  const std::string msg = error_of([&] { c.set("agents.skill_selector.weigths=1"); });
  EXPECT_NE(msg.find("did you mean a key of 'agents.skill_selector.weights'"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("push"), std::string::npos) << msg;
}

}  // namespace
}  // namespace mslsim
