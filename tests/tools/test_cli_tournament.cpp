// `mslsim tournament` and `mslsim standings` as a user meets them: the result's contract
// fields, and bad input refused with exit 2 naming what was wrong.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"

namespace mslsim::testing {
namespace {

bool contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

TEST(CliTournament, ARoundRobinHasTheContractFields) {
  const std::string out = tmp_path("tournament_small.json");
  const auto r = run_mslsim(
      "tournament --teams thesis2013,push_averse --games 1 --half-duration 2 --quiet --json " +
      out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(out));
  EXPECT_EQ(j["schema"], "mslsim.tournament/1");
  EXPECT_EQ(j["games_total"], 2);
  EXPECT_EQ(j["games_played"], 2);
  ASSERT_EQ(j["standings"].size(), 2u);
  for (const char* key : {"team", "played", "won", "drawn", "lost", "goals_for", "goals_against",
                          "points", "rating", "rating_ci"})
    EXPECT_TRUE(j["standings"][0].contains(key)) << key;
  EXPECT_EQ(j["pairings"].size(), 1u);
  EXPECT_EQ(j["teams"].size(), 2u);
  EXPECT_TRUE(j["kpis"].contains("thesis2013"));
  EXPECT_TRUE(j["timing"].contains("wall_s"));
}

TEST(CliTournament, TheTablesGoToStandardOutputAndTheProgressToStandardError) {
  // As corners and sweep: the tables on stdout, JSON only when asked; with --json -
  // the result is all of stdout and the tables go to stderr.
  const auto r =
      run_mslsim("tournament --teams thesis2013,push_averse --games 1 --half-duration 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The last progress line: all games, their pace and the wall time (an ETA while running).
  EXPECT_TRUE(contains(r.err, "tournament: 2 of 2 games")) << r.err;
  EXPECT_TRUE(contains(r.err, "done in")) << r.err;
  EXPECT_TRUE(contains(r.out, "thesis2013 vs push_averse") ||
              contains(r.out, "push_averse vs thesis2013"))
      << r.out;
  EXPECT_FALSE(contains(r.out, "mslsim.tournament/1")) << "no JSON unless asked";
  const auto j =
      run_mslsim("tournament --teams thesis2013,push_averse --games 1 --half-duration 2 --json -");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  EXPECT_EQ(nlohmann::json::parse(j.out)["schema"], "mslsim.tournament/1");
  EXPECT_TRUE(contains(j.err, "thesis2013 vs push_averse") ||
              contains(j.err, "push_averse vs thesis2013"))
      << j.err;
}

TEST(CliTournament, BadInputIsExitTwoNamingIt) {
  const std::string base = "tournament --half-duration 2 --quiet ";
  struct Case {
    std::string args, named;
  };
  for (const Case& c :
       {Case{"--teams thesis2013,nosuchteam --games 1", "nosuchteam"},
        Case{"--teams thesis2013,push_averse --games 0", "--games"},
        Case{"--teams thesis2013,push_averse --games -2", "--games"},
        Case{"--teams thesis2013,push_averse --games 1.5", "--games"},
        Case{"--teams thesis2013,push_averse --games 1 --vary "
             "agents.skill_selector.weights.puhs=1,2",
             "agents.skill_selector.weights.puhs"},
        Case{"--teams thesis2013,push_averse --games 1 --vary ball.bdf=-0.5,-0.6", "ball.bdf"},
        Case{"--teams thesis2013 --games 1", "two teams"},
        Case{"--teams thesis2013,push_averse --games 1 --vary home.agents.model.e_n=0.6,0.7",
             "home."},
        Case{"--teams thesis2013,push_averse --games 1 --set away.agents.model.e_n=0.6", "away."},
        Case{"--teams thesis2013,push_averse --games 1 --resume", "--ledger"}}) {
    const auto r = run_mslsim(base + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_TRUE(contains(r.err, c.named)) << c.args << ": " << r.err;
  }
}

TEST(CliStandings, AMissingOrForeignLedgerIsExitTwoNamingIt) {
  const auto r = run_mslsim("standings " + tmp_path("no_such.sqlite"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "no_such.sqlite")) << r.err;
  const auto help = run_mslsim("standings --help");
  EXPECT_EQ(help.exit_code, 0);
}

TEST(CliStandings, AFinishedLedgerGivesTheTournamentsStandingsAndACornersLedgerIsRefused) {
  const std::string ledger = tmp_path("standings_cli.sqlite"),
                    corners = tmp_path("standings_corners.sqlite");
  for (const auto& f : {ledger, corners})
    for (const char* suffix : {"", "-wal", "-shm"}) std::remove((f + suffix).c_str());
  const auto t = run_mslsim(
      "tournament --teams thesis2013,push_averse,heading_prediction --games 1 --half-duration 2 "
      "--quiet --ledger " +
      ledger + " --json " + tmp_path("standings_cli_t.json"));
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto s = run_mslsim("standings " + ledger + " --json " + tmp_path("standings_cli_s.json"));
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_TRUE(contains(s.out, "6 games played")) << s.out;
  const auto tj = nlohmann::json::parse(slurp(tmp_path("standings_cli_t.json")));
  const auto sj = nlohmann::json::parse(slurp(tmp_path("standings_cli_s.json")));
  EXPECT_EQ(sj["schema"], "mslsim.standings/1");
  for (const char* block : {"standings", "pairings", "kpis", "teams"})
    EXPECT_EQ(sj[block], tj[block]) << block;
  ASSERT_EQ(
      run_mslsim("corners --episodes 2 --strategy push --quiet --ledger " + corners).exit_code, 0);
  const auto refused = run_mslsim("standings " + corners);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_TRUE(contains(refused.err, corners) && contains(refused.err, "not a tournament"))
      << refused.err;
}

// --log-gz writes the games' logs gzip-compressed (as corners does), each a log that reads back,
// named in index.jsonl; the help names the current log schema.
TEST(CliTournament, LogsCanBeGzippedAndTheHelpNamesTheCurrentSchema) {
  const std::string dir = tmp_path("tournament_gz_logs");
  std::filesystem::remove_all(dir);
  auto r = run_mslsim(
      "tournament --teams thesis2013,push_averse --games 1 --half-duration 2 --quiet --log-dir " +
      dir + " --log-gz");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream index(dir + "/index.jsonl");
  int logs = 0;
  for (std::string line; std::getline(index, line); ++logs) {
    const auto entry = nlohmann::json::parse(line);
    const std::string file = entry["file"];
    EXPECT_TRUE(file.ends_with(".log.gz")) << file;
    std::ifstream in(dir + "/" + file, std::ios::binary);
    unsigned char magic[2] = {0, 0};
    in.read(reinterpret_cast<char*>(magic), 2);
    EXPECT_EQ(magic[0], 0x1f) << file << " is not gzip";
    EXPECT_EQ(magic[1], 0x8b) << file << " is not gzip";
    // It reads back as a log: render draws a frame of it.
    r = run_mslsim("render " + dir + "/" + file + " -o " + tmp_path("tournament_gz.svg"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(logs, 2);
  r = run_mslsim("tournament --teams thesis2013,push_averse --games 1 --log-gz");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--log-gz needs --log-dir")) << r.err;
  r = run_mslsim("tournament --help");
  EXPECT_TRUE(contains(r.out, "mslsim.log/2")) << r.out;
  EXPECT_FALSE(contains(r.out, "mslsim.log/1")) << r.out;
  EXPECT_TRUE(contains(r.out, "--log-gz")) << r.out;
}

// A --vary grid point that breaks a relation between two keys is refused before the first game,
// naming the point and both keys.
TEST(CliTournament, AGridPointThatBreaksARuleIsRefusedBeforeTheBatch) {
  const auto r = run_mslsim(
      "tournament --teams thesis2013,push_averse --games 1 --half-duration 2 "
      "--vary agents.push.poi_min_dist=0.5,3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--vary grid point agents.push.poi_min_dist=3")) << r.err;
  EXPECT_TRUE(contains(r.err, "'agents.push.poi_max_dist'")) << r.err;
  EXPECT_FALSE(contains(r.err, "games")) << "refused before any game: " << r.err;
}

}  // namespace
}  // namespace mslsim::testing
