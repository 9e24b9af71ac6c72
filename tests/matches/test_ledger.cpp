// The batch ledger (matches/batch/ledger.h, docs/design.md §5b): records read back exactly as
// written, every refused file is an InputError naming it, commits are batched as documented, a
// process killed at random moments leaves only whole pieces behind, and a stopped batch resumed
// from its ledger gives the uninterrupted batch's result.
#include <fcntl.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "matches/batch/batch_ledger.h"
#include "matches/config/config.h"
#include "matches/batch/ledger.h"

namespace mslsim {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string fresh_path(const std::string& name) {
  const std::string path = std::string(MSLSIM_TEST_TMPDIR) + "/ledger_" + name + ".sqlite";
  for (const char* suffix : {"", "-wal", "-shm", "-journal", ".creating"})
    fs::remove(path + suffix);
  return path;
}

const json kIdentity = {{"command", "test"},
                        {"seed", 7},
                        {"teams", {{"home", {{"name", "a"}, {"config_hash", "h1"}}}}}};

const LedgerTable kTable{"episodes",
                         {{"episode", "INTEGER", "/episode"},
                          {"outcome", "TEXT", "/outcome"},
                          {"time_s", "REAL", "/time_s"},
                          {"extra", "TEXT", "/extra"}}};

// The message of the InputError that `f` throws ("" when it throws none).
template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// A random JSON value of every type, with doubles drawn from random bit patterns (subnormals,
// signed zeros, extremes), so that a round trip that loses one bit is seen.
json random_value(std::mt19937_64& rng, int depth) {
  const int kind = static_cast<int>(rng() % (depth > 2 ? 6 : 8));
  switch (kind) {
    case 0: return nullptr;
    case 1: return (rng() & 1) != 0;
    case 2: return static_cast<std::int64_t>(rng());
    case 3: return rng();  // unsigned, above INT64_MAX half the time
    case 4: {
      double d = 0.0;
      do d = std::bit_cast<double>(rng());
      while (!std::isfinite(d));
      return d;
    }
    case 5: {
      std::string s;
      const char* parts[] = {"a", "\"", "\\",   "\n", "\xc3\xa9", "\xe2\x82\xac",
                             "'", " ",  "\x01", "}"};
      for (int i = static_cast<int>(rng() % 6); i > 0; --i) s += parts[rng() % 10];
      return s;
    }
    case 6: {
      json a = json::array();
      for (int i = static_cast<int>(rng() % 4); i > 0; --i)
        a.push_back(random_value(rng, depth + 1));
      return a;
    }
    default: {
      json o = json::object();
      for (int i = static_cast<int>(rng() % 4); i > 0; --i)
        o["k" + std::to_string(rng() % 10)] = random_value(rng, depth + 1);
      return o;
    }
  }
}

// Equal as JSON, integers still integers (JSON text does not say whether a positive one was
// signed), doubles still doubles and bit for bit.
void expect_identical(const json& a, const json& b, const std::string& where) {
  if (a.is_number_integer()) {
    ASSERT_TRUE(b.is_number_integer()) << where << ": " << a.dump() << " vs " << b.dump();
    EXPECT_EQ(a, b) << where;
    return;
  }
  ASSERT_EQ(a.type(), b.type()) << where << ": " << a.dump() << " vs " << b.dump();
  if (a.is_number_float()) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.get<double>()),
              std::bit_cast<std::uint64_t>(b.get<double>()))
        << where;
  } else if (a.is_structured()) {
    ASSERT_EQ(a.size(), b.size()) << where;
    if (a.is_object()) {
      for (const auto& [k, v] : a.items()) {
        ASSERT_TRUE(b.contains(k)) << where << "/" << k;
        expect_identical(v, b[k], where + "/" + k);
      }
    } else {
      for (std::size_t i = 0; i < a.size(); ++i)
        expect_identical(a[i], b[i], where + "/" + std::to_string(i));
    }
  } else {
    EXPECT_EQ(a, b) << where;
  }
}

