// `--ledger` and `--resume` as a user meets them (docs/design.md §5b, docs/ledger.md): `mslsim
// corners` and `mslsim sweep` killed with SIGKILL at random moments (after a random delay, or once
// the ledger holds a random number of pieces) and resumed, until done, give exactly the result of
// an uninterrupted run outside "timing"; SIGINT and SIGTERM stop cleanly and print the command that
// resumes; every refused ledger is exit 2 naming the file. Built twice: the light variant in the
// suite, the heavier one (MSLSIM_LEDGER_HEAVY: more and longer runs) under the label heavy.
#include <signal.h>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <filesystem>
#include <random>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "matches/batch/ledger.h"
#include "tests/tools/cli_runner.h"

extern char** environ;

namespace mslsim::testing {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

#ifdef MSLSIM_LEDGER_HEAVY
constexpr int kTrials = 30;    // ledgers, each killed up to kKillsPerTrial times
constexpr int kEpisodes = 40;  // corners per trial (x3 strategies)
constexpr int kSweepTrials = 6;
#else
constexpr int kTrials = 6;
constexpr int kEpisodes = 16;
constexpr int kSweepTrials = 2;
#endif
constexpr int kKillsPerTrial = 3;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string fresh(const std::string& name) {
  const std::string path = tmp_path("ledgercli_" + name);
  for (const char* suffix : {"", "-wal", "-shm", ".creating", ".creating-wal", ".creating-shm"})
    fs::remove(path + suffix);
  return path;
}

json read_json(const std::string& path) {
  json j = json::parse(slurp(path));
  j.erase("timing");
  return j;
}

// The mslsim binary as a child process, its output into files; returns its pid.
pid_t start(const std::string& args_text, const std::string& out, const std::string& err) {
  const std::string cmd = "exec " + std::string(MSLSIM_BINARY) + " " + args_text + " >" + out +
                          " 2>" + err + " </dev/null";
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
  return pid;
}

// The exit code, or 128 + the signal that ended it.
int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool ended(pid_t pid, int& code) {
  int status = 0;
  if (waitpid(pid, &status, WNOHANG) != pid) return false;
  code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return true;
}

std::size_t recorded(const std::string& ledger) {
  try {
    return read_ledger(ledger).records.size();
  } catch (const std::exception&) {
    return 0;  // not created yet
  }
}

// Waits until the child has ended or the ledger holds at least `pieces` (or `limit` passed).
void wait_for_pieces(pid_t pid, const std::string& ledger, std::size_t pieces,
                     std::chrono::milliseconds limit, int& code, bool& done) {
  const auto start_time = std::chrono::steady_clock::now();
  done = false;
  while (std::chrono::steady_clock::now() - start_time < limit) {
    if ((done = ended(pid, code))) return;
    if (recorded(ledger) >= pieces) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

// Plays `args` over a ledger, killing it with SIGKILL up to kKillsPerTrial times at random moments
// (half after a random delay up to `span`, half once the ledger holds a random number of the
// `pieces`), resuming after each kill, until a run ends by itself; returns its result.
json killed_and_resumed(const std::string& args, const std::string& name, std::mt19937_64& rng,
                        std::chrono::milliseconds span, std::size_t pieces, int& kills) {
  const std::string ledger = fresh(name + ".sqlite"), out = tmp_path(name + ".json");
  fs::remove(out);
  for (int attempt = 0;; ++attempt) {
    // Killed before it made its ledger, a run starts again rather than resumes.
    const std::string cmd = args + " --quiet --json " + out + " --ledger " + ledger +
                            (fs::exists(ledger) ? " --resume" : "");
    const std::string err = tmp_path(name + ".err");
    const pid_t pid = start(cmd, "/dev/null", err);
    int code = -1;
    bool done = false;
    if (attempt >= kKillsPerTrial) {
      code = wait_for(pid);
      done = true;
    } else if (rng() % 2 == 0) {
      const auto delay =
          std::chrono::milliseconds(rng() % static_cast<std::uint64_t>(span.count() + 1));
      wait_for_pieces(pid, ledger, SIZE_MAX, delay, code, done);
    } else {
      wait_for_pieces(pid, ledger, 1 + rng() % pieces, span * 4, code, done);
    }
    if (!done) {
      kill(pid, SIGKILL);
      code = wait_for(pid);
      if (code == 128 + SIGKILL) {
        ++kills;
        continue;
      }
    }
    EXPECT_EQ(code, 0) << cmd << "\n" << slurp(err);
    if (code != 0) return json();
    return read_json(out);
  }
}

std::chrono::milliseconds timed_run(const std::string& args, const std::string& out) {
  const auto t0 = std::chrono::steady_clock::now();
  const CliResult r = run_mslsim(args + " --quiet --json " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() -
                                                               t0);
}

TEST(LedgerCli, CornersKilledAtRandomMomentsAndResumedEqualTheUninterruptedRun) {
  const std::string args =
      "corners --episodes " + std::to_string(kEpisodes) + " --seed 4 --threads 2";
  const std::string base = tmp_path("ledgercli_corners_base.json");
  const auto span = timed_run(args, base);
  const json expected = read_json(base);
  std::mt19937_64 rng(2024);
  int kills = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const json got = killed_and_resumed(args, "corners_" + std::to_string(trial), rng, span,
                                        static_cast<std::size_t>(3 * kEpisodes), kills);
    EXPECT_EQ(got.dump(), expected.dump()) << "trial " << trial;
  }
  EXPECT_GE(kills, kTrials) << "the runs were mostly not interrupted: the test proves little";
  RecordProperty("kills", kills);
  std::cout << "[ ledger   ] " << kills << " kills -9 in " << kTrials
            << " ledgers, every one resumed to the same result\n";
}

TEST(LedgerCli, SweepKilledAtRandomMomentsAndResumedEqualsTheUninterruptedRun) {
  const std::string args =
      "sweep --param agents.skill_selector.weights.push=0.5,2 --strategy auto,push --episodes 6 "
      "--seed 9 --threads 2";
  const std::string base = tmp_path("ledgercli_sweep_base.json");
  const auto span = timed_run(args, base);
  const json expected = read_json(base);
  std::mt19937_64 rng(77);
  int kills = 0;
  for (int trial = 0; trial < kSweepTrials; ++trial)
    EXPECT_EQ(
        killed_and_resumed(args, "sweep_" + std::to_string(trial), rng, span, 24, kills).dump(),
        expected.dump())
        << "trial " << trial;
}

// SIGINT and SIGTERM: exit 130 and 143, the ledger keeps what finished, the printed command
// resumes it to the uninterrupted result.
TEST(LedgerCli, StopSignalPrintsTheResumeCommandWhichFinishesTheRun) {
  const std::string args = "corners --episodes 30 --seed 6 --threads 2";
  const std::string base = tmp_path("ledgercli_stop_base.json");
  timed_run(args, base);
  const json expected = read_json(base);
  for (const int sig : {SIGTERM, SIGINT}) {
    const std::string name = sig == SIGTERM ? "term" : "int";
    const std::string ledger = fresh("stop_" + name + ".sqlite"),
                      out = tmp_path("ledgercli_stop_" + name + ".json");
    const std::string err = tmp_path("ledgercli_stop_" + name + ".err");
    fs::remove(out);
    const pid_t pid = start(args + " --json " + out + " --ledger " + ledger, "/dev/null", err);
    int code = -1;
    bool done = false;
    wait_for_pieces(pid, ledger, 6, std::chrono::seconds(60), code, done);
    ASSERT_FALSE(done) << "ended before the signal: " << slurp(err);
    const std::size_t before = recorded(ledger);
    kill(pid, sig);
    code = wait_for(pid);
    const std::string text = slurp(err);
    EXPECT_EQ(code, 128 + sig) << text;
    EXPECT_TRUE(contains(text, "stopped: ")) << text;
    EXPECT_GE(recorded(ledger), before) << "the running pieces finished and were recorded";
    EXPECT_FALSE(read_ledger(ledger).result) << "not finished";
    EXPECT_FALSE(fs::exists(out)) << "no result for a stopped batch";
    const auto at = text.find("resume with: ");
    ASSERT_NE(at, std::string::npos) << text;
    const std::string resume = text.substr(at + 13, text.find('\n', at) - at - 13);
    EXPECT_TRUE(contains(resume, "--resume") && contains(resume, ledger)) << resume;
    ASSERT_EQ(std::system((resume + " --quiet >/dev/null 2>" + err).c_str()), 0) << slurp(err);
    EXPECT_EQ(read_json(out).dump(), expected.dump()) << name;
  }
}

// A finished ledger gives its result again without playing: no episode log is written.
TEST(LedgerCli, FinishedLedgerResumedGivesTheResultWithoutPlaying) {
  const std::string ledger = fresh("finished.sqlite"), out = tmp_path("ledgercli_finished.json");
  const std::string args = "corners --episodes 3 --seed 2 --quiet --ledger " + ledger;
  ASSERT_EQ(run_mslsim(args + " --threads 2 --json " + out).exit_code, 0);
  const std::string first = slurp(out);
  const std::string logs = tmp_path("ledgercli_finished_logs");
  fs::remove_all(logs);
  const CliResult r =
      run_mslsim(args + " --resume --threads 1 --log-dir " + logs + " --json " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(out), first) << "the stored result, timing and all";
  EXPECT_TRUE(!fs::exists(logs) || fs::is_empty(logs)) << "nothing was played";
}

TEST(LedgerCli, RefusedLedgersAreExitTwoNamingTheFile) {
  const std::string ledger = fresh("refused.sqlite");
  const std::string args = "corners --strategy push --quiet --json " + tmp_path("ledgercli_r.json");
  const std::string work = " --episodes 2 --seed 5";
  ASSERT_EQ(run_mslsim(args + work + " --ledger " + ledger).exit_code, 0);
  const auto refused = [&](const std::string& extra, const std::string& file,
                           const std::string& why) {
    const bool own_work = contains(extra, "--seed") || contains(extra, "--episodes");
    const CliResult r = run_mslsim(args + (own_work ? "" : work) + " " + extra);
    EXPECT_EQ(r.exit_code, 2) << extra << ": " << r.err;
    EXPECT_TRUE(contains(r.err, file) && contains(r.err, why)) << extra << ": " << r.err;
  };
  refused("--ledger " + ledger, ledger, "already exists");
  const std::string missing = fresh("missing.sqlite");
  refused("--ledger " + missing + " --resume", missing, "does not exist");
  refused("--ledger " + ledger + " --resume --episodes 2 --seed 6", ledger,
          "\"seed\" is 5 in the ledger, 6 in this command");
  refused("--ledger " + ledger + " --resume --episodes 3 --seed 5", ledger,
          "\"episodes\" is 2 in the ledger, 3");
  refused("--ledger " + ledger + " --resume --set corner.duration=9", ledger, "config_hash");
  refused("--resume", "--resume", "--ledger");

  const std::string text = fresh("text.sqlite");
  std::ofstream(text)
      << "not a database, but long enough to have a header of sorts..........................\n";
  refused("--ledger " + text + " --resume", text, "not an SQLite database");
  const std::string foreign = fresh("foreign.sqlite");
  {
    sqlite3* db = nullptr;
    sqlite3_open(foreign.c_str(), &db);
    sqlite3_exec(db, "CREATE TABLE games(home TEXT); INSERT INTO games VALUES ('x')", nullptr,
                 nullptr, nullptr);
    sqlite3_close(db);
  }
  refused("--ledger " + foreign + " --resume", foreign, "not an mslsim ledger");
  const std::string cut = fresh("cut.sqlite");
  fs::copy_file(ledger, cut);
  fs::resize_file(cut, fs::file_size(cut) - 4096);
  refused("--ledger " + cut + " --resume", cut, "corrupt");

  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(ledger.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "BEGIN IMMEDIATE; DELETE FROM sessions", nullptr, nullptr, nullptr),
            SQLITE_OK);
  refused("--ledger " + ledger + " --resume", ledger, "locked");
  sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_EQ(run_mslsim(args + work + " --ledger " + ledger + " --resume --threads 3").exit_code, 0)
      << "--threads is not part of the identity, and the refusals changed nothing";
}

}  // namespace
}  // namespace mslsim::testing
