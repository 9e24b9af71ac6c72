// A plugin that crashes ends the run naming its team (docs/plugins.md "A plugin that crashes"),
// and its ledger resumes once the plugin is fixed (docs/plugins.md "Plugins and the ledger"): a
// team whose plugin writes through a null pointer at its N-th tick of an episode makes `corners
// --ledger` exit 2 with one line naming the team, the library, the signal and the entry point; the
// same command with --resume, the fixed library built from the same source in its place, says that
// the plugin changed, plays only the episodes that did not finish, and gives exactly the result
// of a fresh run with the fixed plugin. The ledger's sessions record each library's digest.
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"

namespace mslsim::testing {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

json without_timing(json result) {
  result.erase("timing");
  return result;
}

// Rows of one column of a query (text), read as a user's sqlite3 would.
std::vector<std::string> column(const std::string& db_path, const std::string& sql) {
  sqlite3* db = nullptr;
  std::vector<std::string> rows;
  if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK)
      while (sqlite3_step(s) == SQLITE_ROW) {
        const auto* text = sqlite3_column_text(s, 0);
        rows.emplace_back(text ? reinterpret_cast<const char*>(text) : "NULL");
      }
    sqlite3_finalize(s);
  }
  sqlite3_close(db);
  return rows;
}

// The team file and its library, as a user keeps them: "crasher" over thesis2013 whose plugin
// drives the whole team (the crashing build faults at its 100th tick of episode 40: the ledger
// commits every 16 episodes, so some are kept).
struct PluginFolder {
  std::string dir = tmp_path("plugin_crash");
  std::string team = dir + "/crasher.json";
  std::string library = dir + "/libchaser.so";
  PluginFolder() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(team)
        << R"({"name": "crasher", "extends": "thesis2013", "plugin": "libchaser.so"})"
        << "\n";
  }
  void install(const std::string& built) const {
    fs::copy_file(built, library, fs::copy_options::overwrite_existing);
  }
};

const std::string kCorners = " --strategy push --episodes 64 --seed 5 --threads 2";

TEST(CliPluginCrash, ACrashEndsTheRunNamingTheTeamAndTheFixedPluginResumesToTheFreshResult) {
  const PluginFolder folder;
  const std::string ledger = folder.dir + "/run.sqlite";
  const std::string args = "corners --home " + folder.team + kCorners + " --ledger " + ledger +
                           " --json " + folder.dir + "/resumed.json";

  folder.install(CRASHING_PLUGIN);
  const CliResult crashed = run_mslsim(args);
  EXPECT_EQ(crashed.exit_code, 2) << crashed.err;
  EXPECT_TRUE(contains(crashed.err, "mslsim: the plugin of team 'crasher' (" + folder.library +
                                        ") crashed (SIGSEGV) in tick; finished pieces are kept "
                                        "in the ledger '" +
                                        ledger + "': fix the plugin and rerun with --resume"))
      << crashed.err;
  EXPECT_FALSE(fs::exists(folder.dir + "/resumed.json")) << "no result of a crashed run";
  const auto kept = column(ledger, "SELECT count(*) FROM pieces");
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_GT(std::stoi(kept[0]), 0) << "episodes finished before the crash are kept";
  EXPECT_LT(std::stoi(kept[0]), 64) << "the crash came before the end";

  folder.install(FIXED_PLUGIN);
  const CliResult resumed = run_mslsim(args + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(contains(resumed.err, "the plugin of team 'crasher' has changed since the ledger"))
      << resumed.err;
  EXPECT_TRUE(contains(resumed.err, "finished episodes were played with the old library"))
      << resumed.err;

  const CliResult fresh = run_mslsim("corners --home " + folder.team + kCorners + " --json " +
                                     folder.dir + "/fresh.json");
  ASSERT_EQ(fresh.exit_code, 0) << fresh.err;
  const json a = json::parse(slurp(folder.dir + "/resumed.json"));
  const json b = json::parse(slurp(folder.dir + "/fresh.json"));
  EXPECT_EQ(without_timing(a), without_timing(b));
  EXPECT_EQ(a["timing"]["pieces_from_ledger"].get<int>(), std::stoi(kept[0]));
  EXPECT_GT(a["strategies"]["push"]["outcomes"].size(), 0u);

  // The sessions: the crashing library's digest, then the fixed one's (the result's).
  const auto sessions = column(ledger, "SELECT plugins FROM sessions ORDER BY session");
  ASSERT_EQ(sessions.size(), 2u);
  const std::string fixed = b["teams"]["home"]["plugin_digest"];
  EXPECT_EQ(fixed.size(), 16u);
  EXPECT_EQ(json::parse(sessions[1]), json({{"crasher", fixed}}));
  EXPECT_NE(json::parse(sessions[0])["crasher"], fixed) << "two builds, two digests";
}

// Without a ledger the line says to fix and run again.
TEST(CliPluginCrash, WithoutALedgerTheLineSaysToRunAgain) {
  const PluginFolder folder;
  folder.install(CRASHING_PLUGIN);
  const CliResult r = run_mslsim("corners --home " + folder.team + kCorners);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "mslsim: the plugin of team 'crasher' (" + folder.library +
                                  ") crashed (SIGSEGV) in tick; fix the plugin and run again\n"))
      << r.err;
}

// A resume with the same library says nothing of plugins; a changed library is in the identity
// of neither run, so the ledger is not refused.
TEST(CliPluginCrash, AnUnchangedPluginResumesSilently) {
  const PluginFolder folder;
  folder.install(FIXED_PLUGIN);
  const std::string ledger = folder.dir + "/same.sqlite";
  const std::string args = "corners --home " + folder.team +
                           " --strategy push --episodes 4 --seed 2 --threads 1 --ledger " + ledger;
  ASSERT_EQ(run_mslsim(args).exit_code, 0);
  const CliResult again = run_mslsim(args + " --resume");
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_FALSE(contains(again.err, "has changed")) << again.err;
}

}  // namespace
}  // namespace mslsim::testing