// A second connection of our own, as a user's sqlite3 would open the file.
struct RawDb {
  explicit RawDb(const std::string& path, int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) {
    EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, flags, nullptr), SQLITE_OK);
  }
  ~RawDb() { sqlite3_close_v2(db); }
  int exec(const std::string& sql) {
    return sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
  }
  std::vector<std::vector<std::string>> rows(const std::string& sql) {
    std::vector<std::vector<std::string>> out;
    sqlite3_stmt* s = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr), SQLITE_OK)
        << sqlite3_errmsg(db);
    while (sqlite3_step(s) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int i = 0; i < sqlite3_column_count(s); ++i) {
        const auto* t = sqlite3_column_text(s, i);
        const char* declared = sqlite3_column_decltype(s, i);
        row.push_back(t ? std::string(reinterpret_cast<const char*>(t)) + ":" +
                              (declared ? declared : "")
                        : std::string("NULL"));
      }
      out.push_back(row);
    }
    sqlite3_finalize(s);
    return out;
  }
  sqlite3* db = nullptr;
};

TEST(Ledger, RecordsReadBackAsWrittenBitForBit) {
  const std::string path = fresh_path("roundtrip");
  std::mt19937_64 rng(20240611);
  std::map<std::int64_t, json> written;
  {
    Ledger ledger = Ledger::open(path, kIdentity, false);
    for (std::int64_t piece = 0; piece < 400; ++piece) {
      json record = {{"value", random_value(rng, 0)},
                     {"double", std::bit_cast<double>(rng() & ~(0x7FFull << 52))}};
      if (piece % 7 == 0) record["zero"] = -0.0;
      if (piece % 11 == 0) record["max"] = std::numeric_limits<double>::max();
      if (piece % 13 == 0) record["min"] = std::numeric_limits<double>::denorm_min();
      ledger.record(piece * 3 + 1, record);  // pieces need not be dense
      written[piece * 3 + 1] = record;
    }
  }
  Ledger again = Ledger::open(path, kIdentity, true);
  const auto done = again.done();
  ASSERT_EQ(done.size(), written.size());
  for (const auto& [piece, record] : written) {
    ASSERT_TRUE(done.count(piece)) << piece;
    expect_identical(record, done.at(piece), "piece " + std::to_string(piece));
    EXPECT_EQ(record.dump(), done.at(piece).dump());
  }
}

TEST(Ledger, KindTableHoldsOneTypedRowPerPiece) {
  const std::string path = fresh_path("kind_table");
  {
    Ledger ledger = Ledger::open(path, kIdentity, false, kTable);
    ledger.record(0, {{"episode", 4}, {"outcome", "goal"}, {"time_s", 2.5}, {"extra", {{"a", 1}}}});
    ledger.record(1, {{"episode", 5}, {"outcome", "saved"}});  // the missing ones are NULL
    ledger.flush();
  }
  RawDb db(path);
  const auto rows = db.rows(
      "SELECT episode, outcome, time_s, extra, piece, typeof(time_s) FROM episodes ORDER BY piece");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"4:INTEGER", "goal:TEXT", "2.5:REAL",
                                               "{\"a\":1}:TEXT", "0:INTEGER", "real:"}));
  EXPECT_EQ(rows[1][2], "NULL");
  EXPECT_EQ(rows[1][3], "NULL");
  EXPECT_EQ(rows[1][4], "1:INTEGER");
}

TEST(Ledger, FinishedLedgerKeepsItsResultAndTakesNoMorePieces) {
  const std::string path = fresh_path("finish");
  const json result = {{"schema", "x/1"}, {"value", 0.1}, {"timing", {{"wall_s", 3.0}}}};
  {
    Ledger ledger = Ledger::open(path, kIdentity, false);
    EXPECT_FALSE(ledger.result());
    ledger.record(0, {{"a", 1}});
    ledger.finish(result);
    EXPECT_THROW(ledger.record(1, {{"a", 2}}), std::logic_error);
  }
  EXPECT_FALSE(fs::exists(path + "-wal")) << "a finished ledger is the one file";
  Ledger again = Ledger::open(path, kIdentity, true);
  ASSERT_TRUE(again.result());
  EXPECT_EQ(*again.result(), result);
  EXPECT_EQ(again.done().size(), 1u);
}

