// Plugins in the run's identity (docs/plugins.md "Plugins and the ledger"): a plugin library's
// digest is FNV-1a 64 of its bytes (the published vectors; a file read in chunks hashes as the
// whole); results name it, a ledger's identity does not, so a rebuilt plugin resumes the ledger;
// each session's row records the digests it played with, a ledger made before that column gets
// it, and a resume with a changed library says so on stderr.
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "matches/batch/batch_ledger.h"
#include "matches/batch/ledger.h"
#include "matches/batch/ledger_digest.h"
#include "matches/config/team_file.h"

namespace mslsim {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string tmp(const std::string& name) {
  return std::string(MSLSIM_TEST_TMPDIR) + "/plugin_digests_" + name;
}

std::string fresh_ledger(const std::string& name) {
  const std::string path = tmp(name + ".sqlite");
  for (const char* suffix : {"", "-wal", "-shm", "-journal", ".creating"})
    fs::remove(path + suffix);
  return path;
}

std::string write_file(const std::string& name, const std::string& bytes) {
  const std::string path = tmp(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::vector<std::string> column(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  std::vector<std::string> rows;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  while (sqlite3_step(s) == SQLITE_ROW) {
    const auto* text = sqlite3_column_text(s, 0);
    rows.emplace_back(text ? reinterpret_cast<const char*>(text) : "NULL");
  }
  sqlite3_finalize(s);
  sqlite3_close(db);
  return rows;
}

// A corner-like identity whose home team is a plugin team.
json identity_with(const std::string& digest) {
  return {{"command", "test"},
          {"seed", 3},
          {"teams",
           {{"home",
             {{"name", "mine"},
              {"origin", "mine.json"},
              {"plugin", "/x/libmine.so"},
              {"plugin_digest", digest}}},
            {"away", {{"name", "thesis2013"}, {"origin", "thesis2013"}}}}}};
}

// A batch of `pieces` trivial pieces, its result the sum of the pieces' values.
RecordedBatch counting_batch(std::int64_t pieces) {
  return {pieces,
          [](std::int64_t i) {
            return json{{"value", i}};
          },
          1,
          [](const std::vector<json>& records, const BatchPace&) {
            std::int64_t sum = 0;
            for (const auto& r : records) sum += r["value"].get<std::int64_t>();
            return json{{"sum", sum}, {"timing", json::object()}};
          },
          "",
          1.0,
          "episodes",
          "",
          {},
          {}};
}

// What `f` writes on std::cerr.
template <class F>
std::string stderr_of(F&& f) {
  std::ostringstream captured;
  std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
  try {
    f();
  } catch (...) {
    std::cerr.rdbuf(old);
    throw;
  }
  std::cerr.rdbuf(old);
  return captured.str();
}

TEST(PluginDigests, AFileDigestIsFnv1a64OfItsBytes) {
  // The published FNV-1a 64 vectors (draft-eastlake-fnv), as files.
  EXPECT_EQ(file_digest(write_file("empty.bin", "")), "cbf29ce484222325");
  EXPECT_EQ(file_digest(write_file("a.bin", "a")), "af63dc4c8601ec8c");
  EXPECT_EQ(file_digest(write_file("foobar.bin", "foobar")), "85944171f73967e8");
  // Longer than one read (64 KiB): the same as the whole text hashed at once.
  std::string big;
  for (int i = 0; i < 200000; ++i) big += static_cast<char>((i * 7919) % 251);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(big)));
  EXPECT_EQ(file_digest(write_file("big.bin", big)), std::string(hex));
  EXPECT_FALSE(file_digest(tmp("no_such_file")).has_value());
}

TEST(PluginDigests, AnIdentityKeepsThePluginsPathAndDropsItsDigest) {
  const json id = identity_with("0123456789abcdef");
  const json stripped = without_plugin_digests(id);
  EXPECT_FALSE(stripped["teams"]["home"].contains("plugin_digest"));
  EXPECT_EQ(stripped["teams"]["home"]["plugin"], "/x/libmine.so");
  EXPECT_EQ(stripped["teams"]["away"], id["teams"]["away"]);
  EXPECT_EQ(plugin_digests(id), json({{"mine", "0123456789abcdef"}}));
  EXPECT_EQ(plugin_digests(without_plugin_digests(id)), json::object());
  // A tournament's entrants are an array of team blocks.
  const json entrants = json::array({id["teams"]["home"], id["teams"]["away"]});
  EXPECT_EQ(plugin_digests(entrants), json({{"mine", "0123456789abcdef"}}));
}

TEST(PluginDigests, ARebuiltPluginResumesTheLedgerSaysSoAndEachSessionRecordsItsDigest) {
  const std::string path = fresh_ledger("rebuilt");
  const LedgerOptions options{path, false, {}};
  // The first session plays 3 pieces of 6, then is "stopped" (here: a batch of 3).
  std::string said = stderr_of(
      [&] { run_recorded_batch(counting_batch(3), &options, identity_with("aaaaaaaaaaaaaaaa")); });
  EXPECT_EQ(said, "") << "a new ledger has nothing to compare";
  // The stored identity has no digest; its pieces are 0, 1, 2.
  const auto stored = column(path, "SELECT identity FROM run");
  ASSERT_EQ(stored.size(), 1u);
  EXPECT_FALSE(json::parse(stored[0])["teams"]["home"].contains("plugin_digest"));
  // Its result is stored: remove it so that the same ledger resumes a longer batch.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "UPDATE run SET result = NULL, result_digest = NULL", nullptr, nullptr,
                         nullptr),
            SQLITE_OK);
  sqlite3_close(db);

  const LedgerOptions resume{path, true, {}};
  json result;
  said = stderr_of([&] {
    result = run_recorded_batch(counting_batch(6), &resume, identity_with("bbbbbbbbbbbbbbbb"));
  });
  EXPECT_NE(said.find("the plugin of team 'mine' has changed since the ledger '" + path +
                      "' was last written (library digest aaaaaaaaaaaaaaaa, now "
                      "bbbbbbbbbbbbbbbb): its 3 finished episodes were played with the old library "
                      "and are kept"),
            std::string::npos)
      << said;
  EXPECT_EQ(result["sum"], 0 + 1 + 2 + 3 + 4 + 5) << "the 3 kept and the 3 played";
  EXPECT_EQ(result["timing"]["pieces_from_ledger"], 3);
  const auto sessions = column(path, "SELECT plugins FROM sessions ORDER BY session");
  ASSERT_EQ(sessions.size(), 2u);
  EXPECT_EQ(json::parse(sessions[0]), json({{"mine", "aaaaaaaaaaaaaaaa"}}));
  EXPECT_EQ(json::parse(sessions[1]), json({{"mine", "bbbbbbbbbbbbbbbb"}}));
}

