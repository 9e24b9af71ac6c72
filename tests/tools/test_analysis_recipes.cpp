// The jq recipes of docs/analysis.md, run as the page writes them on freshly made logs (a match
// with pushes and goals, a small corner batch with --log-gz), and their answers checked against
// the result JSON that the same runs wrote: pushes started, touched and scored per team, the
// goals and where the ball crossed the line, goals per strategy. Without jq the tests skip, except
// in CI (CI set), where jq is installed (.ci/run, tools/run) and its absence is a failure.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"

namespace mslsim {
namespace {

using nlohmann::json;
using testing::run_mslsim;
using testing::slurp;
using testing::tmp_path;

// name -> the shell command of each "<!-- recipe: name -->" block of a page of the repository.
std::map<std::string, std::string> recipes_of(const std::string& page_path) {
  const std::string page = slurp(std::string(MSLSIM_SOURCE_DIR) + "/" + page_path);
  std::map<std::string, std::string> out;
  const std::regex block(R"(<!-- recipe: ([a-z_]+) -->\n```sh\n([\s\S]*?)\n```)");
  for (std::sregex_iterator it(page.begin(), page.end(), block), end; it != end; ++it)
    out[(*it)[1]] = (*it)[2];
  return out;
}
std::map<std::string, std::string> recipes() { return recipes_of("docs/analysis.md"); }

// The README shows one of the page's recipes and links the rest: the one it shows is the page's,
// word for word, so that the tests below run the README's too.
TEST(AnalysisRecipesInTheReadme, ShowsOneOfThePagesRecipesWordForWord) {
  const auto page = recipes(), readme = recipes_of("README.md");
  ASSERT_EQ(readme.size(), 1u)
      << "README.md shows one recipe and links docs/analysis.md for the rest";
  const auto& [name, command] = *readme.begin();
  ASSERT_TRUE(page.count(name)) << "README.md's recipe " << name << " is not in docs/analysis.md";
  EXPECT_EQ(command, page.at(name))
      << "README.md's recipe " << name << " differs from docs/analysis.md's";
  EXPECT_NE(slurp(std::string(MSLSIM_SOURCE_DIR) + "/README.md").find("](docs/analysis.md)"),
            std::string::npos)
      << "README.md links docs/analysis.md";
}

// Runs `command` with the shell in `dir`; its standard output.
std::string shell(const std::string& dir, const std::string& command) {
  // Named after the running test: ctest runs the tests of this file side by side.
  const std::string tag = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string script = tmp_path(tag + "_recipe.sh"), output = tmp_path(tag + "_recipe.txt");
  std::ofstream(script) << "cd '" << dir << "' && " << command << "\n";
  const int status = std::system(("sh " + script + " > " + output).c_str());
  EXPECT_EQ(status, 0) << command;
  return slurp(output);
}

std::vector<json> json_lines(const std::string& text) {
  std::vector<json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(json::parse(line));
  return out;
}

// {"team": .., key: n} entries -> team -> n (a team without any: 0).
std::map<std::string, int> per_team(const json& list, const std::string& key) {
  std::map<std::string, int> out{{"home", 0}, {"away", 0}};
  for (const auto& e : list) out[e["team"].get<std::string>()] = e[key].get<int>();
  return out;
}

class AnalysisRecipes : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v jq > /dev/null 2>&1") != 0) {
      if (std::getenv("CI")) FAIL() << "jq is missing in CI (.ci/run installs it)";
      GTEST_SKIP() << "jq is not installed (apt-get install jq): the recipes cannot run";
    }
    r_ = recipes();
    for (const char* name :
         {"pushes", "started", "scored", "goals", "corner_index", "corner_pushes", "corner_goals"})
      ASSERT_TRUE(r_.count(name)) << "docs/analysis.md has no recipe " << name;
  }
  std::map<std::string, std::string> r_;
};

TEST_F(AnalysisRecipes, MatchPushesGoalsAndWhereTheBallWasAreTheResults) {
  const std::string dir = tmp_path("recipes_match");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // Seed 1's two minutes hold a push that scored (the home team's) and pushes of both teams.
  const auto run = run_mslsim("match --half-duration 60 --seed 1 --log " + dir +
                              "/match.log.gz --json " + dir + "/match.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json result = json::parse(slurp(dir + "/match.json"));
  const auto touched = per_team(json::parse(shell(dir, r_["pushes"])), "pushes");
  const auto started = per_team(json::parse(shell(dir, r_["started"])), "started");
  std::map<std::string, int> scored{{"home", 0}, {"away", 0}};
  for (const auto& s : json::parse(shell(dir, r_["scored"])))
    ++scored[s["team"].get<std::string>()];
  for (const char* team : {"home", "away"}) {
    EXPECT_EQ(touched.at(team), result["pushes"][team]["touched"].get<int>()) << team;
    EXPECT_EQ(started.at(team), result["pushes"][team]["started"].get<int>()) << team;
    EXPECT_EQ(scored.at(team), result["pushes"][team]["scored"].get<int>()) << team;
  }
  int all_scored = 0;
  for (const auto& [team, n] : scored) all_scored += n;
  EXPECT_GT(all_scored, 0) << "the case needs a push that scored";
  const auto goals = json_lines(shell(dir, r_["goals"]));
  ASSERT_EQ(goals.size(), result["goals"].size());
  ASSERT_FALSE(goals.empty());
  for (std::size_t i = 0; i < goals.size(); ++i)
    for (const char* key : {"t", "team", "valid", "own_goal", "scorer", "x", "y", "z"})
      EXPECT_EQ(goals[i][key], result["goals"][i][key]) << key << " of goal " << i;
}

TEST_F(AnalysisRecipes, CornerBatchGoalsPerStrategyAndPushGoals) {
  const std::string dir = tmp_path("recipes_corners");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto run = run_mslsim("corners --episodes 12 --seed 1 --threads 2 --quiet --log-dir " +
                              dir + "/corners --log-gz --json " + dir + "/corners.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json result = json::parse(slurp(dir + "/corners.json"));
  const json index = json::parse(shell(dir, r_["corner_index"]));
  ASSERT_EQ(index.size(), result["strategies"].size());
  for (const auto& s : index) {
    const json& stats = result["strategies"][s["strategy"].get<std::string>()];
    EXPECT_EQ(s["episodes"], stats["episodes"]) << s.dump();
    EXPECT_EQ(s["goals"], stats["goals"]) << s.dump();
  }
  const int push_goals = result["strategies"]["push"]["goals"];
  ASSERT_GT(push_goals, 0) << "the case needs a push goal";
  const json pushes = json::parse(shell(dir, r_["corner_pushes"]));
  EXPECT_EQ(pushes["logs"], result["strategies"]["push"]["episodes"]);
  EXPECT_LE(pushes["scored"].get<int>(), push_goals);
  EXPECT_GE(pushes["pushes"].get<int>(), pushes["scored"].get<int>());
  // Every goal episode of the push strategy is listed, on the goal line.
  std::set<int> listed, goal_episodes;
  for (const auto& g : json_lines(shell(dir, r_["corner_goals"]))) {
    listed.insert(g["episode"].get<int>());
    EXPECT_DOUBLE_EQ(std::abs(g["y"].get<double>()), 11.0) << g.dump();  // msl2024: 22 m long
  }
  for (const auto& e : result["episode_results"])
    if (e["strategy"] == "push" && e["outcome"] == "goal")
      goal_episodes.insert(e["episode"].get<int>());
  for (int k : goal_episodes) EXPECT_TRUE(listed.count(k)) << "episode " << k;
}

}  // namespace
}  // namespace mslsim
