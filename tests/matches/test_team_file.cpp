// Team files over the configuration: presets, files, precedence and errors.
#include <fstream>

#include <gtest/gtest.h>

#include "matches/config/team_file.h"

namespace mslsim {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = std::string(MSLSIM_TEST_TMPDIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(TeamFile, PresetsLoadAndDiffer) {
  const auto names = team_preset_names();
  ASSERT_GE(names.size(), 2u);
  const Config base = Config::defaults();
  std::vector<Config> configs;
  for (const auto& n : names) {
    const TeamSpec t = load_team(n, base);
    EXPECT_FALSE(t.name.empty());
    configs.push_back(t.config);
  }
  bool differ = false;
  for (std::size_t i = 1; i < configs.size(); ++i) differ = differ || !(configs[i] == configs[0]);
  EXPECT_TRUE(differ) << "the presets must play differently";
}

TEST(TeamFile, ParametersApplyUnderAgentsAndExplicitSettingsWin) {
  const std::string path =
      write("team_a.json",
            R"({"name": "a", "parameters": {"skill_selector": {"weights": {"push": 0.3}}}})");
  const Config base = Config::defaults();
  EXPECT_DOUBLE_EQ(load_team(path, base).config.number("agents.skill_selector.weights.push"), 0.3);
  Config user = Config::defaults();
  user.set("agents.skill_selector.weights.push=0.9");
  EXPECT_DOUBLE_EQ(load_team(path, user).config.number("agents.skill_selector.weights.push"), 0.9);
}

TEST(TeamFile, BadFilesAreNamedInputErrors) {
  const Config base = Config::defaults();
  EXPECT_THROW(load_team("no_such_preset_or_file", base), InputError);
  EXPECT_THROW(load_team(write("t1.json", R"({"parameters": {}})"), base), InputError);  // no name
  EXPECT_THROW(load_team(write("t2.json", R"({"name": "x", "colour": "red"})"), base),
               InputError);  // unknown field
  EXPECT_THROW(load_team(write("t3.json", R"({"name": "x", "parameters": {"nope": 1}})"), base),
               InputError);
  EXPECT_THROW(load_team(write("t4.json", "{\"name\": \"x\",\n \"parameters\": {"), base),
               InputError);
  try {
    load_team(
        write("t5.json", R"({"name": "x", "parameters": {"skill_selector": {"wieghts": {}}}})"),
        base);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("agents.skill_selector.wieghts"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("t5.json"), std::string::npos) << e.what();
  }
}

// The agents' rule distances follow the referee's keys through the team layer too: an explicit
// referee setting reaches every team that does not set its own.
TEST(TeamFile, RuleDistancesFollowTheRefereeUnlessTheTeamSetsItsOwn) {
  Config base = Config::defaults();
  base.set("referee.teammate_distance=2.5");
  const std::string own =
      write("own_distance.json",
            R"({"name": "own", "parameters": {"set_play": {"teammate_distance": 2.2}}})");
  const std::string none = write("no_distance.json", R"({"name": "plain", "parameters": {}})");
  EXPECT_DOUBLE_EQ(load_team(none, base).config.number("agents.set_play.teammate_distance"), 2.5);
  EXPECT_DOUBLE_EQ(load_team(own, base).config.number("agents.set_play.teammate_distance"), 2.2);
}

}  // namespace
}  // namespace mslsim