TEST(Ledger, APieceIsRecordedOnceAndNeverWithNaN) {
  const std::string path = fresh_path("once");
  Ledger ledger = Ledger::open(path, kIdentity, false, kTable);
  ledger.record(3, {{"episode", 3}});
  EXPECT_THROW(ledger.record(3, {{"episode", 3}}), std::logic_error);
  EXPECT_THROW(ledger.record(4, {{"x", {1.0, std::nan("")}}}), std::logic_error);
  EXPECT_THROW(ledger.record(5, {{"x", -std::numeric_limits<double>::infinity()}}),
               std::logic_error);
  ledger.record(6, {{"episode", 6}});
  ledger.flush();
  const auto snap = read_ledger(path);
  EXPECT_EQ(snap.records.size(), 2u);
  RawDb db(path);
  EXPECT_EQ(db.rows("SELECT count(*) FROM episodes")[0][0], "2:");
}

TEST(Ledger, CommitsAreBatchedByPiecesAndByTime) {
  const std::string path = fresh_path("batching");
  Ledger ledger = Ledger::open(path, kIdentity, false);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kLedgerCommitPieces - 1; ++i) ledger.record(i, {{"i", i}});
  const bool quick = std::chrono::steady_clock::now() - start < kLedgerCommitInterval;
  // Another process's view (read_ledger is a connection of its own).
  if (quick) {
    EXPECT_EQ(read_ledger(path).records.size(), 0u)
        << "fewer than a batch, sooner than the interval";
  }
  ledger.record(kLedgerCommitPieces - 1, {{"i", 0}});
  EXPECT_EQ(read_ledger(path).records.size(), static_cast<std::size_t>(kLedgerCommitPieces))
      << "a full batch";
  ledger.record(100, {{"i", 100}});
  std::this_thread::sleep_for(kLedgerCommitInterval + std::chrono::milliseconds(20));
  ledger.record(101, {{"i", 101}});
  EXPECT_EQ(read_ledger(path).records.size(), static_cast<std::size_t>(kLedgerCommitPieces) + 2)
      << "the interval";
  ledger.record(102, {{"i", 102}});
  ledger.flush();
  EXPECT_EQ(read_ledger(path).records.size(), static_cast<std::size_t>(kLedgerCommitPieces) + 3)
      << "flush";
}

TEST(Ledger, SnapshotReadsALedgerBeingWritten) {
  const std::string path = fresh_path("snapshot");
  Ledger ledger = Ledger::open(path, kIdentity, false);
  ledger.record(0, {{"a", 1}});
  ledger.flush();
  ledger.record(1, {{"a", 2}});  // pending: not in the snapshot
  const LedgerSnapshot snap = read_ledger(path);
  EXPECT_EQ(snap.identity, kIdentity);
  EXPECT_EQ(snap.records.size(), 1u);
  EXPECT_FALSE(snap.result);
}

TEST(LedgerRefusal, ExistsWithoutResumeAndMissingWithResume) {
  const std::string path = fresh_path("exists");
  { Ledger l = Ledger::open(path, kIdentity, false); }
  std::string why = refusal([&] { Ledger::open(path, kIdentity, false); });
  EXPECT_TRUE(contains(why, path) && contains(why, "already exists") && contains(why, "--resume"))
      << why;
  const std::string missing = fresh_path("missing");
  why = refusal([&] { Ledger::open(missing, kIdentity, true); });
  EXPECT_TRUE(contains(why, missing) && contains(why, "does not exist")) << why;
  EXPECT_FALSE(fs::exists(missing));
  why = refusal([&] { read_ledger(missing); });
  EXPECT_TRUE(contains(why, missing)) << why;
}

