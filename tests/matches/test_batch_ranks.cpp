// A batch shared among ranks (matches/batch/batch_ranks.h, docs/design.md §5c), with the ranks as
// threads of this process joined by an in-process link: rank 0 returns exactly the records one
// process gets, whatever the ranks and threads; only rank 0 calls `finished`, once per piece;
// pieces done before are not played again; a worker's failure, a silent worker, a silent rank 0 and
// ranks that disagree on the work each fail the batch naming the rank. The messages keep every
// value of a record bit for bit. MPI itself: tests/matches/test_mpi_batch.cpp (label mpi).
#include <gtest/gtest.h>

#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <thread>
#include <vector>

#include "matches/batch/batch.h"
#include "matches/batch/batch_ranks.h"
#include "matches/config/config.h"
#include "matches/batch/mpi_ranks.h"
#include "matches/batch/rank_messages.h"
#include "tests/matches/toy_pieces.h"

namespace mslsim {
namespace {

using nlohmann::json;
using testing::play_toy;
using testing::toy_record;

// N ranks' mailboxes in one process: what MPI is to the ranks of a job.
class ThreadLinks {
 public:
  explicit ThreadLinks(int ranks) : boxes_(static_cast<std::size_t>(ranks)) {
    for (int r = 0; r < ranks; ++r) links_.emplace_back(*this, r);
  }
  RankLink& operator[](int rank) { return links_[static_cast<std::size_t>(rank)]; }

 private:
  struct Box {
    std::mutex m;
    std::deque<RankDelivery> inbox;
  };
  class Link final : public RankLink {
   public:
    Link(ThreadLinks& all, int rank) : all_(&all), rank_(rank) {}
    int rank() const override { return rank_; }
    int ranks() const override { return static_cast<int>(all_->boxes_.size()); }
    std::string host() const override { return "host" + std::to_string(rank_); }
    void send(int to, std::string bytes) override {
      Box& b = all_->boxes_[static_cast<std::size_t>(to)];
      std::lock_guard lock(b.m);
      b.inbox.push_back({rank_, std::move(bytes)});
    }
    std::optional<RankDelivery> receive(int from) override {
      Box& b = all_->boxes_[static_cast<std::size_t>(rank_)];
      std::lock_guard lock(b.m);
      for (auto it = b.inbox.begin(); it != b.inbox.end(); ++it)
        if (from == kAnyRank || it->from == from) {
          RankDelivery d = std::move(*it);
          b.inbox.erase(it);
          return d;
        }
      return std::nullopt;
    }

