// The order in which a team's agents.* are resolved (docs/teams.md), lowest first:
// the embedded defaults, the team chain (its root first), --config files and --set agents.K in
// command order (both teams), then --set home.agents.K / away.agents.K (one team). A one-team
// value wins over a both-teams value whatever the order they were given in.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "matches/config/team_file.h"

namespace mslsim {
namespace {

constexpr const char* kPush = "agents.skill_selector.weights.push";

std::string write(const std::string& name, const std::string& text) {
  const std::string path = std::string(MSLSIM_TEST_TMPDIR) + "/precedence_" + name;
  std::ofstream(path) << text;
  return path;
}

double home_push(const std::string& team, const Config& c) {
  return load_team(team, c, TeamScope::Home).config.number(kPush);
}
double away_push(const std::string& team, const Config& c) {
  return load_team(team, c, TeamScope::Away).config.number(kPush);
}

TEST(TeamPrecedence, EachLevelOverTheOneBelow) {
  const std::string root =
      write("root.json",
            R"({"name": "root", "parameters": {"skill_selector": {"weights": {"push": 0.2}}}})");
  const std::string leaf =
      write("leaf.json",
            "{\"name\": \"leaf\", \"extends\": \"precedence_root.json\", "
            "\"parameters\": {\"skill_selector\": {\"weights\": {\"push\": 0.3}}}}");
  const std::string bare = write("bare.json", R"({"name": "bare"})");
  const std::string config =
      write("config.json", R"({"agents": {"skill_selector": {"weights": {"push": 0.4}}}})");
  Config c = Config::defaults();
  EXPECT_DOUBLE_EQ(home_push(bare, c),
                   Config::defaults().number(kPush));  // 1: the embedded defaults
  EXPECT_DOUBLE_EQ(home_push(root, c), 0.2);           // 2: the team file
  EXPECT_DOUBLE_EQ(home_push(leaf, c), 0.3);           //    its child over it
  c.merge_file(config);
  EXPECT_DOUBLE_EQ(home_push(leaf, c), 0.4);  // 3: --config over the chain
  c.set("agents.skill_selector.weights.push=0.5");
  EXPECT_DOUBLE_EQ(home_push(leaf, c), 0.5);  // 4: a later --set agents.K over --config
  EXPECT_DOUBLE_EQ(away_push(leaf, c), 0.5);
  c.set("home.agents.skill_selector.weights.push=0.6");
  EXPECT_DOUBLE_EQ(home_push(leaf, c), 0.6);  // 5: one team's value over all of them
  EXPECT_DOUBLE_EQ(away_push(leaf, c), 0.5);
  c.set("agents.skill_selector.weights.push=0.7");  // a both-teams value given after it
  EXPECT_DOUBLE_EQ(home_push(leaf, c), 0.6) << "one team's value wins whatever the order";
  EXPECT_DOUBLE_EQ(away_push(leaf, c), 0.7);
  c.set("home.agents.skill_selector.weights.push=0.65");  // the same scope: the later wins
  EXPECT_DOUBLE_EQ(home_push(leaf, c), 0.65);
}

// Among --config files and --set, the later wins (command order), whatever their kind.
TEST(TeamPrecedence, ConfigFilesThenSetsInOrder) {
  const std::string first =
      write("first.json", R"({"agents": {"skill_selector": {"weights": {"push": 0.3}}}})");
  const std::string second =
      write("second.json", R"({"agents": {"skill_selector": {"weights": {"push": 0.35}}}})");
  Config c = Config::defaults();
  c.merge_file(first);
  c.merge_file(second);
  EXPECT_DOUBLE_EQ(home_push("thesis2013", c), 0.35);
  c.set("agents.skill_selector.weights.push=0.45");
  EXPECT_DOUBLE_EQ(home_push("thesis2013", c), 0.45);
}

}  // namespace
}  // namespace mslsim
