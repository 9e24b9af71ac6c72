// Configuration hashes (docs/design.md §5b): a run's config_hash covers the world's keys and
// both teams' resolved agents.*, no display-only key; a team's own hash its resolved agents.*.
// Different teams give different hashes, equal resolutions equal ones however they are spelled.
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "matches/config/team_file.h"

namespace mslsim {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = std::string(MSLSIM_TEST_TMPDIR) + "/hash_" + name;
  std::ofstream(path) << text;
  return path;
}

std::string run_hash(const Config& c, const std::string& home = "thesis2013",
                     const std::string& away = "thesis2013") {
  return run_config_hash(c, load_team(home, c, TeamScope::Home),
                         load_team(away, c, TeamScope::Away));
}

TEST(ConfigHash, DisplayOnlyKeysAreMarkedAndLeftOut) {
  const ConfigKey* progress = Config::find_key("corner.progress_interval");
  ASSERT_NE(progress, nullptr);
  EXPECT_TRUE(progress->display_only);
  for (const char* plays :
       {"corner.duration", "log.rate_hz", "sim.dt", "agents.skill_selector.weights.push"})
    EXPECT_FALSE(Config::find_key(plays)->display_only) << plays;
  const Config a = Config::defaults();
  Config b = a;
  b.set("corner.progress_interval=30");
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_EQ(run_hash(a), run_hash(b));
  EXPECT_FALSE(b.result_json()["corner"].contains("progress_interval"));
  EXPECT_DOUBLE_EQ(b.to_json()["corner"]["progress_interval"].get<double>(), 30.0);  // still shown
  b.set("corner.duration=9");
  EXPECT_NE(a.hash(), b.hash());
  EXPECT_NE(run_hash(a), run_hash(b));
}

TEST(ConfigHash, DifferentTeamsDifferentHashes) {
  const Config c = Config::defaults();
  const std::string base = run_hash(c);
  std::set<std::string> hashes{base};
  for (const auto& name : team_preset_names()) {
    if (name == "thesis2013") continue;
    EXPECT_TRUE(hashes.insert(run_hash(c, name, "thesis2013")).second) << "home " << name;
    EXPECT_TRUE(hashes.insert(run_hash(c, "thesis2013", name)).second) << "away " << name;
    EXPECT_NE(team_config_hash(load_team(name, c)), team_config_hash(load_team("thesis2013", c)))
        << name;
  }
  // One team's value changes the run's hash and that team's own, not the other's.
  Config scoped = c;
  scoped.set("home.agents.skill_selector.weights.push=0.3");
  EXPECT_NE(run_hash(scoped), base);
  EXPECT_NE(team_config_hash(load_team("thesis2013", scoped, TeamScope::Home)),
            team_config_hash(load_team("thesis2013", c, TeamScope::Home)));
  EXPECT_EQ(team_config_hash(load_team("thesis2013", scoped, TeamScope::Away)),
            team_config_hash(load_team("thesis2013", c, TeamScope::Away)));
  // The same two teams the other way round are another run.
  EXPECT_NE(run_hash(c, "push_averse", "thesis2013"), run_hash(c, "thesis2013", "push_averse"));
}

TEST(ConfigHash, EqualResolutionsSpelledDifferentlyHashEqual) {
  const Config c = Config::defaults();
  const std::string base = run_hash(c);
  // A file that extends the preset and changes nothing; a file naming thesis2013's own values.
  const std::string same = write("same.json", R"({"name": "same", "extends": "thesis2013"})");
  EXPECT_EQ(run_hash(c, same, same), base);
  EXPECT_EQ(team_config_hash(load_team(same, c)), team_config_hash(load_team("thesis2013", c)));
  // A team file's value, one team's --set, both teams' --set with the other team's own default,
  // an integer spelling of a number: one resolution.
  const std::string light = write("light.json", R"({"name": "light", "extends": "thesis2013",
      "parameters": {"skill_selector": {"weights": {"push": 2}}}})");
  Config scoped = c;
  scoped.set("home.agents.skill_selector.weights.push=2.0");
  Config both = c;
  both.set("agents.skill_selector.weights.push=2");
  both.set("away.agents.skill_selector.weights.push=" +
           load_team("thesis2013", c).config.value("agents.skill_selector.weights.push").dump());
  const std::string h = run_hash(c, light, "thesis2013");
  EXPECT_NE(h, base);
  EXPECT_EQ(run_hash(scoped), h);
  EXPECT_EQ(run_hash(both), h);
  // A world key set to its default is no change.
  Config world = c;
  world.set("corner.duration=10");
  EXPECT_EQ(run_hash(world), base);
}

}  // namespace
}  // namespace mslsim
