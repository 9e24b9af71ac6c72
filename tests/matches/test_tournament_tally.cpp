// The streamed tournament (matches/tournament/tournament_tally.h, `tournament --no-games`): the
// standings gathered as records arrive, in any order, equal bit for bit those of every record held
// (tournament_standings), over random tournaments of synthetic games with failures and fractional
// KPIs; a round is dropped once folded; a real streamed tournament equals the held one without its
// game_results, stopped and resumed from its ledger or not.
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "matches/tournament/tournament.h"
#include "matches/tournament/tournament_standings.h"
#include "matches/tournament/tournament_tally.h"

namespace mslsim {
namespace {

using nlohmann::json;

// A round robin's records in piece order: round k holds every ordered pair once (any order within
// it, as pieces do), goals 0-4, fractional KPIs whose sums depend on their order, some failures.
std::vector<json> synthetic_games(const std::vector<std::string>& teams, int rounds,
                                  std::mt19937_64& rng) {
  std::uniform_int_distribution<int> goals(0, 4);
  std::uniform_real_distribution<double> share(0.0, 100.0);
  std::bernoulli_distribution fails(0.08);
  std::vector<json> records;
  for (int k = 0; k < rounds; ++k) {
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t h = 0; h < teams.size(); ++h)
      for (std::size_t a = 0; a < teams.size(); ++a)
        if (h != a) pairs.emplace_back(h, a);
    std::shuffle(pairs.begin(), pairs.end(), rng);
    for (const auto& [h, a] : pairs) {
      json g = {{"home", teams[h]}, {"away", teams[a]}, {"game", k}, {"seed", rng() >> 11}};
      if (fails(rng)) {
        g["failure"] = "a plugin crashed";
      } else {
        g["home_goals"] = goals(rng);
        g["away_goals"] = goals(rng);
        g["kpi"] = {{"home", {{"possession_s", share(rng)}, {"shots", goals(rng)}}},
                    {"away", {{"possession_s", share(rng)}, {"shots", goals(rng)}}}};
      }
      g["simulated_s"] = 8.0;
      records.push_back(std::move(g));
    }
  }
  return records;
}

TEST(TournamentTally, RecordsInAnyOrderGiveTheHeldStandingsBitForBit) {
  std::mt19937_64 rng(2026);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 4);
    std::vector<std::string> teams;
    for (int i = 0; i < n; ++i)
      teams.push_back(std::string(1, static_cast<char>('e' - i)) + "team");
    const int rounds = 1 + static_cast<int>(rng() % 6);
    const std::vector<json> records = synthetic_games(teams, rounds, rng);
    const json held = tournament_standings(teams, records, 1.0);

    // Arrival: shuffled within a window, as threads and ranks finish pieces out of order.
    std::vector<std::size_t> order(records.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    const std::size_t window = 1 + rng() % 7;
    for (std::size_t i = 0; i < order.size(); i += window)
      std::shuffle(order.begin() + static_cast<std::ptrdiff_t>(i),
                   order.begin() + static_cast<std::ptrdiff_t>(std::min(order.size(), i + window)),
                   rng);
    TournamentTally tally(teams, static_cast<std::int64_t>(n * (n - 1)), 1.0);
    for (std::size_t i : order) tally.add(static_cast<std::int64_t>(i), records[i]);
    EXPECT_EQ(tally.standings().dump(), held.dump()) << "trial " << trial;
    EXPECT_EQ(tally.records(), static_cast<std::int64_t>(records.size()));
    EXPECT_EQ(tally.pending(), 0U) << "every round complete, every round folded";
    EXPECT_DOUBLE_EQ(tally.simulated_s(), 8.0 * static_cast<double>(records.size()));
  }
}

TEST(TournamentTally, ARoundIsHeldUntilItAndEveryEarlierOneHaveArrived) {
  std::mt19937_64 rng(7);
  const std::vector<std::string> teams = {"a", "b", "c"};  // 6 games a round
  const std::vector<json> records = synthetic_games(teams, 3, rng);
  TournamentTally tally(teams, 6, 1.0);
  for (std::int64_t p = 6; p < 12; ++p) tally.add(p, records[static_cast<std::size_t>(p)]);
  EXPECT_EQ(tally.pending(), 6U) << "round 1 waits for round 0";
  for (std::int64_t p = 0; p < 5; ++p) tally.add(p, records[static_cast<std::size_t>(p)]);
  EXPECT_EQ(tally.pending(), 11U);
  // Before the last game of round 0: the standings of what has arrived, as if held.
  std::vector<json> arrived(records.begin(), records.begin() + 12);
  arrived[5] = nullptr;
  EXPECT_EQ(tally.standings().dump(), tournament_standings(teams, arrived, 1.0).dump());
  tally.add(5, records[5]);
  EXPECT_EQ(tally.pending(), 0U) << "rounds 0 and 1 folded and dropped";
  tally.add(12, records[12]);
  EXPECT_EQ(tally.pending(), 1U);
}

TEST(TournamentTally, TheResumedLedgersRecordsAreNotThisRunsPace) {
  std::mt19937_64 rng(3);
  const std::vector<std::string> teams = {"a", "b"};
  const std::vector<json> records = synthetic_games(teams, 2, rng);
  TournamentTally tally(teams, 2, 1.0);
  tally.add(0, records[0]);
  tally.add(1, records[1]);
  tally.mark_resumed();
  tally.add(2, records[2]);
  EXPECT_DOUBLE_EQ(tally.simulated_s(), 24.0);
  EXPECT_DOUBLE_EQ(tally.simulated_here_s(), 8.0);
}

json without(json r, const char* key) {
  r.erase(key);
  return r;
}

TEST(TournamentTally, AStreamedTournamentIsTheHeldOneWithoutItsGames) {
  TournamentRequest req;
  req.config = Config::defaults();
  req.config.set_value("referee.half_duration", 4.0, "test");
  req.seed = 23;
  req.teams = {"thesis2013", "push_averse", "modern"};
  req.games = 2;
  req.threads = 2;
  const json held = run_tournament(req);
  ASSERT_EQ(held["game_results"].size(), 12U);

  TournamentRequest streamed = req;
  streamed.game_results = false;
  for (int stop_after : {12, 0, 5}) {
    const std::string path = std::string(MSLSIM_TEST_TMPDIR) + "/tournament_tally_" +
                             std::to_string(stop_after) + ".sqlite";
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    std::atomic<int> asked{0};
    const LedgerOptions first{path, false, [&] { return asked++ >= stop_after; }};
    json result;
    try {
      result = run_tournament(streamed, &first);
      EXPECT_EQ(stop_after, 12) << "ran to the end although asked to stop";
    } catch (const BatchStopped& e) {
      EXPECT_EQ(e.recorded, stop_after);
      const LedgerOptions resume{path, true, nullptr};
      result = run_tournament(streamed, &resume);
      EXPECT_EQ(result["timing"]["pieces_from_ledger"], stop_after);
    }
    EXPECT_FALSE(result.contains("game_results"));
    EXPECT_EQ(without(result, "timing"), without(without(held, "timing"), "game_results"))
        << "stopped after " << stop_after;
  }
}

}  // namespace
}  // namespace mslsim
