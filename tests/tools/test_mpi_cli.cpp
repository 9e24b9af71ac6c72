// `mslsim` started by mpirun (label mpi, docs/design.md §5c): corners, sweeps and tournaments on 2
// and 3 ranks give the one-process result outside "timing"; one rank prints the progress, the table
// and the result; each rank writes the logs of the episodes or games it played; rank 0 alone
// keeps the ledger, and a ledger whose job was killed mid-run (SIGKILL to rank 0 or to a worker)
// resumes, with mpirun or without, to the uninterrupted result; bad input is told once; other
// commands refuse to run on ranks. Faults (tests/matches/mpi_batch_probe.cpp, toy pieces of
// known records): a rank that dies mid-run, then rank 0 killed in the resumed run, lose nothing
// that finished and never hang; the resume, with mpirun or without, completes the run and counts
// nothing twice. Without mpirun on the machine these tests are skipped, saying why (CI sets
// MSLSIM_MPI_REQUIRED, which makes that a failure).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <algorithm>
#include <chrono>
#include <optional>
#include <thread>

#include <signal.h>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "tests/matches/toy_pieces.h"

extern char** environ;

namespace mslsim::testing {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string tmp(const std::string& name) {
  return std::string(MSLSIM_TEST_TMPDIR) + "/mpi_" + name;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

constexpr int kHung = 124;  // timeout's exit code

// `command` through the shell, at most 90 s (a hang fails the test instead of the suite).
Outcome run(const std::string& command) {
  static int counter = 0;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string tag =
      tmp(std::string(info ? info->name() : "run") + "." + std::to_string(counter++));
  const std::string full =
      "timeout -k 5 90 " + command + " >" + tag + ".out 2>" + tag + ".err </dev/null";
  const int status = std::system(full.c_str());
  Outcome r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(tag + ".out");
  r.err = slurp(tag + ".err");
  return r;
}

const std::string kMslsim = MSLSIM_BINARY;
const std::string kProbe = MSLSIM_PROBE;

std::string mpirun(int ranks) {
  return std::string(MSLSIM_MPIRUN) + " --oversubscribe -np " + std::to_string(ranks) + " ";
}

json without_timing(json j) {
  j.erase("timing");
  return j;
}

json read_json(const std::string& path) { return json::parse(slurp(path)); }

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

class MpiCli : public ::testing::Test {
 protected:
  void SetUp() override {
    // mpirun refuses root without these (CI runs as root).
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
    if (access(MSLSIM_MPIRUN, X_OK) != 0) {
      if (std::getenv("MSLSIM_MPI_REQUIRED"))
        FAIL() << "mpirun '" << MSLSIM_MPIRUN << "' is missing";
      GTEST_SKIP() << "mpirun '" << MSLSIM_MPIRUN
                   << "' is missing: install openmpi-bin to run the MPI tests";
    }
  }
};

// A failing run ends with MPI_Abort, and mpirun exits with the rank's code. Debian 12's mpirun
// (Open MPI 4.1.4, PMIx 4.2) now and then crashes in its own teardown after an abort (SIGSEGV in
// PMIx_server_finalize under orte_finalize, seen about once in 30 aborts on a loaded machine):
// the run failed all the same, and the ranks' messages came before. That crash, and only that
// one, stands for the expected code.
void expect_abort_exit(const Outcome& r, int code) {
  const bool launcher_crashed = r.exit_code == 128 + SIGSEGV &&
                                r.err.find("orte_finalize") != std::string::npos &&
                                r.err.find("mpiexec") != std::string::npos;
  if (!launcher_crashed) {
    EXPECT_EQ(r.exit_code, code) << r.err;
  }
}

TEST_F(MpiCli, CornersOnTwoAndThreeRanksGiveTheOneProcessResult) {
  const std::string work = " corners --episodes 24 --seed 3 --strategy push,handle,auto";
  const Outcome one = run(kMslsim + work + " --threads 1 --quiet --json " + tmp("c1.json"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.err, "") << "no MPI noise without mpirun";
  const json single = read_json(tmp("c1.json"));
  EXPECT_EQ(single["timing"]["ranks"], 1);
  const Outcome two =
      run(mpirun(2) + kMslsim + work + " --threads 1 --quiet --json " + tmp("c2.json"));
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const Outcome three =
      run(mpirun(3) + kMslsim + work + " --threads 2 --quiet --json " + tmp("c3.json"));
  ASSERT_EQ(three.exit_code, 0) << three.err;
  for (const auto& [file, ranks] : {std::pair{"c2.json", 2}, std::pair{"c3.json", 3}}) {
    const json shared = read_json(tmp(file));
    EXPECT_EQ(without_timing(shared), without_timing(single)) << ranks << " ranks";
    EXPECT_EQ(shared["timing"]["ranks"], ranks);
    std::int64_t pieces = 0;
    for (const auto& n : shared["timing"]["rank_pieces"]) pieces += n.get<std::int64_t>();
    EXPECT_EQ(pieces, 72) << "24 paired corners of 3 strategies, each played once";
  }
}

TEST_F(MpiCli, OneRankPrintsTheProgressTheTableAndTheResult) {
  // JSON only when asked: with --json - the table goes to stderr.
  const Outcome r = run(mpirun(3) + kMslsim + " corners --episodes 6 --threads 1 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json brief = json::parse(r.out);  // the whole of stdout is one result
  EXPECT_EQ(brief["schema"], "mslsim.corners/1");
  EXPECT_EQ(brief["timing"]["ranks"], 3);
  EXPECT_EQ(count(r.err, "corners: 18 of 18 episodes"), 1u) << r.err;
  EXPECT_EQ(count(r.err, "strategy  episodes"), 1u) << r.err;
}

TEST_F(MpiCli, EachRankWritesTheLogsOfTheEpisodesItPlayed) {
  const std::string one_dir = tmp("logs1"), two_dir = tmp("logs2");
  fs::remove_all(one_dir);
  fs::remove_all(two_dir);
  const std::string work =
      " corners --episodes 6 --strategy push,auto --threads 1 --quiet --json - --log-dir ";
  ASSERT_EQ(run(kMslsim + work + one_dir).exit_code, 0);
  const Outcome two = run(mpirun(2) + kMslsim + work + two_dir);
  ASSERT_EQ(two.exit_code, 0) << two.err;
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(one_dir)) names.insert(e.path().filename().string());
  std::set<std::string> shared_names;
  for (const auto& e : fs::directory_iterator(two_dir))
    shared_names.insert(e.path().filename().string());
  EXPECT_EQ(shared_names, names);
  EXPECT_GE(names.size(), 12u);
  for (const auto& n : names) EXPECT_EQ(slurp(two_dir + "/" + n), slurp(one_dir + "/" + n)) << n;
}

TEST_F(MpiCli, SweepsOnTwoAndThreeRanksGiveTheOneProcessResult) {
  const std::string work =
      " sweep --param corner.duration=6,8 --episodes 8 --strategy push,auto --quiet --json ";
  ASSERT_EQ(run(kMslsim + work + tmp("s1.json") + " --threads 1").exit_code, 0);
  const Outcome two = run(mpirun(2) + kMslsim + work + tmp("s2.json") + " --threads 1");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const Outcome three = run(mpirun(3) + kMslsim + work + tmp("s3.json") + " --threads 2");
  ASSERT_EQ(three.exit_code, 0) << three.err;
  const json single = read_json(tmp("s1.json"));
  EXPECT_EQ(single["rows"].size(), 2u);
  EXPECT_EQ(without_timing(read_json(tmp("s2.json"))), without_timing(single));
  EXPECT_EQ(without_timing(read_json(tmp("s3.json"))), without_timing(single));
  EXPECT_EQ(read_json(tmp("s3.json"))["timing"]["ranks"], 3);
}

TEST_F(MpiCli, TournamentsOnTwoAndThreeRanksGiveTheOneProcessResult) {
  // A tournament is a batch of games through run_batch, as a sweep is of episodes.
  const std::string work =
      " tournament --teams thesis2013,push_averse,heading_prediction --games 1 --half-duration 5 "
      "--seed 4 --quiet";
  const std::string one_logs = tmp("tlogs1"), two_logs = tmp("tlogs2");
  fs::remove_all(one_logs);
  fs::remove_all(two_logs);
  const Outcome one =
      run(kMslsim + work + " --threads 1 --log-dir " + one_logs + " --json " + tmp("t1.json"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const Outcome two = run(mpirun(2) + kMslsim + work + " --threads 1 --log-dir " + two_logs +
                          " --json " + tmp("t2.json"));
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const Outcome three = run(mpirun(3) + kMslsim + work + " --threads 2 --json " + tmp("t3.json"));
  ASSERT_EQ(three.exit_code, 0) << three.err;
  const json single = read_json(tmp("t1.json"));
  EXPECT_EQ(single["games_played"], 6);
  for (const auto& [file, ranks] : {std::pair{"t2.json", 2}, std::pair{"t3.json", 3}}) {
    const json shared = read_json(tmp(file));
    EXPECT_EQ(without_timing(shared), without_timing(single)) << ranks << " ranks";
    EXPECT_EQ(shared["timing"]["ranks"], ranks);
    std::int64_t pieces = 0;
    for (const auto& n : shared["timing"]["rank_pieces"]) pieces += n.get<std::int64_t>();
    EXPECT_EQ(pieces, 6) << "3 teams, 6 ordered pairs, each game played once";
  }
  // Each rank writes the logs of the games it played, rank 0 the index: the one process's files.
  std::set<std::string> names, shared_names;
  for (const auto& e : fs::directory_iterator(one_logs)) names.insert(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(two_logs))
    shared_names.insert(e.path().filename().string());
  EXPECT_EQ(shared_names, names);
  EXPECT_EQ(names.size(), 7u) << "six games and index.jsonl";
  for (const auto& n : names) EXPECT_EQ(slurp(two_logs + "/" + n), slurp(one_logs + "/" + n)) << n;
  // With a ledger on ranks: rank 0 alone creates and writes it (another rank opening it too would
  // find it existing or locked); resumed finished on three ranks it gives its stored result.
  const std::string ledger = tmp("t.sqlite");
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(ledger + suffix);
  const Outcome kept = run(mpirun(2) + kMslsim + work + " --threads 1 --ledger " + ledger +
                           " --json " + tmp("t2l.json"));
  ASSERT_EQ(kept.exit_code, 0) << kept.err;
  EXPECT_EQ(without_timing(read_json(tmp("t2l.json"))), without_timing(single));
  const Outcome again = run(mpirun(3) + kMslsim + work + " --threads 1 --ledger " + ledger +
                            " --resume --json " + tmp("t3l.json"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_json(tmp("t3l.json")), read_json(tmp("t2l.json")))
      << "the stored result, timing included";
  // A refused ledger (here: it exists, no --resume) is told once, by rank 0, and ends the job
  // with 2.
  const Outcome refused = run(mpirun(2) + kMslsim + work + " --threads 1 --ledger " + ledger);
  expect_abort_exit(refused, 2);
  EXPECT_EQ(count(refused.err, "already exists"), 1u) << refused.err;
}

// A command in the background, its output into files named after `tag`; the test waits for it.
pid_t start(const std::string& command, const std::string& tag) {
  const std::string cmd =
      "exec " + command + " >" + tmp(tag + ".out") + " 2>" + tmp(tag + ".err") + " </dev/null";
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
  return pid;
}

// The exit code (128 + the signal), or kHung after killing it when it has not ended within `limit`.
int wait_within(pid_t pid, std::chrono::seconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) != pid) {
    if (std::chrono::steady_clock::now() > until) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return kHung;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool running(pid_t pid) {
  int status = 0;
  return waitpid(pid, &status, WNOHANG) == 0;
}

// The process mpirun `job` started as rank `rank` (its child with OMPI_COMM_WORLD_RANK=rank).
std::optional<pid_t> rank_pid(pid_t job, int rank) {
  const std::string wanted = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::istringstream stat(slurp(e.path() / "stat"));
    std::string pid, comm, state;
    pid_t parent = 0;
    stat >> pid >> comm >> state >> parent;  // comm is "(mslsim)": no spaces
    if (parent != job) continue;
    std::string environ_text = slurp(e.path() / "environ");
    std::replace(environ_text.begin(), environ_text.end(), '\0', '\n');
    std::istringstream lines(environ_text);
    for (std::string line; std::getline(lines, line);)
      if (line == wanted) return static_cast<pid_t>(std::stoi(name));
  }
  return std::nullopt;
}

// Pieces the ledger's pieces table holds now (docs/ledger.md), read as a user's sqlite3 would;
// 0 while there is no ledger yet.
std::size_t ledger_pieces(const std::string& path) {
  if (!fs::exists(path)) return 0;
  sqlite3* db = nullptr;
  std::size_t n = 0;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_busy_timeout(db, 2000);
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db, "SELECT count(*) FROM pieces", -1, &st, nullptr) == SQLITE_OK &&
        sqlite3_step(st) == SQLITE_ROW)
      n = static_cast<std::size_t>(sqlite3_column_int64(st, 0));
    sqlite3_finalize(st);
  }
  sqlite3_close(db);
  return n;
}

TEST_F(MpiCli, ALedgerKilledMidRunOnRanksResumesWithOrWithoutMpirunToTheUninterruptedResult) {
  constexpr std::size_t kPieces = 450;  // 150 paired corners of 3 strategies
  const std::string work = " corners --episodes 150 --seed 5 --strategy push,handle,auto --quiet";
  ASSERT_EQ(run(kMslsim + work + " --threads 2 --json " + tmp("lk_whole.json")).exit_code, 0);
  const json expected = without_timing(read_json(tmp("lk_whole.json")));
  struct Case {
    int killed_rank;          // SIGKILL to the rank that holds the ledger (0) or to a worker (1)
    std::string resume_with;  // the resume's launcher: mpirun -np 2, or none
    std::string name;
  };
  for (const Case& c : {Case{0, mpirun(2), "lk_rank0"}, Case{1, "", "lk_rank1"}}) {
    const std::string ledger = tmp(c.name + ".sqlite");
    for (const char* suffix : {"", "-wal", "-shm", ".creating", ".creating-wal", ".creating-shm"})
      fs::remove(ledger + suffix);
    const pid_t job = start(mpirun(2) + kMslsim + work + " --threads 1 --ledger " + ledger, c.name);
    // Mid-run: once the ledger holds some episodes, long before the last.
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (running(job) && ledger_pieces(ledger) < 40 && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const std::optional<pid_t> victim = rank_pid(job, c.killed_rank);
    if (!victim) {
      kill(job, SIGKILL);
      wait_within(job, std::chrono::seconds(10));
      FAIL() << c.name << ": rank " << c.killed_rank
             << " not found; the job ended before the kill?\n"
             << slurp(tmp(c.name + ".err"));
    }
    kill(*victim, SIGKILL);
    const int code = wait_within(job, std::chrono::seconds(60));
    EXPECT_NE(code, 0) << c.name;
    EXPECT_NE(code, kHung) << c.name << ": the job hung after the kill";
    const std::size_t kept = ledger_pieces(ledger);
    EXPECT_GT(kept, 0u) << c.name;
    EXPECT_LT(kept, kPieces) << c.name << ": the kill came too late to test anything";
    const Outcome resumed = run(c.resume_with + kMslsim + work + " --threads 1 --ledger " + ledger +
                                " --resume --json " + tmp(c.name + ".json"));
    ASSERT_EQ(resumed.exit_code, 0) << c.name << ": " << resumed.err;
    const json got = read_json(tmp(c.name + ".json"));
    EXPECT_EQ(without_timing(got), expected) << c.name;
    EXPECT_EQ(got["timing"]["ranks"], c.resume_with.empty() ? 1 : 2) << c.name;
    EXPECT_EQ(got["timing"]["pieces_from_ledger"].get<std::size_t>(), kept)
        << c.name << ": nothing kept was replayed";
    EXPECT_EQ(ledger_pieces(ledger), kPieces) << c.name << ": every episode recorded, each once";
  }
}

TEST_F(MpiCli, BadInputIsToldOnceAndOtherCommandsRefuseToRunOnRanks) {
  const Outcome bad = run(mpirun(3) + kMslsim + " corners --episodes 4 --set corner.duration=-1");
  expect_abort_exit(bad, 2);
  EXPECT_EQ(count(bad.err, "corner.duration"), 1u) << bad.err;
  const Outcome other = run(mpirun(2) + kMslsim + " config dump");
  expect_abort_exit(other, 2);
  EXPECT_EQ(other.out, "");
  EXPECT_EQ(count(other.err, "only corners, sweep and tournament share their work"), 1u)
      << other.err;
}

TEST_F(MpiCli, AFailingRankFailsTheRunNamingTheRankAndItsHost) {
  const Outcome r = run(mpirun(3) + kProbe + " --pieces 40 --piece-ms 2 --throw-rank 1");
  expect_abort_exit(r, 1);
  EXPECT_NE(r.err.find("rank 1 ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("broke on purpose"), std::string::npos) << r.err;
}

// The records file the probe's rank 0 keeps (its ledger): each line [index, record].
std::map<std::int64_t, json> records_in(const std::string& path, std::size_t& lines) {
  std::map<std::int64_t, json> out;
  lines = 0;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    const json j = json::parse(line, nullptr, false);
    if (j.is_discarded()) continue;  // cut short by the kill
    ++lines;
    out[j[0].get<std::int64_t>()] = j[1];
  }
  return out;
}

TEST_F(MpiCli, AKilledRankLosesNothingThatFinishedAndResumeCompletesTheRun) {
  constexpr std::int64_t kPieces = 600;
  const std::string records = tmp("records.jsonl");
  fs::remove(records);
  // Pieces of 15 ms or more while ranks are killed (mpirun takes about a second to end the job),
  // of no time in the last resume.
  const std::string work = " --pieces " + std::to_string(kPieces) + " --records " + records;
  const std::string slow = work + " --piece-ms 15";
  // Rank 1 dies (SIGKILL) after its fourth piece: mpirun ends the job and says which rank died.
  const Outcome killed = run(mpirun(3) + kProbe + slow + " --die-rank 1 --die-after 4");
  EXPECT_NE(killed.exit_code, 0);
  EXPECT_NE(killed.exit_code, kHung) << "the job hung";
  EXPECT_NE(killed.err.find("rank 1"), std::string::npos) << killed.err;
  std::size_t lines = 0;
  auto kept = records_in(records, lines);
  EXPECT_EQ(lines, kept.size()) << "a piece recorded twice";
  EXPECT_GT(kept.size(), 0u);
  EXPECT_LT(kept.size(), static_cast<std::size_t>(kPieces))
      << "the kill came too late to test anything";
  for (const auto& [i, record] : kept) EXPECT_EQ(record, toy_record(i)) << i;
  // Resumed on two ranks, and this time rank 0 (the one keeping the records) is killed.
  const std::size_t first = kept.size();
  const Outcome resumed_killed =
      run(mpirun(2) + kProbe + slow + " --resume --die-rank 0 --die-after 10");
  EXPECT_NE(resumed_killed.exit_code, 0);
  EXPECT_NE(resumed_killed.exit_code, kHung) << "the job hung";
  kept = records_in(records, lines);
  EXPECT_EQ(lines, kept.size()) << "a piece recorded twice";
  EXPECT_GT(kept.size(), first);
  EXPECT_LT(kept.size(), static_cast<std::size_t>(kPieces));
  // Resumed without mpirun: the rest, and the result of an uninterrupted run.
  const std::size_t second = kept.size();
  const Outcome finished =
      run(kProbe + work + " --piece-ms 0 --resume --json " + tmp("probe.json"));
  ASSERT_EQ(finished.exit_code, 0) << finished.err;
  EXPECT_EQ(finished.err, "");
  const json result = read_json(tmp("probe.json"));
  EXPECT_TRUE(result["complete"].get<bool>());
  EXPECT_EQ(result["played"].get<std::size_t>(), static_cast<std::size_t>(kPieces) - second);
  ASSERT_EQ(result["records"].size(), static_cast<std::size_t>(kPieces));
  for (std::int64_t i = 0; i < kPieces; ++i)
    EXPECT_EQ(result["records"][static_cast<std::size_t>(i)], toy_record(i)) << i;
  kept = records_in(records, lines);
  EXPECT_EQ(lines, static_cast<std::size_t>(kPieces))
      << "each piece recorded exactly once over the three runs";
  EXPECT_EQ(kept.size(), static_cast<std::size_t>(kPieces));
}

TEST_F(MpiCli, AResumeOnRanksAfterAKillGivesTheUninterruptedResult) {
  constexpr std::int64_t kPieces = 90;
  const std::string records = tmp("records_np.jsonl");
  fs::remove(records);
  const std::string work =
      " --pieces " + std::to_string(kPieces) + " --piece-ms 10 --records " + records;
  EXPECT_NE(run(mpirun(2) + kProbe + work + " --die-rank 1 --die-after 3").exit_code, 0);
  std::size_t lines = 0;
  const std::size_t kept = records_in(records, lines).size();
  const Outcome resumed =
      run(mpirun(3) + kProbe + work + " --resume --threads 2 --json " + tmp("probe_np.json"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const json result = read_json(tmp("probe_np.json"));
  EXPECT_EQ(result["played"].get<std::size_t>(), static_cast<std::size_t>(kPieces) - kept);
  EXPECT_EQ(result["timing"]["ranks"], 3);
  for (std::int64_t i = 0; i < kPieces; ++i)
    EXPECT_EQ(result["records"][static_cast<std::size_t>(i)], toy_record(i)) << i;
  EXPECT_EQ(records_in(records, lines).size(), static_cast<std::size_t>(kPieces));
  EXPECT_EQ(lines, static_cast<std::size_t>(kPieces));
}

}  // namespace
}  // namespace mslsim::testing
