// Hard to break (docs/robustness.md), as a user meets it: every reader refuses deep nesting,
// duplicate keys and numbers past a double with exit 2 naming the file; outputs that are devices
// or pipes stay what they are and a failed write is an error; a full log folder keeps the result;
// arguments past their range are refused; a ledger that was edited is refused and left as it was.
#include <sqlite3.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "matches/config/json_schema.h"
#include "tests/tools/cli_runner.h"

namespace mslsim::testing {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = tmp_path("robust_" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string deep(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

// A shell command's exit status (the binary's path spelled $M).
int shell(const std::string& script) {
  const std::string cmd = "M='" + std::string(MSLSIM_BINARY) + "'; " + script;
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// A shell command's exit status and the peak resident memory (kB) of the command and everything it
// waited for: wait4 reports the one child's figures, whatever else this process has run.
std::pair<int, long> shell_with_peak_rss(const std::string& script) {
  const std::string cmd = "M='" + std::string(MSLSIM_BINARY) + "'; " + script;
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0)
    return {-1, 0};
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) return {-1, 0};
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), usage.ru_maxrss};
}

json without_timing(json j) {
  j.erase("timing");
  return j;
}

const std::string kHeader =
    R"({"type":"header","schema":"mslsim.log/1","seed":1,"config":{},"field":{}})";

TEST(CliRobustness, DeepNestingIsExitTwoNamingTheFileInEveryReader) {
  const std::string nested = deep(100000);
  const std::string config = write_file("deep_config.json", "{\"ball\":" + nested + "}");
  auto r = run_mslsim("config dump --config " + config);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, config) && contains(r.err, "nested deeper than 256")) << r.err;

  const std::string team =
      write_file("deep_team.json", "{\"name\":\"x\",\"parameters\":" + nested + "}");
  r = run_mslsim("corners --episodes 1 --home " + team);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, team) && contains(r.err, "nested deeper")) << r.err;

  const std::string result =
      write_file("deep_result.json", "{\"schema\":\"mslsim.corners/1\",\"x\":" + nested + "}");
  r = run_mslsim("report " + result + " -o " + tmp_path("robust_deep.html"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, result) && contains(r.err, "nested deeper")) << r.err;
  r = run_mslsim("merge " + result);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, result)) << r.err;

  const std::string log =
      write_file("deep_log.jsonl",
                 kHeader + "\n{\"type\":\"event\",\"t\":0,\"kind\":\"x\",\"v\":" + nested + "}\n");
  r = run_mslsim("replay " + log + " -o " + tmp_path("robust_deep_replay.html"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, log + "' line 2") && contains(r.err, "nested deeper")) << r.err;
}

TEST(CliRobustness, ADeepEventLineCostsLittleMemoryInReplay) {
  // 5,000 levels once cost 791 MB of memory before the reader refused them; now the refusal costs
  // what the binary's start does (9 MB here; a sanitizer build's runtime adds its own tens of MB).
  // The peak resident memory is measured rather than capped with `ulimit -v`, which a sanitizer
  // build's shadow memory would exceed before main.
  const std::string log = write_file(
      "deep5000.jsonl",
      kHeader + "\n{\"type\":\"event\",\"t\":0,\"kind\":\"x\",\"v\":" + deep(5000) + "}\n");
  const auto [code, peak_kb] = shell_with_peak_rss("\"$M\" replay " + log + " -o " +
                                                   tmp_path("robust_5000.html") + " 2>/dev/null");
  EXPECT_EQ(code, 2);
  EXPECT_LT(peak_kb, 300 * 1024) << "peak resident memory " << peak_kb << " kB";
}

TEST(CliRobustness, DuplicateKeysAndHugeNumbersAreExitTwo) {
  const std::string dup = write_file("dup.json", R"({"impact":{"e_n":0.6},"impact":{"e_t":0.7}})");
  auto r = run_mslsim("config dump --config " + dup);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, dup) && contains(r.err, "duplicate key 'impact'")) << r.err;

  const std::string team =
      write_file("huge_team.json", R"({"name":"x","parameters":{"agents.model.e_n":1e309}})");
  r = run_mslsim("corners --episodes 1 --home " + team);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, team) && contains(r.err, "'1e309'")) << r.err;

  const std::string result =
      write_file("huge_result.json", R"({"schema":"mslsim.corners/1","seed":-1e309})");
  r = run_mslsim("merge " + result);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, result) && contains(r.err, "does not fit a double")) << r.err;

  const std::string log =
      write_file("huge_log.jsonl", kHeader + "\n{\"type\":\"frame\",\"t\":1e309}\n");
  r = run_mslsim("replay " + log + " -o " + tmp_path("robust_huge.html"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, log + "' line 2")) << r.err;
}