TEST(LedgerRefusal, IdentityMismatchNamesTheFirstDifferingKeyAndBothValues) {
  const std::string path = fresh_path("identity");
  { Ledger l = Ledger::open(path, kIdentity, false); }
  json other = kIdentity;
  other["teams"]["home"]["config_hash"] = "h2";
  std::string why = refusal([&] { Ledger::open(path, other, true); });
  EXPECT_TRUE(contains(why, path)) << why;
  EXPECT_TRUE(
      contains(why, "\"teams.home.config_hash\" is \"h1\" in the ledger, \"h2\" in this command"))
      << why;
  other = kIdentity;
  other["seed"] = 8;
  other["shard"] = "1/2";  // "seed" comes first
  why = refusal([&] { Ledger::open(path, other, true); });
  EXPECT_TRUE(contains(why, "\"seed\" is 7 in the ledger, 8 in this command")) << why;
  other = kIdentity;
  other["extra"] = true;
  why = refusal([&] { Ledger::open(path, other, true); });
  EXPECT_TRUE(contains(why, "\"extra\" is absent from the ledger, true in this command")) << why;
  // The refused resume changed nothing: the right identity still resumes.
  EXPECT_NO_THROW(Ledger::open(path, kIdentity, true));
}

TEST(LedgerRefusal, NotSQLiteForeignEmptyAndNewerFiles) {
  const std::string text = fresh_path("text");
  std::ofstream(text) << "episode,outcome\n1,goal\n";
  std::string why = refusal([&] { Ledger::open(text, kIdentity, true); });
  EXPECT_TRUE(contains(why, text) && contains(why, "not an SQLite database")) << why;
  EXPECT_EQ(std::ifstream(text).get(), 'e') << "left untouched";

  const std::string foreign = fresh_path("foreign");
  {
    RawDb db(foreign);
    db.exec(
        "CREATE TABLE pieces(piece INTEGER PRIMARY KEY, record TEXT); INSERT INTO pieces VALUES "
        "(0, '{}')");
  }
  why = refusal([&] { Ledger::open(foreign, kIdentity, true); });
  EXPECT_TRUE(contains(why, foreign) && contains(why, "not an mslsim ledger")) << why;
  why = refusal([&] { read_ledger(foreign); });
  EXPECT_TRUE(contains(why, foreign) && contains(why, "not an mslsim ledger")) << why;

  const std::string empty = fresh_path("empty");
  std::ofstream(empty).flush();
  why = refusal([&] { Ledger::open(empty, kIdentity, true); });
  EXPECT_TRUE(contains(why, empty) && contains(why, "not an mslsim ledger")) << why;

  const std::string newer = fresh_path("newer");
  { Ledger l = Ledger::open(newer, kIdentity, false); }
  RawDb(newer).exec("PRAGMA user_version = 99");
  why = refusal([&] { Ledger::open(newer, kIdentity, true); });
  EXPECT_TRUE(contains(why, newer) && contains(why, "newer mslsim")) << why;

  const std::string dir = fresh_path("dir");
  fs::create_directories(dir);
  why = refusal([&] { Ledger::open(dir, kIdentity, true); });
  EXPECT_TRUE(contains(why, dir) && contains(why, "directory")) << why;
}

TEST(LedgerRefusal, TruncatedOrOverwrittenFileIsCorrupt) {
  for (const bool truncate : {true, false}) {
    const std::string path = fresh_path(truncate ? "truncated" : "scribbled");
    {
      Ledger ledger = Ledger::open(path, kIdentity, false, kTable);
      for (int i = 0; i < 3000; ++i)
        ledger.record(i, {{"episode", i},
                          {"outcome", "goal"},
                          {"time_s", 0.001 * i},
                          {"pad", std::string(40, 'x')}});
      ledger.finish({{"done", true}});
    }
    const auto size = fs::file_size(path);
    ASSERT_GT(size, 100000u);
    if (truncate) {
      fs::resize_file(path, size / 2);
    } else {
      std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
      f.seekp(static_cast<std::streamoff>(size / 2));
      const std::string junk(8192, '\x5a');
      f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
    }
    const std::string why = refusal([&] { Ledger::open(path, kIdentity, true, kTable); });
    EXPECT_TRUE(contains(why, path) && (contains(why, "corrupt") || contains(why, "malformed")))
        << why;
  }
}

