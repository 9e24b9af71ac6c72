// A batch shared among real MPI ranks (label mpi): ctest starts this binary with
// `mpirun --oversubscribe -np N`. Every rank runs every test, in order, so that their batches
// meet; rank 0 alone prints. Rank 0 gets exactly the records one process gets (toy pieces of
// known records), `finished` is called on rank 0 only, once per piece, pieces done before are
// not played again, and batches smaller than the job or empty end cleanly.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <map>
#include <set>

#include "matches/batch/batch.h"
#include "matches/batch/mpi_ranks.h"
#include "tests/matches/toy_pieces.h"

namespace mslsim {
namespace {

using nlohmann::json;
using testing::play_toy;
using testing::toy_record;

struct Seen {
  std::multiset<std::int64_t> finished;
  std::atomic<std::int64_t> plays{0};
};

BatchOutcome run_here(std::int64_t pieces, int threads, Seen& seen,
                      const std::map<std::int64_t, json>& done = {}) {
  BatchHooks hooks;
  hooks.finished = [&](std::int64_t i, const json&) { seen.finished.insert(i); };
  return run_batch(
      pieces,
      [&](std::int64_t i) {
        ++seen.plays;
        EXPECT_EQ(done.count(i), 0u) << "piece " << i << " played again";
        return play_toy(i);
      },
      threads, is_root() ? done : std::map<std::int64_t, json>{}, hooks);
}

void expect_toy_records(const BatchOutcome& out, std::int64_t pieces) {
  if (!out.root) {
    EXPECT_TRUE(out.records.empty());
    return;
  }
  EXPECT_TRUE(out.complete);
  ASSERT_EQ(out.records.size(), static_cast<std::size_t>(pieces));
  for (std::int64_t i = 0; i < pieces; ++i)
    EXPECT_EQ(out.records[static_cast<std::size_t>(i)], toy_record(i));
}

TEST(MpiBatch, RankZeroGetsTheRecordsOfOneProcess) {
  ASSERT_GT(process_ranks(), 1) << "start this test with mpirun -np 2 or more";
  for (int threads : {1, 2}) {
    Seen seen;
    const BatchOutcome out = run_here(80, threads, seen);
    expect_toy_records(out, 80);
    EXPECT_EQ(out.ranks, process_ranks());
    EXPECT_EQ(out.root, is_root());
    if (is_root()) {
      EXPECT_EQ(out.played, 80);
      EXPECT_EQ(seen.finished.size(), 80u);
      for (std::int64_t i = 0; i < 80; ++i) EXPECT_EQ(seen.finished.count(i), 1u);
      std::int64_t shared = 0;
      for (const auto n : out.rank_pieces) shared += n;
      EXPECT_EQ(shared, 80);
      EXPECT_EQ(out.rank_pieces[0], seen.plays);
    } else {
      EXPECT_TRUE(seen.finished.empty()) << "finished is rank 0's";
    }
  }
}

TEST(MpiBatch, PiecesDoneBeforeAreNotPlayedAgain) {
  std::map<std::int64_t, json> done;
  for (std::int64_t i = 0; i < 40; i += 3) done[i] = toy_record(i);
  Seen seen;
  const BatchOutcome out = run_here(40, 1, seen, done);
  expect_toy_records(out, 40);
  if (is_root()) {
    EXPECT_EQ(out.played, 40 - static_cast<std::int64_t>(done.size()));
    EXPECT_EQ(seen.finished.size(), 40 - done.size());
  }
}

TEST(MpiBatch, FewerPiecesThanRanksAndNoPiecesEndCleanly) {
  for (std::int64_t pieces : {0, 1, 2}) {
    Seen seen;
    const BatchOutcome out = run_here(pieces, 2, seen);
    expect_toy_records(out, pieces);
    EXPECT_LE(seen.plays, pieces);
  }
}

}  // namespace
}  // namespace mslsim

int main(int argc, char** argv) {
  mslsim::MpiSession session(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (!mslsim::is_root() && !std::getenv("MSLSIM_TEST_EVERY_RANK_PRINTS")) {
    // One report: rank 0's. A failure on another rank still fails its exit code (and so mpirun's);
    // MSLSIM_TEST_EVERY_RANK_PRINTS=1 with mpirun --output-filename D shows each rank's own.
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int code = RUN_ALL_TESTS();
  return session.exit(code, code ? mslsim::rank_prefix() + "tests failed on this rank\n" : "");
}