TEST(CliRobustness, AHeaderFieldThatIsNoObjectIsExitTwo) {
  const std::string log =
      write_file("field_header.jsonl",
                 R"({"type":"header","schema":"mslsim.log/1","seed":1,"config":{},"field":7})"
                 "\n");
  const auto r = run_mslsim("replay " + log + " -o " + tmp_path("robust_field.html"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, log + "' line 1") && contains(r.err, "\"field\" is not an object"))
      << r.err;
}

TEST(CliRobustness, SeedsPast64BitsAndZeroEpisodesAreRefused) {
  for (const char* seed :
       {"18446744073709551616", "36893488147419103232", "100000000000000000000000"}) {
    const auto r = run_mslsim(std::string("corners --episodes 1 --seed ") + seed);
    EXPECT_EQ(r.exit_code, 2) << seed;
    EXPECT_TRUE(contains(r.err, "--seed") && contains(r.err, "64 bits")) << r.err;
  }
  const auto top = run_mslsim(
      "corners --episodes 1 --strategy push --quiet --seed 18446744073709551615 --json -");
  ASSERT_EQ(top.exit_code, 0) << top.err;
  EXPECT_EQ(json::parse(top.out)["seed"].get<std::uint64_t>(), 18446744073709551615ULL);
  for (const char* cmd : {"corners --episodes 0", "sweep --episodes 0 --param impact.e_n=0.6"}) {
    const auto r = run_mslsim(cmd);
    EXPECT_EQ(r.exit_code, 2) << cmd;
    EXPECT_TRUE(contains(r.err, "--episodes")) << r.err;
  }
}

TEST(CliRobustness, ThreadsBeyondTheCoresSayWhatTheyDo) {
  const auto r = run_mslsim("corners --episodes 1 --strategy push --quiet --threads 512");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "--threads 512 is more than the")) << r.err;
}

TEST(CliRobustness, DevicesAsOutputsAreWrittenInPlaceAndAFailedWriteIsAnError) {
  const std::string run = "corners --episodes 1 --strategy push --quiet ";
  auto r = run_mslsim(run + "--json /dev/full");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--json '/dev/full'") && contains(r.err, "No space left on device"))
      << r.err;
  struct stat st {};
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/full is still a device";
  r = run_mslsim(run + "--json /dev/null");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_FALSE(fs::exists("/dev/null.partial"));
  // Standard output on a full device: the result, and the human summary, are checked.
  EXPECT_EQ(shell("\"$M\" " + run + "--json - > /dev/full 2>/dev/null"), 2);
  EXPECT_EQ(shell("\"$M\" config dump > /dev/full 2>/dev/null"), 2);
  EXPECT_EQ(shell("\"$M\" corners --episodes 1 --strategy push > /dev/full 2>/dev/null"), 2)
      << "the table";
  // A named pipe is written through, and stays a pipe.
  const std::string fifo = tmp_path("robust_fifo"), got = tmp_path("robust_fifo.out");
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(shell("cat " + fifo + " > " + got + " & \"$M\" " + run + "--json " + fifo +
                  "; s=$?; wait; exit $s"),
            0);
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(json::parse(slurp(got))["schema"], "mslsim.corners/1");
  // -o of report through /dev/stdout (a link) is written in place too.
  const std::string result = tmp_path("robust_dev_result.json");
  ASSERT_EQ(run_mslsim(run + "--json " + result).exit_code, 0);
  EXPECT_EQ(shell("\"$M\" report " + result + " -o /dev/stdout | grep -q '<html'"), 0);
  EXPECT_EQ(shell("\"$M\" report " + result + " -o /dev/full 2>/dev/null"), 2);
}

TEST(CliRobustness, AFullLogFolderStopsLoggingAndTheResultIsStillWritten) {
  const std::string dir = tmp_path("robust_small_fs");
  fs::create_directories(dir);
  if (shell("umount " + dir + " 2>/dev/null; mount -t tmpfs -o size=64k tmpfs " + dir +
            " 2>/dev/null") != 0)
    GTEST_SKIP()
        << "mount -t tmpfs is not permitted here: the full-disk test needs it (run as root)";
  const std::string out = tmp_path("robust_full.json"), plain = tmp_path("robust_full_plain.json");
  const std::string run = "corners --episodes 4 --strategy push,handle --quiet --seed 3 ";
  const auto r = run_mslsim(run + "--log-dir " + dir + " --json " + out);
  const auto p = run_mslsim(run + "--json " + plain);
  shell("umount " + dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--log-dir '" + dir + "': logging stopped at the first failure") &&
              contains(r.err, "No space left on device"))
      << r.err;
  ASSERT_EQ(p.exit_code, 0);
  EXPECT_EQ(without_timing(json::parse(slurp(out))), without_timing(json::parse(slurp(plain))))
      << "the episodes are those of a run without logs";
}