TEST(LedgerRefusal, LockedByAnotherWriterOrAnotherLedger) {
  const std::string path = fresh_path("locked");
  { Ledger l = Ledger::open(path, kIdentity, false); }
  {
    RawDb other(path);
    ASSERT_EQ(
        other.exec(
            "BEGIN IMMEDIATE; INSERT INTO sessions(started_utc, pieces_at_start) VALUES ('x', 0)"),
        SQLITE_OK);
    const std::string why = refusal([&] { Ledger::open(path, kIdentity, true); });
    EXPECT_TRUE(contains(why, path) && contains(why, "locked")) << why;
    other.exec("ROLLBACK");
  }
  Ledger first = Ledger::open(path, kIdentity, true);  // a running batch holds it
  const std::string why = refusal([&] { Ledger::open(path, kIdentity, true); });
  EXPECT_TRUE(contains(why, path) && contains(why, "in use by another mslsim")) << why;
  EXPECT_NO_THROW(read_ledger(path)) << "readers are welcome";
}

// The deterministic record of piece i in the kill tests.
json piece_record(std::int64_t i) {
  return {{"episode", i},
          {"outcome", i % 3 ? "saved" : "goal"},
          {"time_s", 1.0 / (1.0 + static_cast<double>(i))}};
}

// A child process records pieces 0, 1, 2, ... until it is killed with SIGKILL at a random
// moment; every piece left behind is whole (its record and its table row), and a resume takes up
// exactly the pieces not recorded.
TEST(LedgerKill, AKilledWriterLeavesOnlyWholePieces) {
  std::mt19937_64 rng(99);
  const std::string path = fresh_path("killed");
  { Ledger l = Ledger::open(path, kIdentity, false, kTable); }
  std::int64_t expected_at_least = 0;
  for (int round = 0; round < 12; ++round) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      try {
        Ledger ledger = Ledger::open(path, kIdentity, true, kTable);
        const auto done = ledger.done();
        for (std::int64_t i = 0;; ++i)
          if (!done.count(i)) ledger.record(i, piece_record(i));
      } catch (...) {
        _exit(3);
      }
    }
    std::this_thread::sleep_for(std::chrono::microseconds(20000 + rng() % 60000));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the child ended by itself: " << status;
    const LedgerSnapshot snap = read_ledger(path);
    // Pieces are recorded in order: what is there is a prefix, each record whole.
    std::int64_t next = 0;
    for (const auto& [piece, record] : snap.records) {
      ASSERT_EQ(piece, next++);
      ASSERT_EQ(record, piece_record(piece));
    }
    EXPECT_GE(next, expected_at_least) << "a kill never takes back what was committed";
    expected_at_least = next;
    RawDb db(path, SQLITE_OPEN_READONLY);
    EXPECT_EQ(db.rows("SELECT count(*) FROM episodes")[0][0], std::to_string(next) + ":");
  }
  EXPECT_GT(expected_at_least, 0);
}