   private:
    ThreadLinks* all_;
    int rank_;
  };
  std::deque<Box> boxes_;
  std::vector<Link> links_;
};

RankTimes quick_times() {
  RankTimes t;
  t.heartbeat_s = 0.05;
  t.silence_s = 2.0;
  return t;
}

struct RankRun {
  std::vector<BatchOutcome> outcomes;      // by rank
  std::vector<std::exception_ptr> errors;  // by rank
  std::vector<std::vector<std::int64_t>>
      finished;                     // by rank: the indices `finished` was called with
  std::vector<std::int64_t> plays;  // by rank: pieces played
};

// Runs the batch on `ranks` threads-as-ranks; `play_on(rank)` is that rank's play function.
RankRun run_on_ranks(int ranks, std::int64_t pieces, int threads,
                     const std::map<std::int64_t, json>& done,
                     const std::function<json(int, std::int64_t)>& play_on,
                     const RankTimes& times = quick_times(),
                     const std::function<bool()>& stop = {}) {
  ThreadLinks links(ranks);
  RankRun run;
  run.outcomes.resize(static_cast<std::size_t>(ranks));
  run.errors.resize(static_cast<std::size_t>(ranks));
  run.finished.resize(static_cast<std::size_t>(ranks));
  std::vector<std::atomic<std::int64_t>> plays(static_cast<std::size_t>(ranks));
  std::vector<std::thread> threads_of_ranks;
  for (int r = 0; r < ranks; ++r)
    threads_of_ranks.emplace_back([&, r] {
      const auto k = static_cast<std::size_t>(r);
      BatchHooks hooks;
      hooks.finished = [&, k](std::int64_t i, const json&) { run.finished[k].push_back(i); };
      if (r == 0) hooks.stop_requested = stop;
      try {
        run.outcomes[k] = run_batch_ranks(
            links[r], pieces,
            [&, r, k](std::int64_t i) {
              ++plays[k];
              return play_on(r, i);
            },
            threads, r == 0 ? done : std::map<std::int64_t, json>{}, hooks, times);
      } catch (...) {
        run.errors[k] = std::current_exception();
      }
    });
  for (auto& t : threads_of_ranks) t.join();
  for (const auto& p : plays) run.plays.push_back(p);
  return run;
}

std::string what(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return x.what();
  }
  return {};
}

TEST(BatchRanks, RankZeroReturnsTheSingleProcessRecordsForAnyRanksAndThreads) {
  constexpr std::int64_t kPieces = 60;
  const BatchOutcome alone = run_batch(kPieces, play_toy, 1);
  ASSERT_TRUE(alone.complete);
  for (std::int64_t i = 0; i < kPieces; ++i)
    ASSERT_EQ(alone.records[static_cast<std::size_t>(i)], toy_record(i));
  for (int ranks : {1, 2, 3, 5})
    for (int threads : {1, 2}) {
      const RankRun run = run_on_ranks(ranks, kPieces, threads, {},
                                       [](int, std::int64_t i) { return play_toy(i); });
      for (int r = 0; r < ranks; ++r)
        ASSERT_FALSE(run.errors[static_cast<std::size_t>(r)]) << what(run.errors[r]);
      const BatchOutcome& root = run.outcomes[0];
      EXPECT_TRUE(root.root);
      EXPECT_TRUE(root.complete);
      EXPECT_EQ(root.records, alone.records) << ranks << " ranks, " << threads << " threads";
      EXPECT_EQ(root.played, kPieces);
      EXPECT_EQ(root.ranks, ranks);
      // Every piece played once, somewhere; rank 0 counted them by rank.
      std::int64_t total = 0;
      for (int r = 0; r < ranks; ++r) {
        total += run.plays[static_cast<std::size_t>(r)];
        EXPECT_EQ(root.rank_pieces[static_cast<std::size_t>(r)],
                  run.plays[static_cast<std::size_t>(r)]);
      }
      EXPECT_EQ(total, kPieces);
      // `finished`: on rank 0 only, once for every piece.
      const std::set<std::int64_t> seen(run.finished[0].begin(), run.finished[0].end());
      EXPECT_EQ(run.finished[0].size(), static_cast<std::size_t>(kPieces));
      EXPECT_EQ(seen.size(), static_cast<std::size_t>(kPieces));
      for (int r = 1; r < ranks; ++r) {
        EXPECT_TRUE(run.finished[static_cast<std::size_t>(r)].empty());
        EXPECT_FALSE(run.outcomes[static_cast<std::size_t>(r)].root);
        EXPECT_TRUE(run.outcomes[static_cast<std::size_t>(r)].records.empty());
      }
    }
}

TEST(BatchRanks, BatchesOneAfterAnotherNeverMeet) {
  // A rank that has nothing left in one batch must not start the next one while rank 0 still
  // waits for another rank (its next hello would be taken for this batch's).
  const std::vector<std::int64_t> sizes{1, 0, 2, 7, 1, 30};
  ThreadLinks links(3);
  std::vector<std::vector<BatchOutcome>> outcomes(3);
  std::vector<std::thread> ranks;
  for (int r = 0; r < 3; ++r)
    ranks.emplace_back([&, r] {
      for (const std::int64_t n : sizes)
        outcomes[static_cast<std::size_t>(r)].push_back(run_batch_ranks(
            links[r], n,
            [r](std::int64_t i) {
              if (r == 2)
                std::this_thread::sleep_for(std::chrono::milliseconds(30));  // the slow one
              return toy_record(i);
            },
            2, {}, {}, quick_times()));
    });
  for (auto& t : ranks) t.join();
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    const BatchOutcome& root = outcomes[0][b];
    EXPECT_TRUE(root.complete) << "batch " << b;
    ASSERT_EQ(root.records.size(), static_cast<std::size_t>(sizes[b]));
    for (std::int64_t i = 0; i < sizes[b]; ++i)
      EXPECT_EQ(root.records[static_cast<std::size_t>(i)], toy_record(i));
  }
}