TEST(CliRobustness, AFullTournamentLogFolderStopsLoggingAndTheResultIsStillWritten) {
  const std::string dir = tmp_path("robust_small_fs_games");
  fs::create_directories(dir);
  if (shell("umount " + dir + " 2>/dev/null; mount -t tmpfs -o size=64k tmpfs " + dir +
            " 2>/dev/null") != 0)
    GTEST_SKIP()
        << "mount -t tmpfs is not permitted here: the full-disk test needs it (run as root)";
  const std::string out = tmp_path("robust_full_games.json"),
                    plain = tmp_path("robust_full_games_plain.json");
  // Each game's log is far more than 64 KiB: the first fills the folder.
  const std::string run =
      "tournament --teams thesis2013,push_averse --games 2 --half-duration 5 --quiet --seed 3 ";
  const auto r = run_mslsim(run + "--threads 2 --log-dir " + dir + " --json " + out);
  const auto p = run_mslsim(run + "--json " + plain);
  const bool no_index = !fs::exists(dir + "/index.jsonl");
  const bool no_partial = !fs::exists(dir + "/index.jsonl.partial");
  shell("umount " + dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--log-dir '" + dir + "': logging stopped at the first failure") &&
              contains(r.err, "No space left on device") &&
              contains(r.err, "(the result is complete; the logs are not)"))
      << r.err;
  EXPECT_TRUE(no_index && no_partial) << "no index claims the logs are whole";
  ASSERT_EQ(p.exit_code, 0);
  const json logged = json::parse(slurp(out));
  EXPECT_EQ(logged["games_failed"], 0) << "a full log folder is not a failed game";
  EXPECT_EQ(without_timing(logged), without_timing(json::parse(slurp(plain))))
      << "the games are those of a run without logs";
}

// A finished corner ledger, its bytes, and the resume command.
struct CornerLedger {
  std::string path, resume;
};
CornerLedger corner_ledger(const std::string& name) {
  const std::string path = tmp_path("robust_" + name + ".sqlite");
  for (const char* s : {"", "-wal", "-shm"}) fs::remove(path + s);
  const std::string cmd = "corners --episodes 2 --strategy push --quiet --seed 5 --ledger " + path;
  EXPECT_EQ(run_mslsim(cmd).exit_code, 0);
  return {path, cmd + " --resume"};
}

void edit(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* err = nullptr;
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
  sqlite3_free(err);
  sqlite3_close(db);
}

TEST(CliRobustness, AnEditedLedgerIsRefusedNamingTheRowAndLeftAsItWas) {
  struct Case {
    std::string sql, says;
  };
  for (const Case& c :
       {Case{"UPDATE pieces SET record = '{}' WHERE piece = 1", "pieces row 1"},
        Case{"UPDATE pieces SET record = replace(record, '\"outcome\":\"', '\"outcome\":\"x') "
             "WHERE piece = 0",
             "pieces row 0"},
        Case{"UPDATE run SET result = replace(result, '\"goals\":', '\"goals\":1') ",
             "stored result"},
        Case{"UPDATE run SET identity = replace(identity, '\"seed\":5', '\"seed\":6')", "identity"},
        Case{"DELETE FROM pieces WHERE piece = 1", "piece 1"},
        Case{"UPDATE pieces SET digest = (SELECT digest FROM pieces WHERE piece = 0) WHERE piece = "
             "1",
             "pieces row 1"}}) {
    const CornerLedger l = corner_ledger("edited");
    edit(l.path, c.sql);
    const std::string before = slurp(l.path);
    const auto r = run_mslsim(l.resume);
    EXPECT_EQ(r.exit_code, 2) << c.sql << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, "ledger '" + l.path + "'") && contains(r.err, c.says))
        << c.sql << "\n"
        << r.err;
    EXPECT_EQ(slurp(l.path), before) << "a refused resume changes nothing: " << c.sql;
  }
}

TEST(CliRobustness, StandingsRefuseImpossibleOrEditedGames) {
  const std::string path = tmp_path("robust_tournament.sqlite");
  for (const char* s : {"", "-wal", "-shm"}) fs::remove(path + s);
  ASSERT_EQ(run_mslsim("tournament --teams thesis2013,push_averse --games 1 --half-duration 2 "
                       "--quiet --ledger " +
                       path)
                .exit_code,
            0);
  ASSERT_EQ(run_mslsim("standings " + path).exit_code, 0);
  for (const std::string& sql :
       {std::string("UPDATE games SET home_goals = -1 WHERE piece = 0"),
        std::string("UPDATE games SET away = home WHERE piece = 1"),
        std::string("UPDATE games SET away_goals = away_goals + 1 WHERE piece = 0")}) {
    const std::string copy = tmp_path("robust_tournament_edit.sqlite");
    fs::copy_file(path, copy, fs::copy_options::overwrite_existing);
    edit(copy, sql);
    const auto r = run_mslsim("standings " + copy);
    EXPECT_EQ(r.exit_code, 2) << sql;
    EXPECT_TRUE(contains(r.err, "ledger '" + copy + "': games row of piece")) << sql << "\n"
                                                                              << r.err;
  }
}

