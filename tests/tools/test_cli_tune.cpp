// `mslsim tune` as a user meets it (docs/tune.md): the best point reproduces with `corners --set`
// (the command it prints), bad ranges and keys are exit 2 naming them with nothing written, and a
// tune killed with SIGKILL after some evaluations resumes from its ledger to the same result.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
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

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const std::string kTune =
    "tune --param agents.skill_selector.weights.push=0.1:2 --param "
    "agents.push.ranking.dist.lambda_max=0.2:0.4 "
    "--episodes 10 --seed 5 --evaluations 6 --threads 2";

json without_timing(const std::string& path) {
  json j = json::parse(slurp(path));
  j.erase("timing");
  return j;
}

// The printed command (after "reproduce the best's training batch: ") run with this binary plays
// the best point's batch: auto scores best.train.goals, and its config hash is the best's.
TEST(CliTune, TheBestPointReproducesWithCorners) {
  const std::string out = tmp_path("clitune_best.json"), again = tmp_path("clitune_again.json");
  const CliResult r = run_mslsim(kTune + " --validate-seed 6 --json " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "tune: evaluation 5 (6 of 6): scored "))
      << "progress per evaluation on stderr";
  EXPECT_TRUE(contains(r.err, "ETA") || contains(r.err, "done in")) << r.err;
  const json j = json::parse(slurp(out));
  const std::string mark = "reproduce the best's training batch: mslsim corners ";
  const auto at = r.out.find(mark);
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::string args = r.out.substr(at + mark.size(), r.out.find('\n', at) - at - mark.size());
  const CliResult c = run_mslsim("corners " + args + " --threads 2 --quiet --json " + again);
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const json corners = json::parse(slurp(again));
  EXPECT_EQ(corners["strategies"]["auto"]["goals"], j["best"]["train"]["goals"]) << args;
  EXPECT_EQ(corners["config_hash"], j["best"]["config_hash"]) << args;
  EXPECT_EQ(corners["episodes"], 10);
  // And on the validation seed, the best's validation goals.
  std::string on_6 = args;
  ASSERT_NE(on_6.find("--seed 5 "), std::string::npos) << args;
  on_6.replace(on_6.find("--seed 5 "), 9, "--seed 6 ");
  const CliResult v = run_mslsim("corners " + on_6 + " --threads 2 --quiet --json " + again);
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_EQ(json::parse(slurp(again))["strategies"]["auto"]["goals"],
            j["best"]["validation"]["goals"]);
}

TEST(CliTune, BadRangesAndKeysAreExitTwoNamingThem) {
  const std::string out = tmp_path("clitune_bad.json");
  fs::remove(out);
  const std::pair<std::string, std::string> cases[] = {
      {"--param agents.skill_selector.weights.push=2:0.5", "expected LO < HI"},
      {"--param agents.set_play.corner_decide=0:1",
       "agents.set_play.corner_decide is not a number key"},
      {"--param agents.skill_selector.weights.push=0:200", "within the schema's"},
      {"--param agents.skill_selector.weights.pushh=0:1", "agents.skill_selector.weights.push"},
      {"--param agents.skill_selector.weights.push=0:1 --evaluations 0", "--evaluations"},
      {"--param agents.skill_selector.weights.push=0:1 --strategy fly", "--strategy"},
  };
  for (const auto& [args, message] : cases) {
    const CliResult r = run_mslsim("tune " + args + " --episodes 2 --json " + out);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, message)) << args << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, "--param") || contains(r.err, "--evaluations") ||
                contains(r.err, "--strategy"))
        << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

pid_t start(const std::string& args) {
  const std::string cmd =
      "exec " + std::string(MSLSIM_BINARY) + " " + args + " >/dev/null 2>/dev/null </dev/null";
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
  return pid;
}

std::size_t recorded(const std::string& ledger) {
  try {
    return read_ledger(ledger).records.size();
  } catch (const std::exception&) {
    return 0;  // not made yet
  }
}

// Killed with SIGKILL once its ledger holds k evaluations (k = 2, then 5), resumed each time:
// the result equals the uninterrupted run's outside "timing".
TEST(CliTune, KilledAfterSomeEvaluationsAndResumedEqualsTheUninterruptedRun) {
  const std::string base = tmp_path("clitune_base.json"), out = tmp_path("clitune_resumed.json");
  const std::string ledger = tmp_path("clitune.sqlite");
  for (const char* suffix : {"", "-wal", "-shm", ".creating"}) fs::remove(ledger + suffix);
  fs::remove(out);
  ASSERT_EQ(run_mslsim(kTune + " --validate-seed 6 --quiet --json " + base).exit_code, 0);
  int kills = 0;
  for (const std::size_t k : {2u, 5u}) {
    const pid_t pid = start(kTune + " --validate-seed 6 --quiet --json " + out + " --ledger " +
                            ledger + (fs::exists(ledger) ? " --resume" : ""));
    int status = 0;
    const auto t0 = std::chrono::steady_clock::now();
    bool ended = false;
    while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120)) {
      if (waitpid(pid, &status, WNOHANG) == pid) {
        ended = true;
        break;
      }
      if (recorded(ledger) >= k) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (!ended) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      kills += WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
    }
  }
  EXPECT_EQ(kills, 2) << "both runs were killed part way";
  EXPECT_FALSE(fs::exists(out)) << "no result before the end";
  const CliResult r = run_mslsim(kTune + " --validate-seed 6 --quiet --json " + out + " --ledger " +
                                 ledger + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(without_timing(out).dump(), without_timing(base).dump());
  EXPECT_GE(json::parse(slurp(out))["timing"]["evaluations_from_ledger"].get<int>(), 5);
}

TEST(CliTune, ReportDrawsATuneResult) {
  const std::string out = tmp_path("clitune_report.json"), html = tmp_path("clitune_report.html");
  ASSERT_EQ(run_mslsim(kTune + " --quiet --json " + out).exit_code, 0);
  const CliResult r = run_mslsim("report " + out + " -o " + html);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "mslsim.tune/1")) << r.err;
  EXPECT_TRUE(contains(slurp(html), "mslsim.tuneReport")) << "the tune section is in the page";
}

}  // namespace
}  // namespace mslsim::testing
