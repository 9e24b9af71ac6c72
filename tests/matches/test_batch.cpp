// The batch runner in one process (matches/batch/batch.h): records in index order whatever the
// threads, `finished` once per piece and never two at once, pieces done before not played again, a
// stop that hands out no more pieces, a piece's exception rethrown. Ranks: test_batch_ranks.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include "matches/batch/batch.h"
#include "tests/matches/toy_pieces.h"

namespace mslsim {
namespace {

using nlohmann::json;
using testing::play_toy;
using testing::toy_record;

TEST(Batch, RecordsComeInIndexOrderWhateverTheThreads) {
  for (int threads : {1, 2, 4}) {
    const BatchOutcome out = run_batch(50, play_toy, threads);
    EXPECT_TRUE(out.complete);
    EXPECT_TRUE(out.root);
    EXPECT_EQ(out.played, 50);
    ASSERT_EQ(out.records.size(), 50u);
    for (std::int64_t i = 0; i < 50; ++i)
      EXPECT_EQ(out.records[static_cast<std::size_t>(i)], toy_record(i));
    EXPECT_EQ(batch_timing(out), json({{"ranks", 1}}));
  }
}

TEST(Batch, FinishedIsCalledOncePerPieceNeverTwoAtOnce) {
  std::atomic<int> inside{0};
  std::multiset<std::int64_t> seen;
  BatchHooks hooks;
  hooks.finished = [&](std::int64_t i, const json& record) {
    EXPECT_EQ(++inside, 1) << "two finished calls at once";
    EXPECT_EQ(record, toy_record(i));
    seen.insert(i);
    --inside;
  };
  run_batch(40, play_toy, 2, {}, hooks);
  EXPECT_EQ(seen.size(), 40u);
  for (std::int64_t i = 0; i < 40; ++i) EXPECT_EQ(seen.count(i), 1u);
}

TEST(Batch, PiecesDoneBeforeAreNotPlayedAgain) {
  std::map<std::int64_t, json> done{{1, toy_record(1)}, {7, toy_record(7)}};
  std::atomic<int> plays{0};
  const BatchOutcome out = run_batch(
      10,
      [&](std::int64_t i) {
        ++plays;
        EXPECT_FALSE(done.count(i)) << i;
        return play_toy(i);
      },
      2, done);
  EXPECT_TRUE(out.complete);
  EXPECT_EQ(out.played, 8);
  EXPECT_EQ(plays, 8);
  for (std::int64_t i = 0; i < 10; ++i)
    EXPECT_EQ(out.records[static_cast<std::size_t>(i)], toy_record(i));
}

TEST(Batch, AStopHandsOutNoMorePieces) {
  std::atomic<int> polls{0};
  BatchHooks hooks;
  hooks.stop_requested = [&] { return ++polls > 6; };
  const BatchOutcome out = run_batch(30, play_toy, 2, {}, hooks);
  EXPECT_FALSE(out.complete);
  EXPECT_EQ(out.played, 6);
  int records = 0;
  for (const auto& r : out.records) records += r.is_null() ? 0 : 1;
  EXPECT_EQ(records, 6);
}

// Records streamed away (keep_records false, a --no-episodes batch): every piece not done before
// reaches `finished` exactly once, on one thread, with its own record; on one lane in index
// order; the outcome holds no records and is complete. Over random sets of pieces done before
// (a resumed ledger), against a plain count of what was left.
TEST(Batch, StreamedRecordsReachFinishedOnceEachAndAreNotHeld) {
  std::mt19937_64 rng(2026);
  for (int round = 0; round < 40; ++round) {
    const std::int64_t pieces = std::uniform_int_distribution<std::int64_t>(0, 60)(rng);
    std::map<std::int64_t, json> done;
    for (std::int64_t i = 0; i < pieces; ++i)
      if (std::bernoulli_distribution(0.3)(rng)) done.emplace(i, true);
    for (const int threads : {1, 2}) {
      std::vector<std::int64_t> order;
      BatchHooks hooks;
      hooks.keep_records = false;
      hooks.finished = [&](std::int64_t i, const json& record) {
        EXPECT_EQ(record, toy_record(i));
        order.push_back(i);
      };
      const BatchOutcome out = run_batch(pieces, play_toy, threads, done, hooks);
      EXPECT_TRUE(out.complete);
      EXPECT_TRUE(out.records.empty());
      std::vector<std::int64_t> left;
      for (std::int64_t i = 0; i < pieces; ++i)
        if (!done.count(i)) left.push_back(i);
      EXPECT_EQ(out.played, static_cast<std::int64_t>(left.size()));
      if (threads == 1) {
        EXPECT_EQ(order, left) << "round " << round;  // one lane: index order
      } else {
        std::sort(order.begin(), order.end());
        EXPECT_EQ(order, left) << "round " << round;
      }
    }
  }
}

// A stop in a streamed batch: it is incomplete, and exactly the pieces finished were handed on.
TEST(Batch, AStreamedBatchStoppedIsIncomplete) {
  std::atomic<int> polls{0};
  int finished = 0;
  BatchHooks hooks;
  hooks.keep_records = false;
  hooks.stop_requested = [&] { return ++polls > 5; };
  hooks.finished = [&](std::int64_t, const json&) { ++finished; };
  const BatchOutcome out = run_batch(30, play_toy, 2, {{0, true}, {2, true}}, hooks);
  EXPECT_FALSE(out.complete);
  EXPECT_EQ(out.played, 5);
  EXPECT_EQ(finished, 5);
  EXPECT_TRUE(out.records.empty());
}

TEST(Batch, APiecesExceptionIsRethrownAndStopsTheBatch) {
  std::atomic<int> plays{0};
  EXPECT_THROW(run_batch(
                   1000,
                   [&](std::int64_t i) -> json {
                     ++plays;
                     if (i == 3) throw std::runtime_error("piece 3 broke");
                     return play_toy(i);
                   },
                   2),
               std::runtime_error);
  EXPECT_LT(plays, 100) << "pieces kept being handed out after a failure";
}

}  // namespace
}  // namespace mslsim