TEST(BatchRanks, EveryRankTakesPiecesAndTheTrafficIsAFewHundredBytesAPiece) {
  // Pieces long enough, and enough of them, that no rank could play them all before the others
  // ask, nor take them all into its reserve (50 ms of work: 17 pieces).
  const RankRun run = run_on_ranks(3, 150, 1, {}, [](int, std::int64_t i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    return json{{"episode", i},         {"strategy", "handle"},
                {"outcome", "blocked"}, {"time_to_goal_s", 0.0},
                {"chosen", "none"},     {"simulated_s", 6.34 + 0.01 * static_cast<double>(i)}};
  });
  ASSERT_FALSE(run.errors[0]) << what(run.errors[0]);
  const BatchOutcome& root = run.outcomes[0];
  for (int r = 0; r < 3; ++r)
    EXPECT_GT(root.rank_pieces[static_cast<std::size_t>(r)], 5) << "rank " << r;
  const std::int64_t remote = root.played - root.rank_pieces[0];
  // A report (the record, the want) and an answer (the next pieces) per piece, plus a hello,
  // goodbyes and heartbeats.
  EXPECT_LT(static_cast<double>(root.traffic_bytes) / static_cast<double>(remote), 300.0);
  EXPECT_GT(static_cast<double>(root.traffic_bytes) / static_cast<double>(remote), 60.0);
}

// A worker's lanes do not wait for rank 0's answers. Here each answer takes 10 to 20 ms
// (both sides poll every 10 ms) and a piece 2 ms. Keeping one piece per lane in reserve, a worker
// would play about 4 ms of work per round trip, a sixth of the pieces; with the reserve worth
// `reserve_s` of its pieces it plays about as many as rank 0. Without any reserve at all, far
// fewer.
TEST(BatchRanks, AWorkersReserveHidesRankZerosSlowAnswers) {
  RankTimes times = quick_times();
  times.poll_min_s = times.poll_max_s = 0.01;
  const auto sleepy = [](int, std::int64_t i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return play_toy(i);
  };
  constexpr std::int64_t kPieces = 400;
  const RankRun run = run_on_ranks(2, kPieces, 1, {}, sleepy, times);
  ASSERT_FALSE(run.errors[0]) << what(run.errors[0]);
  EXPECT_GT(run.plays[1], kPieces * 35 / 100)
      << "rank 1 played " << run.plays[1] << " of " << kPieces;
  times.reserve_s = 0.0;  // one piece per lane in reserve
  const RankRun thin = run_on_ranks(2, kPieces, 1, {}, sleepy, times);
  ASSERT_FALSE(thin.errors[0]) << what(thin.errors[0]);
  // About a sixth quiet; a loaded machine stretches the 2 ms sleeps (up to a third was seen at
  // load 20), so the reserve's gain is judged against the run with it.
  EXPECT_LT(thin.plays[1], run.plays[1] * 3 / 4)
      << "rank 1 played " << thin.plays[1] << " of " << kPieces << " without a reserve, "
      << run.plays[1] << " with it";
  for (std::int64_t i = 0; i < kPieces; ++i)
    EXPECT_EQ(run.outcomes[0].records[static_cast<std::size_t>(i)],
              thin.outcomes[0].records[static_cast<std::size_t>(i)]);
}

TEST(BatchRanks, PiecesDoneBeforeAreNotPlayedAgain) {
  constexpr std::int64_t kPieces = 30;
  std::map<std::int64_t, json> done;
  for (std::int64_t i : {0, 3, 4, 17, 29}) done[i] = toy_record(i);
  const RankRun run = run_on_ranks(3, kPieces, 2, done, [&](int, std::int64_t i) {
    EXPECT_EQ(done.count(i), 0u) << "piece " << i << " played again";
    return play_toy(i);
  });
  ASSERT_FALSE(run.errors[0]) << what(run.errors[0]);
  const BatchOutcome& root = run.outcomes[0];
  EXPECT_TRUE(root.complete);
  EXPECT_EQ(root.played, kPieces - 5);
  EXPECT_EQ(run.finished[0].size(), static_cast<std::size_t>(kPieces - 5));
  for (std::int64_t i = 0; i < kPieces; ++i)
    EXPECT_EQ(root.records[static_cast<std::size_t>(i)], toy_record(i));
}

TEST(BatchRanks, AStopHandsOutNoMorePiecesAndKeepsWhatFinished) {
  constexpr std::int64_t kPieces = 200;
  std::atomic<int> polls{0};
  const RankRun run = run_on_ranks(
      3, kPieces, 1, {}, [](int, std::int64_t i) { return play_toy(i); }, quick_times(),
      [&] { return ++polls > 20; });
  ASSERT_FALSE(run.errors[0]) << what(run.errors[0]);
  const BatchOutcome& root = run.outcomes[0];
  EXPECT_FALSE(root.complete);
  // Twenty pieces handed out before the stop; a worker plays what it was handed (at most a reserve
  // piece per lane beyond those running), and nothing else.
  EXPECT_EQ(root.played, 20);
  std::int64_t records = 0;
  for (std::int64_t i = 0; i < kPieces; ++i) {
    const json& r = root.records[static_cast<std::size_t>(i)];
    if (r.is_null()) continue;
    ++records;
    EXPECT_EQ(r, toy_record(i));
  }
  EXPECT_EQ(records, root.played);
  EXPECT_EQ(run.finished[0].size(), static_cast<std::size_t>(root.played));
}