TEST(CliRobustness, TwoFreshStartsOnOnePathRunOnceAndTheOtherSaysSo) {
  for (int trial = 0; trial < 3; ++trial) {
    const std::string path = tmp_path("robust_race.sqlite");
    for (const char* s : {"", "-wal", "-shm"}) fs::remove(path + s);
    const std::string a = tmp_path("robust_race_a.err"), b = tmp_path("robust_race_b.err");
    const std::string cmd = "\"$M\" corners --episodes 1 --strategy push --quiet --ledger " + path;
    shell(cmd + " 2>" + a + "; echo $? >" + a + ".rc & " + cmd + " 2>" + b + "; echo $? >" + b +
          ".rc; wait");
    const int ra = std::stoi(slurp(a + ".rc")), rb = std::stoi(slurp(b + ".rc"));
    EXPECT_EQ((ra == 0) + (rb == 0), 1) << "exactly one runs: " << ra << " " << rb;
    const std::string loser = ra == 0 ? slurp(b) : slurp(a);
    EXPECT_TRUE(contains(loser, "ledger '" + path + "'") &&
                (contains(loser, "another mslsim") || contains(loser, "already exists")))
        << loser;
  }
}

void expect_valid(const json& value, const char* schema, const std::string& what) {
  const auto bad = schema_violation(value, embedded_schema(schema));
  EXPECT_FALSE(bad.has_value()) << what << " against docs/schemas/" << schema
                                << ".json: " << bad.value_or("");
}

TEST(CliRobustness, EveryCommandsOutputValidatesAgainstItsSchema) {
  auto r = run_mslsim("corners --episodes 2 --quiet --seed 4 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_valid(json::parse(r.out), "corners", "corners");
  r = run_mslsim("sweep --episodes 1 --param impact.e_n=0.6,0.7 --quiet --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_valid(json::parse(r.out), "sweep", "sweep");
  const std::string ledger = tmp_path("robust_schema_tournament.sqlite");
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(ledger + suffix);
  r = run_mslsim(
      "tournament --teams thesis2013,push_averse --games 1 --half-duration 2 --quiet --json - "
      "--ledger " +
      ledger);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_valid(json::parse(r.out), "tournament", "tournament");
  r = run_mslsim("standings " + ledger + " --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_valid(json::parse(r.out), "standings", "standings");
  const std::string log = tmp_path("robust_schema_match.jsonl");
  ASSERT_EQ(run_mslsim("match --half-duration 2 --log " + log).exit_code, 0);
  std::ifstream in(log);
  int lines = 0;
  for (std::string line; std::getline(in, line); ++lines) {
    const json j = json::parse(line);
    const std::string type = j["type"];
    if (type != "summary")
      expect_valid(j, ("log_" + type).c_str(), "log line " + std::to_string(lines + 1));
  }
  EXPECT_GT(lines, 10);
}

TEST(CliRobustness, ReportAndMergeRefuseAResultOfTheRightSchemaWithWrongTypes) {
  const auto r = run_mslsim("corners --episodes 1 --strategy push,handle --quiet --json -");
  ASSERT_EQ(r.exit_code, 0);
  json swapped = json::parse(r.out), missing = swapped;
  swapped["strategies"]["push"]["goals"] = true;
  missing["strategies"]["handle"].erase("ci95");
  for (const auto& [name, doc, says] :
       {std::tuple{"swapped", swapped, std::string("strategies.push.goals: expected integer")},
        std::tuple{"missing", missing,
                   std::string("strategies.handle: missing required key \"ci95\"")}}) {
    const std::string path = write_file(std::string("schema_") + name + ".json", doc.dump());
    const auto rep = run_mslsim("report " + path + " -o " + tmp_path("robust_schema.html"));
    EXPECT_EQ(rep.exit_code, 2) << name;
    EXPECT_TRUE(contains(rep.err, path) && contains(rep.err, says)) << rep.err;
    const auto merged = run_mslsim("merge " + path);
    EXPECT_EQ(merged.exit_code, 2) << name;
    EXPECT_TRUE(contains(merged.err, path) && contains(merged.err, says)) << merged.err;
  }
  EXPECT_FALSE(fs::exists(tmp_path("robust_schema.html"))) << "nothing drawn";
}

}  // namespace
}  // namespace mslsim::testing
