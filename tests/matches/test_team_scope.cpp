// One team's values (docs/design.md §5b): --set home.agents.K=V and away.agents.K=V reach
// only their team, agents.K both; a --config file's "home": {"agents": ..} the same; a scope
// other than home or away, a one-team key outside agents.*, an unknown key after the scope are
// errors naming the key.
#include <fstream>

#include <gtest/gtest.h>

#include "matches/config/agent_params.h"
#include "matches/config/team_file.h"

namespace mslsim {
namespace {

constexpr const char* kPush = "agents.skill_selector.weights.push";

std::string error_of(const std::string& assignment) {
  Config c = Config::defaults();
  try {
    c.set(assignment);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << assignment << " accepted";
  return "";
}

// The resolved parameters of both sides of a match between `home` and `away` over `c`.
struct Sides {
  agents::AgentParams home, away;
};
Sides sides(const Config& c, const std::string& home = "thesis2013",
            const std::string& away = "thesis2013") {
  return {agent_params(load_team(home, c, TeamScope::Home).config),
          agent_params(load_team(away, c, TeamScope::Away).config)};
}

TEST(ScopedKey, SplitsTheTeamFromTheSchemaKey) {
  const ScopedKey h = parse_scoped_key("home.agents.push.poi_min_dist", "test");
  ASSERT_TRUE(h.scope);
  EXPECT_EQ(*h.scope, TeamScope::Home);
  EXPECT_EQ(h.key, "agents.push.poi_min_dist");
  EXPECT_EQ(h.spelled(), "home.agents.push.poi_min_dist");
  const ScopedKey a = parse_scoped_key("away.agents.model.impact", "test");
  EXPECT_EQ(*a.scope, TeamScope::Away);
  for (const char* plain : {"agents.model.impact", "ball.bdf"}) {
    const ScopedKey k = parse_scoped_key(plain, "test");
    EXPECT_FALSE(k.scope) << plain;
    EXPECT_EQ(k.key, plain);
    EXPECT_EQ(k.spelled(), plain);
  }
}

TEST(ScopedKey, BadScopesAndKeysAreNamed) {
  const std::pair<const char*, const char*> cases[] = {
      {"hme.agents.model.impact=rigid", "unknown team 'hme'"},
      {"visitors.agents.model.impact=rigid", "unknown team 'visitors'"},
      {"home.ball.bdf=-0.5", "only agents.* keys belong to one team"},
      {"away.sim.dt=0.01", "only agents.* keys belong to one team"},
      {"home.agents.model.impcat=rigid",
       "unknown configuration key 'home.agents.model.impcat' (did you mean "
       "'home.agents.model.impact'?)"},
      {"home.agents.model.impact=stiff", "expected one of thesis, rigid"},
      {"away.agents.skill_selector.weights.push=nan", "NaN"},
      {"home=1", "only agents.* keys belong to one team"},
  };
  for (const auto& [assignment, message] : cases) {
    const std::string e = error_of(assignment);
    EXPECT_NE(e.find(message), std::string::npos) << assignment << ": " << e;
  }
}

TEST(TeamScope, OneTeamsValueReachesThatTeamOnly) {
  const Sides plain = sides(Config::defaults());
  Config c = Config::defaults();
  c.set("home.agents.skill_selector.weights.push=0.25");
  c.set("away.agents.model.impact=rigid");
  const Sides s = sides(c);
  EXPECT_DOUBLE_EQ(s.home.skill_selector.weights[static_cast<std::size_t>(agents::Skill::Push)],
                   0.25);
  EXPECT_DOUBLE_EQ(
      s.away.skill_selector.weights[static_cast<std::size_t>(agents::Skill::Push)],
      plain.away.skill_selector.weights[static_cast<std::size_t>(agents::Skill::Push)]);
  EXPECT_EQ(s.home.model.impact, plain.home.model.impact);
  EXPECT_EQ(s.away.model.impact, agents::ImpactBelief::Rigid);
  EXPECT_NE(plain.away.model.impact, agents::ImpactBelief::Rigid);
  // The world's and both teams' values are untouched by them.
  EXPECT_DOUBLE_EQ(c.number(kPush), Config::defaults().number(kPush));
  EXPECT_EQ(c.explicit_keys().size(), 0u);
  // A team loaded without a side takes neither.
  EXPECT_EQ(load_team("thesis2013", c).config, load_team("thesis2013", Config::defaults()).config);
}

TEST(TeamScope, BothTeamsValueReachesBoth) {
  Config c = Config::defaults();
  c.set("agents.skill_selector.weights.push=0.75");
  const Sides s = sides(c, "thesis2013", "push_averse");
  EXPECT_DOUBLE_EQ(s.home.skill_selector.weights[static_cast<std::size_t>(agents::Skill::Push)],
                   0.75);
  EXPECT_DOUBLE_EQ(s.away.skill_selector.weights[static_cast<std::size_t>(agents::Skill::Push)],
                   0.75);
}

TEST(TeamScope, AConfigFileNamesOneTeamUnderHomeOrAway) {
  const std::string path = std::string(MSLSIM_TEST_TMPDIR) + "/scoped_config.json";
  std::ofstream(path) << R"({"corner": {"duration": 8},
    "away": {"agents": {"skill_selector": {"weights": {"push": 0.4}}}}})";
  Config c = Config::defaults();
  c.merge_file(path);
  EXPECT_DOUBLE_EQ(c.number("corner.duration"), 8.0);
  const Sides s = sides(c);
  EXPECT_DOUBLE_EQ(s.away.skill_selector.weights[static_cast<std::size_t>(agents::Skill::Push)],
                   0.4);
  EXPECT_DOUBLE_EQ(s.home.skill_selector.weights[static_cast<std::size_t>(agents::Skill::Push)],
                   sides(Config::defaults())
                       .home.skill_selector.weights[static_cast<std::size_t>(agents::Skill::Push)]);
  // The dump names it where it was given, and reads back to the same configuration.
  EXPECT_DOUBLE_EQ(c.to_json()["away"]["agents"]["skill_selector"]["weights"]["push"].get<double>(),
                   0.4);
  const std::string again = std::string(MSLSIM_TEST_TMPDIR) + "/scoped_config_again.json";
  std::ofstream(again) << c.to_json().dump();
  Config d = Config::defaults();
  d.merge_file(again);
  EXPECT_EQ(d, c);
  // "home" holds {"agents": ..} only; a bad key in it names its line.
  std::ofstream(path) << R"({"home": {"ball": {"bdf": -1}}})";
  Config e = Config::defaults();
  EXPECT_THROW(e.merge_file(path), InputError);
  std::ofstream(path) << "{\"home\": {\"agents\": {\n\"model\": {\n\"impcat\": \"rigid\"}}}}";
  try {
    e.merge_file(path);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("home.agents.model.impcat"), std::string::npos)
        << err.what();
    EXPECT_NE(std::string(err.what()).find("line 3"), std::string::npos) << err.what();
  }
}

}  // namespace
}  // namespace mslsim