TEST(PluginDigests, ALedgerWithoutThePluginsColumnGetsItAndATeamWithoutPluginsWritesNull) {
  const std::string path = fresh_ledger("old_sessions");
  const json id = {{"command", "test"}, {"seed", 1}};
  {
    Ledger ledger = Ledger::open(path, id, false);
    ledger.record(0, {{"value", 0}});
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "ALTER TABLE sessions DROP COLUMN plugins", nullptr, nullptr, nullptr),
            SQLITE_OK)
      << "as a ledger of the binary before the column";
  sqlite3_close(db);
  {
    Ledger ledger = Ledger::open(path, id, true);
    EXPECT_FALSE(ledger.last_session_plugins().has_value());
    ledger.set_session_plugins({{"mine", "cccccccccccccccc"}});
    ledger.record(1, {{"value", 1}});
  }
  {
    Ledger ledger = Ledger::open(path, id, true);
    EXPECT_EQ(ledger.last_session_plugins(), json({{"mine", "cccccccccccccccc"}}));
    ledger.set_session_plugins(json::object());
    ledger.record(2, {{"value", 2}});
    EXPECT_THROW(ledger.set_session_plugins(json::object()), std::logic_error)
        << "the row is written with the session's first change";
  }
  EXPECT_EQ(column(path, "SELECT plugins FROM sessions ORDER BY session"),
            (std::vector<std::string>{"NULL", R"({"mine":"cccccccccccccccc"})", "NULL"}));
  Ledger ledger = Ledger::open(path, id, true);
  EXPECT_EQ(ledger.last_session_plugins(), json({{"mine", "cccccccccccccccc"}}))
      << "the newest session that had plugins";
}

}  // namespace
}  // namespace mslsim