// A synthetic batch over the ledger: stopped after some pieces, resumed, it gives exactly the
// uninterrupted result; resumed once more it plays nothing.
TEST(RecordedBatch, StoppedAndResumedGivesTheUninterruptedResult) {
  constexpr std::int64_t kPieces = 200;
  std::atomic<int> plays{0};
  RecordedBatch batch;
  batch.pieces = kPieces;
  batch.threads = 2;
  batch.play = [&](std::int64_t i) {
    ++plays;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    return json{{"i", i}, {"x", std::sqrt(static_cast<double>(i))}};
  };
  std::int64_t last_played = -1, last_from_ledger = -1;
  batch.result = [&](const std::vector<json>& records, const BatchPace& pace) {
    last_played = pace.played;
    last_from_ledger = static_cast<std::int64_t>(pace.from_ledger.size());
    double sum = 0.0;
    for (const auto& r : records) sum += r["x"].get<double>();
    return json{{"sum", sum}, {"records", records}, {"timing", {{"wall_s", pace.wall_s}}}};
  };
  json plain = run_recorded_batch(batch);
  plain.erase("timing");

  const std::string path = fresh_path("recorded_batch");
  std::atomic<int> polls{0};
  LedgerOptions options{path, false, [&] { return ++polls > 50; }};
  std::int64_t recorded = 0;
  try {
    run_recorded_batch(batch, &options, kIdentity);
    FAIL() << "the stop was not honoured";
  } catch (const BatchStopped& e) {
    recorded = e.recorded;
    EXPECT_EQ(e.recorded, 50)
        << "the 50 pieces started before the stop finish and are recorded, no more";
    EXPECT_EQ(e.total, kPieces);
    EXPECT_TRUE(contains(e.what(), path));
  }
  EXPECT_EQ(read_ledger(path).records.size(), static_cast<std::size_t>(recorded))
      << "flushed, all of them";
  const int before = plays.load();
  options = {path, true, nullptr};
  json resumed = run_recorded_batch(batch, &options, kIdentity);
  EXPECT_EQ(plays.load() - before, kPieces - recorded) << "only the pieces not recorded are played";
  EXPECT_EQ(resumed["timing"]["pieces_from_ledger"].get<std::int64_t>(), recorded);
  EXPECT_EQ(last_played, kPieces - recorded) << "the result is told this run's pace";
  EXPECT_EQ(last_from_ledger, recorded);
  const json stored = *read_ledger(path).result;
  EXPECT_EQ(stored, resumed);
  resumed.erase("timing");
  EXPECT_EQ(resumed.dump(), plain.dump());

  const int after = plays.load();
  const json again = run_recorded_batch(batch, &options, kIdentity);
  EXPECT_EQ(plays.load(), after) << "a finished ledger plays nothing";
  EXPECT_EQ(again, stored);
}

// The same batch streamed (RecordedBatch::stream, as corners --no-episodes): every record reaches
// the stream exactly once across a stop and a resume (the ledger's first, in piece order), the
// result is given no records, and a finished ledger streams its records again.
TEST(RecordedBatch, AStreamedBatchSeesEveryRecordOnceAcrossAStopAndAResume) {
  constexpr std::int64_t kPieces = 120;
  RecordedBatch batch;
  batch.pieces = kPieces;
  batch.threads = 2;
  batch.play = [](std::int64_t i) { return json{{"i", i}}; };
  std::map<std::int64_t, int> seen;
  std::vector<std::int64_t> order;
  batch.stream = [&](std::int64_t piece, const json& record) {
    EXPECT_EQ(record["i"], piece);
    ++seen[piece];
    order.push_back(piece);
  };
  std::size_t given = 99;
  batch.result = [&](const std::vector<json>& records, const BatchPace&) {
    given = records.size();
    return json{{"n", static_cast<std::int64_t>(seen.size())}, {"timing", json::object()}};
  };
  const std::string path = fresh_path("streamed_batch");
  std::atomic<int> polls{0};
  LedgerOptions options{path, false, [&] { return ++polls > 40; }};
  EXPECT_THROW(run_recorded_batch(batch, &options, kIdentity), BatchStopped);
  EXPECT_EQ(seen.size(), 40u);
  seen.clear();
  order.clear();
  options = {path, true, nullptr};
  const json result = run_recorded_batch(batch, &options, kIdentity);
  EXPECT_EQ(given, 0u) << "no records held for the result";
  EXPECT_EQ(result["n"], kPieces);
  ASSERT_EQ(seen.size(), static_cast<std::size_t>(kPieces));
  for (const auto& [piece, n] : seen) EXPECT_EQ(n, 1) << "piece " << piece;
  for (std::size_t i = 0; i < 40; ++i)
    EXPECT_EQ(order[i], static_cast<std::int64_t>(i)) << "the ledger's records first, in order";
  seen.clear();
  const json again = run_recorded_batch(batch, &options, kIdentity);
  EXPECT_EQ(again, result);
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(kPieces)) << "a finished ledger streams again";
}

}  // namespace
}  // namespace mslsim
