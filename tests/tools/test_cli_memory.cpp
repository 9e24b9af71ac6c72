// Memory flat in the episodes and games, as a user meets it (docs/corners.md and
// docs/tournament.md "Memory"): `corners --no-episodes` writes the same table as the default run
// and a result without its episode lists, refuses to lose the episodes (no --ledger, no --table)
// and --log-dir; `tournament --no-games` the same standings without game_results, refusing to run
// without --ledger or with --log-dir; `bench --only memory` reports each batch's growth and the
// slopes.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"

namespace mslsim::testing {
namespace {

using nlohmann::json;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CliMemory, NoEpisodesWritesTheSameTableAndTheResultWithoutItsLists) {
  const std::string run = "corners --episodes 3 --draws 2 --threads 2 --quiet --seed 4 ";
  const std::string held = tmp_path("memory_held.json"), held_csv = tmp_path("memory_held.csv");
  const std::string flat = tmp_path("memory_flat.json"), flat_csv = tmp_path("memory_flat.csv");
  ASSERT_EQ(run_mslsim(run + "--table " + held_csv + " --json " + held).exit_code, 0);
  const auto r = run_mslsim(run + "--no-episodes --table " + flat_csv + " --json " + flat);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(flat_csv), slurp(held_csv)) << "the table streamed has the same bytes";
  EXPECT_FALSE(std::filesystem::exists(flat_csv + ".tmp"));
  json a = json::parse(slurp(held)), b = json::parse(slurp(flat));
  EXPECT_FALSE(b.contains("episode_results") || b.contains("situations"));
  for (json* j : {&a, &b}) {
    j->erase("timing");
    j->erase("episode_results");
    j->erase("situations");
  }
  EXPECT_EQ(a, b) << "the same statistics";
  // merge refuses it, naming why.
  const auto m = run_mslsim("merge " + flat);
  EXPECT_EQ(m.exit_code, 2);
  EXPECT_TRUE(contains(m.err, "--no-episodes")) << m.err;
}

TEST(CliMemory, NoEpisodesRefusesToLoseTheEpisodes) {
  auto r = run_mslsim("corners --episodes 2 --quiet --no-episodes");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--no-episodes needs --ledger or --table")) << r.err;
  const std::string ledger = tmp_path("memory_logdir.sqlite");
  std::filesystem::remove(ledger);
  r = run_mslsim("corners --episodes 2 --quiet --no-episodes --ledger " + ledger + " --log-dir " +
                 tmp_path("memory_logs"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--no-episodes with --log-dir")) << r.err;
}

TEST(CliMemory, NoGamesWritesTheSameStandingsAndRefusesToLoseTheGames) {
  const std::string run =
      "tournament --teams thesis2013,push_averse --games 2 --half-duration 2 --threads 2 --quiet ";
  const std::string held = tmp_path("memory_t_held.json"), flat = tmp_path("memory_t_flat.json");
  const std::string ledger = tmp_path("memory_t.sqlite");
  std::filesystem::remove(ledger);
  ASSERT_EQ(run_mslsim(run + "--json " + held).exit_code, 0);
  auto r = run_mslsim(run + "--no-games --ledger " + ledger + " --json " + flat);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json a = json::parse(slurp(held)), b = json::parse(slurp(flat));
  EXPECT_FALSE(b.contains("game_results"));
  EXPECT_EQ(a["game_results"].size(), 4u);
  for (json* j : {&a, &b}) {
    j->erase("timing");
    j->erase("game_results");
  }
  EXPECT_EQ(a, b) << "the same standings, pairings, KPIs and ratings";

  r = run_mslsim(run + "--no-games");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--no-games needs --ledger")) << r.err;
  const std::string other = tmp_path("memory_t_logdir.sqlite");
  std::filesystem::remove(other);
  r = run_mslsim(run + "--no-games --ledger " + other + " --log-dir " + tmp_path("memory_t_logs"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--no-games with --log-dir")) << r.err;
}

TEST(CliMemory, BenchMemoryReportsEachBatchAndTheSlopes) {
  const std::string path = tmp_path("bench_memory.json");
  const auto r = run_mslsim(
      "bench --only memory --memory-situations 2,4,6 --memory-games 1,2,3 --memory-half-duration 2 "
      "--json " +
      path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = json::parse(slurp(path))["memory"];
  ASSERT_EQ(m["streamed"]["runs"].size(), 3u);
  ASSERT_EQ(m["held"]["runs"].size(), 2u) << "held at the first two sizes only";
  EXPECT_EQ(m["streamed"]["runs"][2]["episodes"], 18) << "6 situations x 3 strategies";
  EXPECT_TRUE(m["streamed"]["slope_bytes_per_episode"].is_number());
  const json& t = m["tournament"];
  ASSERT_EQ(t["streamed"]["runs"].size(), 3u);
  ASSERT_EQ(t["held"]["runs"].size(), 2u);
  EXPECT_EQ(t["streamed"]["runs"][2]["games"], 6) << "3 games of each ordered pair of two teams";
  EXPECT_TRUE(t["streamed"]["slope_bytes_per_game"].is_number());
  EXPECT_EQ(run_mslsim("bench --only memory --memory-situations 5").exit_code, 2);
  EXPECT_EQ(run_mslsim("bench --only memory --memory-games 5").exit_code, 2);
}

}  // namespace
}  // namespace mslsim::testing
