// Teams on the command line (docs/design.md §5b): config dump --team, one team's --set and
// --param, every result and log header naming both teams, bad scopes refused with exit 2.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "matches/config/config.h"
#include "tests/tools/cli_runner.h"

namespace mslsim::testing {
namespace {

using nlohmann::json;

bool contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

json dump(const std::string& args) {
  const auto r = run_mslsim("config dump " + args);
  EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
  return r.exit_code == 0 ? json::parse(r.out) : json();
}

TEST(CliTeams, ConfigDumpTeamPrintsItsResolvedAgents) {
  const json thesis = dump("--team thesis2013");
  ASSERT_EQ(thesis.size(), 1u) << "only agents.*";
  ASSERT_TRUE(thesis.contains("agents"));
  EXPECT_DOUBLE_EQ(thesis["agents"]["push"]["poi_min_dist"].get<double>(),
                   1.2);  // the preset's own value
  const json rigid = dump("--team rigid_planner");
  EXPECT_EQ(rigid["agents"]["model"]["impact"], "rigid");
  EXPECT_EQ(rigid["agents"]["motion"]["planner"], "time_velocity");
  // --set agents.K applies to the team shown; a file works as a preset does.
  const std::string file = tmp_path("dump_team.json");
  std::ofstream(file)
      << R"({"name": "f", "extends": "thesis2013", "parameters": {"skill_selector": {"weights": {"lob": 0.3}}}})";
  const json f = dump("--team " + file + " --set agents.skill_selector.weights.dribble=0.7");
  EXPECT_DOUBLE_EQ(f["agents"]["skill_selector"]["weights"]["lob"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(f["agents"]["skill_selector"]["weights"]["dribble"].get<double>(), 0.7);
  EXPECT_EQ(f["agents"]["push"], thesis["agents"]["push"]);
  auto r = run_mslsim("config dump --team nobody");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "nobody")) << r.err;
  r = run_mslsim("config dump --team thesis2013 --set home.agents.skill_selector.weights.push=1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "home.agents")) << r.err;
}

// Plain `config dump` is the world and the default team: what --home plays when none is given.
TEST(CliTeams, ConfigDumpIsTheWorldAndTheDefaultTeam) {
  json all = dump("");
  const json team = dump("--team thesis2013");
  EXPECT_EQ(all["agents"], team["agents"]);
  EXPECT_EQ(all, Config::defaults().to_json())
      << "the default team's values are the embedded defaults";
  json world = Config::defaults().to_json();
  all.erase("agents");
  world.erase("agents");
  EXPECT_EQ(all, world);
  // One team's values are shown under it.
  const json scoped = dump("--set away.agents.model.impact=rigid");
  EXPECT_EQ(scoped["away"]["agents"]["model"]["impact"], "rigid");
  EXPECT_EQ(scoped["agents"], team["agents"]);
}

TEST(CliTeams, BadScopesAreExitTwoNamingThem) {
  const std::pair<const char*, const char*> cases[] = {
      {"config dump --set hme.agents.model.impact=rigid", "unknown team 'hme'"},
      {"corners --episodes 1 --set home.ball.bdf=-1", "only agents.* keys belong to one team"},
      {"match --set away.agents.model.imp=rigid", "away.agents.model.imp"},
      {"sweep --episodes 1 --param visitors.agents.skill_selector.weights.push=1,2",
       "unknown team 'visitors'"},
      {"sweep --episodes 1 --param home.agents.skill_selector.weights.psh=1,2",
       "home.agents.skill_selector.weights.psh"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = run_mslsim(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_TRUE(contains(r.err, message)) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
}

TEST(CliTeams, ResultsAndLogHeadersNameBothTeams) {
  const auto r = run_mslsim(
      "corners --episodes 1 --strategy handle --threads 1 --quiet --home rigid_planner --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["teams"]["home"]["name"], "rigid_planner");
  EXPECT_EQ(j["teams"]["home"]["origin"], "rigid_planner");
  EXPECT_EQ(j["teams"]["away"]["name"], "thesis2013");
  EXPECT_EQ(j["teams"]["away"]["extends"], json::array());
  for (const char* side : {"home", "away"})
    EXPECT_EQ(j["teams"][side]["config_hash"].get<std::string>().size(), 16u);
  EXPECT_NE(j["teams"]["home"]["config_hash"], j["teams"]["away"]["config_hash"]);
  const auto plain =
      run_mslsim("corners --episodes 1 --strategy handle --threads 1 --quiet --json -");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_NE(json::parse(plain.out)["config_hash"], j["config_hash"])
      << "another home team, another run";
  // A display-only key changes no hash.
  const auto shown = run_mslsim(
      "corners --episodes 1 --strategy handle --threads 1 --quiet --json - "
      "--set corner.progress_interval=60");
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  EXPECT_EQ(json::parse(shown.out)["config_hash"], json::parse(plain.out)["config_hash"]);

  const std::string log = tmp_path("teams_match.log");
  const auto m =
      run_mslsim("match --half-duration 1 --away push_averse --log " + log + " --json -");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  std::ifstream in(log);
  std::string line;
  std::getline(in, line);
  const json header = json::parse(line);
  EXPECT_EQ(header["teams"]["home"]["name"], "thesis2013");
  EXPECT_EQ(header["teams"]["away"]["name"], "push_averse");
  EXPECT_EQ(header["teams"], json::parse(m.out)["teams"]);
}

}  // namespace
}  // namespace mslsim::testing
