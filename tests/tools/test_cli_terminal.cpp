// What the terminal shows (the tables and summaries of the commands): the match summary names
// home and away and rounds its seconds, p-values never read 0.0000, a page's size is in KB where
// MB would read 0, `bench` prints a table and its JSON only with --json, tables name both teams,
// and contradicting settings are refused naming both keys.
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"

namespace mslsim::testing {
namespace {

bool contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

TEST(CliTerminal, TheMatchSummaryNamesHomeAndAwayAndRoundsItsSeconds) {
  const std::string log = tmp_path("terminal_match.log");
  const auto r = run_mslsim(
      "match --home push_averse --away thesis2013 --half-duration 3 --quiet --json - --log " + log);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto r2 = run_mslsim("match --home push_averse --away thesis2013 --half-duration 3");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const auto j = nlohmann::json::parse(r.out);
  // "home push_averse 0 - 0 thesis2013 away  (6.0 s simulated in 0.1 s)"
  const std::string score = std::to_string(j["score"]["home"].get<int>()) + " - " +
                            std::to_string(j["score"]["away"].get<int>());
  EXPECT_TRUE(contains(r2.out, "home push_averse " + score + " thesis2013 away")) << r2.out;
  EXPECT_TRUE(std::regex_search(r2.out, std::regex(R"(\(\d+\.\d s simulated in \d+\.\d s\))")))
      << r2.out;
}

// A lopsided pairing (push against a strategy that never scores on these 40 corners) has a tiny
// exact McNemar p: it prints "< 0.0001", never "0.0000".
TEST(CliTerminal, PValuesNeverReadZero) {
  const auto r = run_mslsim(
      "corners --episodes 40 --threads 2 --strategy push,handle --set agents.kick.shoot_speed=0.5 "
      "--json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(contains(r.err, "p = 0.0000")) << r.err;  // the table went to stderr (--json -)
  const auto j = nlohmann::json::parse(r.out);
  const double p = j["paired"][0]["mcnemar_p"];
  if (p < 1e-4)
    EXPECT_TRUE(contains(r.err, "exact McNemar p < 0.0001")) << r.err;
  else
    EXPECT_TRUE(std::regex_search(r.err, std::regex(R"(exact McNemar p = \d\.\d{4})"))) << r.err;
  EXPECT_TRUE(contains(r.err, "home (attacking): thesis2013, away (defending): thesis2013"))
      << r.err;
}

TEST(CliTerminal, AReplaysSizeIsInKBWhereMBWouldReadZero) {
  const std::string dir = tmp_path("terminal_replay");
  auto r = run_mslsim("corners --episodes 1 --strategy push --quiet --log-dir " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_mslsim("replay " + dir + "/corner_0_push.log -o " + tmp_path("terminal_replay.html"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto size = std::filesystem::file_size(tmp_path("terminal_replay.html"));
  ASSERT_LT(size, 1024u * 1024u) << "a one-corner replay is under a megabyte";
  EXPECT_FALSE(contains(r.err, " 0 MB")) << r.err;
  // Rounded to the nearest KB of 1024 bytes.
  EXPECT_TRUE(contains(r.err, std::to_string((size + 512) / 1024) + " KB)"))
      << r.err << " (" << size << " bytes)";
}

TEST(CliTerminal, BenchPrintsATableAndItsJsonOnlyWhenAsked) {
  const auto r = run_mslsim("bench --only strategy --quick");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(contains(r.out, "{")) << "no JSON without --json: " << r.out;
  EXPECT_FALSE(contains(r.out, "=")) << "no key=value line: " << r.out;
  // A block per part: its name, then one figure a line, names aligned.
  EXPECT_TRUE(contains(r.out, "strategy\n")) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(\n  mufield_grid_us +[0-9.e+-]+\n)")))
      << r.out;
  const auto j = run_mslsim("bench --only strategy --quick --json -");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  EXPECT_TRUE(nlohmann::json::parse(j.out)["strategy"].contains("mufield_grid_us"));
}

TEST(CliTerminal, ContradictingSettingsAreRefusedNamingBothKeys) {
  auto r = run_mslsim(
      "corners --episodes 1 --set home.agents.push.poi_min_dist=1.8 --set "
      "home.agents.push.poi_max_dist=1.0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(
      r.err, "'agents.push.poi_min_dist' = 1.8 m must not exceed 'agents.push.poi_max_dist' = 1 m"))
      << r.err;
  r = run_mslsim("corners --episodes 1 --set agents.defence.area_settle=0.5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "agents.defence.area_settle") &&
              contains(r.err, "agents.defence.area_margin"))
      << r.err;
  // A sweep's grid point: refused before the batch, naming the point.
  r = run_mslsim("sweep --param agents.push.poi_min_dist=0.5,2 --episodes 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "sweep grid point agents.push.poi_min_dist=2")) << r.err;
  EXPECT_FALSE(contains(r.err, "episodes/s")) << "nothing was played: " << r.err;
  // Two keys of one grid point together: each alone is fine.
  r = run_mslsim(
      "sweep --param home.agents.push.poi_max_dist=1.0,2.0 --param "
      "home.agents.push.poi_min_dist=1.5 --episodes 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "home.agents.push.poi_max_dist=1")) << r.err;
}

// A weight sweep's table shows auto's choices on every row.
TEST(CliTerminal, ASweepTableShowsAutosChoices) {
  const auto r = run_mslsim(
      "sweep --param agents.skill_selector.weights.push=0.1,4 --episodes 6 --threads 2 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const auto& row : j["rows"]) {
    std::string chose;
    for (const auto& [skill, n] : row["strategies"]["auto"]["chosen"].items())
      chose += (chose.empty() ? "" : " / ") + skill + " " + std::to_string(n.get<int>());
    EXPECT_TRUE(contains(r.err, "(chose " + chose + ")")) << r.err;
    EXPECT_TRUE(row.contains("choices_differ_from"));
  }
  EXPECT_TRUE(contains(r.err, "home (attacking): thesis2013, away (defending): thesis2013"))
      << r.err;
}

}  // namespace
}  // namespace mslsim::testing
