// The streamed corner statistics (matches/corners/corner_tally.h, `corners --no-episodes`): over
// many seeded random batches of records given in a random order, the tally's blocks equal those
// of corner_statistics over the records held in piece order (the second method); a situation
// is dropped once whole; a real batch with a ledger gives the default result less its episode
// lists; the streamed table has the bytes of the table written at the end.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "matches/batch/batch_ledger.h"
#include "matches/corners/corner_batch.h"
#include "matches/corners/corner_episode_csv.h"
#include "matches/corners/corner_outcome.h"
#include "matches/corners/corner_results.h"
#include "matches/corners/corner_tally.h"
#include "tests/matches/corner_test_requests.h"

namespace mslsim {
namespace {

using nlohmann::json;

struct Batch {
  std::vector<std::string> strategies;
  int draws = 1;
  std::vector<json> records;  // piece order: episode, draw, strategy
};

// A batch of made-up records: outcomes, times, choices and decisions drawn at random, with
// goals rare or common, so that ties of the cross-fitted halves happen.
Batch random_batch(std::mt19937_64& rng) {
  Batch b;
  const std::vector<std::vector<std::string>> sets = {
      {"push", "handle", "auto"}, {"push", "handle"}, {"auto"}, {"handle", "auto", "push"}};
  b.strategies = sets[std::uniform_int_distribution<std::size_t>(0, sets.size() - 1)(rng)];
  b.draws = std::uniform_int_distribution<int>(1, 4)(rng);
  const int episodes = std::uniform_int_distribution<int>(1, 12)(rng);
  const double p_goal = std::uniform_real_distribution<double>(0.05, 0.9)(rng);
  const char* choices[] = {"push", "pass", "none"};
  for (int k = 0; k < episodes; ++k)
    for (int d = 0; d < b.draws; ++d)
      for (const auto& s : b.strategies) {
        const bool goal = std::bernoulli_distribution(p_goal)(rng);
        const auto other = static_cast<CornerOutcome>(
            std::uniform_int_distribution<int>(1, kCornerOutcomeCount - 1)(rng));
        const std::string outcome = goal ? "goal"
                                    : std::string(to_string(other)) == "goal"
                                        ? "saved"
                                        : std::string(to_string(other));
        const std::string chosen = choices[std::uniform_int_distribution<int>(0, 2)(rng)];
        json e = {{"episode", k},
                  {"draw", d},
                  {"strategy", s},
                  {"outcome", outcome},
                  {"time_to_goal_s",
                   goal ? json(std::uniform_real_distribution<double>(0.5, 9.0)(rng)) : json()},
                  {"chosen", chosen},
                  {"simulated_s", 3.0}};
        if (std::bernoulli_distribution(0.8)(rng))
          e["decision"] = {{"chosen", chosen},
                           {"free_choice", choices[std::uniform_int_distribution<int>(0, 1)(rng)]},
                           {"features", {{"gap", 0.25 * k}}}};
        b.records.push_back(std::move(e));
      }
  return b;
}

json held_statistics(const Batch& b) {
  json s = corner_statistics(json(b.records), b.strategies);
  s.erase("situations");
  return s;
}

TEST(CornerTally, EqualsTheHeldStatisticsInAnyArrivalOrder) {
  std::mt19937_64 rng(20261224);
  for (int trial = 0; trial < 300; ++trial) {
    const Batch b = random_batch(rng);
    std::vector<std::size_t> order(b.records.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    CornerTally tally(b.strategies, b.draws);
    for (std::size_t i : order) tally.add(static_cast<std::int64_t>(i), b.records[i]);
    EXPECT_EQ(tally.pending_situations(), 0u) << "trial " << trial;
    EXPECT_EQ(tally.records(), static_cast<std::int64_t>(b.records.size()));
    EXPECT_DOUBLE_EQ(tally.simulated_s(), 3.0 * static_cast<double>(b.records.size()));
    ASSERT_EQ(tally.statistics().dump(), held_statistics(b).dump()) << "trial " << trial;
  }
}

TEST(CornerTally, HoldsASituationOnlyUntilItIsWhole) {
  std::mt19937_64 rng(7);
  Batch b;
  do b = random_batch(rng);
  while (b.strategies.size() < 3 || b.records.size() < 12);
  CornerTally tally(b.strategies, b.draws);
  const std::size_t per_situation = b.strategies.size() * static_cast<std::size_t>(b.draws);
  for (std::size_t i = 0; i < b.records.size(); ++i) {
    tally.add(static_cast<std::int64_t>(i), b.records[i]);
    // In piece order at most the situation being filled waits.
    EXPECT_EQ(tally.pending_situations(), (i + 1) % per_situation == 0 ? 0u : 1u);
  }
}

TEST(CornerTally, APartialBatchPairsWhatBothPlayed) {
  std::mt19937_64 rng(99);
  Batch b;
  do b = random_batch(rng);
  while (b.strategies.size() < 3 || b.records.size() < 12);
  b.records.pop_back();  // the last situation lacks one record
  CornerTally tally(b.strategies, b.draws);
  for (std::size_t i = 0; i < b.records.size(); ++i)
    tally.add(static_cast<std::int64_t>(i), b.records[i]);
  EXPECT_EQ(tally.pending_situations(), 1u);
  EXPECT_EQ(tally.statistics().dump(), held_statistics(b).dump());
}

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CornerTally, TheStreamedTableHasTheBytesOfTheTableWrittenAtTheEnd) {
  std::mt19937_64 rng(5);
  const Batch b = random_batch(rng);
  const std::filesystem::path dir = std::filesystem::path(MSLSIM_TEST_TMPDIR) / "tally_csv";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_corner_csv((dir / "held.csv").string(), json(b.records), "--table");
  std::vector<std::size_t> order(b.records.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  {
    CornerCsvStream stream((dir / "streamed.csv").string(), "--table");
    for (std::size_t i : order) stream.add(static_cast<std::int64_t>(i), b.records[i]);
    EXPECT_EQ(stream.waiting(), 0u);
    stream.commit();
  }
  EXPECT_EQ(file_text(dir / "streamed.csv"), file_text(dir / "held.csv"));
  {  // a batch that stops: nothing under the name, no temporary left
    CornerCsvStream stream((dir / "stopped.csv").string(), "--table");
    stream.add(1, b.records.front());
    EXPECT_EQ(stream.waiting(), 1u);  // waits for piece 0
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "stopped.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "stopped.csv.tmp"));
}

TEST(CornerTally, ABatchWithoutEpisodesIsTheDefaultResultLessItsEpisodeLists) {
  CornerRequest req = testing::small_corner_request(4);
  req.draws = 2;
  req.threads = 2;
  const json held = run_corners(req);
  const std::filesystem::path ledger_path =
      std::filesystem::path(MSLSIM_TEST_TMPDIR) / "tally_batch.ledger";
  std::filesystem::remove(ledger_path);
  req.episode_results = false;
  const LedgerOptions ledger{ledger_path.string(), false, {}};
  const json streamed = run_corners(req, &ledger);
  json expected = testing::without_timing(held);
  expected.erase("episode_results");
  expected.erase("situations");
  EXPECT_EQ(testing::without_timing(streamed).dump(), expected.dump());
  // The ledger holds every episode, as the held result lists them (without simulated_s).
  const LedgerSnapshot snap = read_ledger(ledger_path.string());
  ASSERT_EQ(snap.records.size(), held["episode_results"].size());
  std::size_t i = 0;
  for (const auto& [piece, record] : snap.records) {
    json r = record;
    r.erase("simulated_s");
    EXPECT_EQ(r, held["episode_results"][i++]) << "piece " << piece;
  }
  // Resumed from a finished ledger: the stored result; mixing with a default run is refused.
  const LedgerOptions resume{ledger_path.string(), true, {}};
  EXPECT_EQ(testing::without_timing(run_corners(req, &resume)).dump(), expected.dump());
  req.episode_results = true;
  EXPECT_THROW(run_corners(req, &resume), InputError);
}

}  // namespace
}  // namespace mslsim