TEST(BatchRanks, AWorkersFailureFailsTheBatchOnRankZeroNamingTheRankAndHost) {
  for (const bool input : {false, true}) {
    // Ranks 0 and 1 hold their pieces until rank 2 has been handed one (or 5 s have passed), so
    // that a late-starting rank 2 thread on a loaded machine still meets a piece to fail on.
    std::atomic<bool> rank2_started{false};
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    const RankRun run = run_on_ranks(3, 40, 2, {}, [&](int rank, std::int64_t i) -> json {
      if (rank == 2) {
        rank2_started = true;
        if (input) throw InputError("team file 'x.json' cannot be read");
        throw std::runtime_error("piece " + std::to_string(i) + " broke");
      }
      while (!rank2_started && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return play_toy(i);
    });
    ASSERT_TRUE(run.errors[0]) << "rank 0 must fail";
    const std::string message = what(run.errors[0]);
    EXPECT_NE(message.find("rank 2 (host2): "), std::string::npos) << message;
    EXPECT_NE(message.find(input ? "cannot be read" : "broke"), std::string::npos) << message;
    bool is_input = false;
    try {
      std::rethrow_exception(run.errors[0]);
    } catch (const InputError&) {
      is_input = true;
    } catch (...) {
    }
    EXPECT_EQ(is_input, input) << "an InputError stays one (exit 2)";
    // The workers end quietly: rank 0 reports.
    EXPECT_FALSE(run.errors[1]);
    EXPECT_FALSE(run.errors[2]);
  }
}

TEST(BatchRanks, RankZerosOwnFailureEndsTheWorkersToo) {
  // Rank 0's first piece throws (pieces enough that the workers' reserves cannot take them all
  // before rank 0's lane starts).
  const RankRun run = run_on_ranks(3, 400, 1, {}, [](int rank, std::int64_t i) -> json {
    if (rank == 0) throw std::runtime_error("rank zero broke");
    return play_toy(i);
  });
  ASSERT_TRUE(run.errors[0]);
  EXPECT_NE(what(run.errors[0]).find("rank zero broke"), std::string::npos);
  EXPECT_FALSE(run.errors[1]);
  EXPECT_FALSE(run.errors[2]);
}

TEST(BatchRanks, RanksThatDisagreeOnTheWorkAreBadInputNamingTheRank) {
  ThreadLinks links(2);
  std::exception_ptr root_error;
  std::thread root([&] {
    try {
      run_batch_ranks(links[0], 10, play_toy, 1, {}, {}, quick_times());
    } catch (...) {
      root_error = std::current_exception();
    }
  });
  std::thread worker([&] { run_batch_ranks(links[1], 12, play_toy, 1, {}, {}, quick_times()); });
  root.join();
  worker.join();
  ASSERT_TRUE(root_error);
  const std::string message = what(root_error);
  EXPECT_NE(message.find("rank 1 (host1) has 12 pieces to play, rank 0 has 10"), std::string::npos)
      << message;
  EXPECT_THROW(std::rethrow_exception(root_error), InputError);
}

TEST(BatchRanks, ASilentWorkerFailsTheBatchNamingItWhileHeartbeatsKeepALongPieceAlive) {
  RankTimes times = quick_times();
  times.silence_s = 0.3;
  // A piece six times the silence limit: the worker's link thread speaks while its lane plays.
  {
    const RankRun run = run_on_ranks(
        2, 3, 1, {},
        [](int rank, std::int64_t i) {
          std::this_thread::sleep_for(std::chrono::milliseconds(rank == 1 ? 1800 : 100));
          return toy_record(i);
        },
        times);
    ASSERT_FALSE(run.errors[0]) << what(run.errors[0]);
    EXPECT_TRUE(run.outcomes[0].complete);
    EXPECT_EQ(run.plays[1], 1) << "rank 1 played the long piece";
  }
  // A rank that says who it is and then nothing (it died, under a launcher that does not end the
  // job).
  ThreadLinks links(2);
  WorkerReport hello;
  hello.hello = WorkerHello{"host1", 8, 1};
  hello.want = 1;
  links[1].send(0, encode(hello));
  const auto start = std::chrono::steady_clock::now();
  try {
    run_batch_ranks(links[0], 8, play_toy, 1, {}, {}, times);
    FAIL() << "a silent rank must fail the batch";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rank 1 (host1) has not been heard from for"),
              std::string::npos)
        << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

TEST(BatchRanks, ASilentRankZeroFailsAWorker) {
  RankTimes times = quick_times();
  times.silence_s = 0.2;
  ThreadLinks links(2);
  try {
    run_batch_ranks(links[1], 8, play_toy, 1, {}, {}, times);
    FAIL() << "a worker whose rank 0 never answers must fail";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rank 0 has not answered rank 1 (host1)"),
              std::string::npos)
        << e.what();
  }
}

TEST(RankMessages, RecordsTravelBitForBit) {
  std::mt19937_64 bits(18);
  for (int k = 0; k < 2000; ++k) {
    double x = std::bit_cast<double>(bits());
    if (!std::isfinite(x)) x = -0.0;  // JSON has no NaN or infinity; a record never holds them
    WorkerReport report;
    const auto n = static_cast<std::int64_t>(bits() >> 1);
    report.records.emplace_back(
        n, json{{"x", x}, {"n", -n}, {"u", bits()}, {"s", "é\"\n"}, {"a", {x, 1, false}}});
    report.want = k;
    report.bye = k % 2 == 0;
    const WorkerReport back = decode_report(encode(report), 3);
    ASSERT_EQ(back.records.size(), 1u);
    EXPECT_EQ(back.records[0].first, n);
    const json& r = back.records[0].second;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(r["x"].get<double>()), std::bit_cast<std::uint64_t>(x));
    EXPECT_EQ(r.dump(), report.records[0].second.dump());
    EXPECT_EQ(back.want, k);
    EXPECT_EQ(back.bye, k % 2 == 0);
  }
  RootReply reply;
  reply.pieces = {5, 0, 1LL << 40};
  reply.more = false;
  const RootReply back = decode_reply(encode(reply), 0);
  EXPECT_EQ(back.pieces, reply.pieces);
  EXPECT_FALSE(back.more);
  EXPECT_FALSE(back.abandon);
}

TEST(RankMessages, GarbageIsAnErrorNamingTheSender) {
  WorkerReport report;
  report.records.emplace_back(7, toy_record(7));
  const std::string whole = encode(report);
  const std::vector<std::uint8_t> number = json::to_cbor(json(5));
  for (const std::string& bytes :
       {std::string("not a message"), std::string(), whole.substr(0, whole.size() - 1),
        std::string(number.begin(), number.end())}) {
    try {
      decode_report(bytes, 4);
      FAIL() << "garbage decoded";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("rank 4 sent"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(decode_report(whole, 4).records.at(0).second, toy_record(7));
}

TEST(Launcher, OnlyAnMpiLaunchersEnvironmentMarksAProcessAsARank) {
  const auto view = [](std::map<std::string, std::string> vars) {
    return launcher_view([&](const char* k) -> const char* {
      const auto it = vars.find(k);
      return it == vars.end() ? nullptr : it->second.c_str();
    });
  };
  EXPECT_FALSE(view({}).launched);
  EXPECT_FALSE(view({{"SLURM_PROCID", "0"}, {"SLURM_NTASKS", "4"}}).launched)
      << "srun alone is no MPI launch";
  const LauncherView ompi = view({{"OMPI_COMM_WORLD_SIZE", "3"}, {"OMPI_COMM_WORLD_RANK", "2"}});
  EXPECT_TRUE(ompi.launched);
  EXPECT_EQ(ompi.size, 3);
  EXPECT_EQ(ompi.rank, 2);
  const LauncherView pmix = view({{"PMIX_RANK", "1"}, {"SLURM_NTASKS", "4"}});
  EXPECT_TRUE(pmix.launched);
  EXPECT_EQ(pmix.size, 4);
  EXPECT_EQ(pmix.rank, 1);
  const LauncherView pmi = view({{"PMI_RANK", "0"}, {"PMI_SIZE", "x"}});
  EXPECT_TRUE(pmi.launched);
  EXPECT_EQ(pmi.size, 0) << "an unreadable size is unknown";
  EXPECT_EQ(pmi.rank, 0);
}

TEST(Launcher, AProcessStartedAloneIsRankZeroOfOne) {
  // This test binary was not started by mpirun.
  EXPECT_EQ(process_rank_link(), nullptr);
  EXPECT_TRUE(is_root());
  EXPECT_EQ(process_ranks(), 1);
  EXPECT_EQ(rank_prefix(), "");
}

}  // namespace
}  // namespace mslsim
