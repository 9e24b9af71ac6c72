// Inputs that once broke a reader (tests/fuzz/regressions/<reader>/, kept from the fuzzer's and
// the findings), and the fuzzers' seed corpus (tests/fuzz/corpus/<reader>/): read as the
// command line reads them, each is either accepted or refused with an InputError (exit 2) that
// names the file, never another exception or a crash. A regression must be refused.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <sqlite3.h>

#include "matches/batch/ledger.h"
#include "matches/batch/ledger_digest.h"
#include "matches/config/config.h"
#include "matches/config/guarded_json.h"
#include "matches/config/team_file.h"
#include "matches/corners/corner_analysis.h"
#include "matches/corners/corner_results.h"
#include "matches/match/log_file.h"
#include "matches/match/match_log.h"

namespace mslsim {
namespace {

namespace fs = std::filesystem;

const fs::path kFuzz = fs::path(MSLSIM_SOURCE_DIR) / "tests" / "fuzz";

std::vector<fs::path> inputs(const std::string& kind, const std::string& reader) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kFuzz / kind / reader)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

void read_as(const std::string& reader, const std::string& path) {
  if (reader == "config") {
    Config::defaults().merge_file(path);
  } else if (reader == "team") {
    load_team(path, Config::defaults());
  } else if (reader == "log") {
    MatchLogReader log(path);
    nlohmann::json record;
    while (log.next(record)) {
    }
  } else if (reader == "ledger_row") {  // the file's text as a piece's record, with its digest
    const std::string ledger = std::string(MSLSIM_TEST_TMPDIR) + "/fuzz_regression_ledger.sqlite";
    for (const char* s : {"", "-wal", "-shm"}) fs::remove(ledger + s);
    const nlohmann::json identity = {{"command", "fuzz"}};
    Ledger::open(ledger, identity, false).record(0, nlohmann::json::object());
    const std::string text = read_whole_file(path).value_or("");
    sqlite3* db = nullptr;
    sqlite3_open(ledger.c_str(), &db);
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db, "UPDATE pieces SET record = ?1, digest = ?2 WHERE piece = 0", -1, &s,
                       nullptr);
    const std::string digest = content_digest(identity.dump(), 0, text);
    sqlite3_bind_text(s, 1, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
    sqlite3_bind_text(s, 2, digest.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_step(s);
    sqlite3_finalize(s);
    sqlite3_close(db);
    try {
      read_ledger(ledger);
    } catch (const InputError& e) {
      throw InputError(path + ": " + e.what());  // named after the input, as the others are
    }
  } else {  // as merge, analyze and learn read a corners result (tests/fuzz/fuzz_result.cpp)
    const nlohmann::json result = read_corners_result(path);
    try {
      merge_corner_results({result});
      corner_analysis(result, {"receiver_line_dist"}, 3);
    } catch (const InputError& e) {
      throw InputError(path + ": " + e.what());
    }
  }
}

// "" when read, the refusal's message when refused; any other exception fails the test.
std::string outcome(const std::string& reader, const std::string& path) {
  try {
    read_as(reader, path);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

class FuzzInputs : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzInputs, RegressionsAreRefusedNamingTheFile) {
  const auto files = inputs("regressions", GetParam());
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) {
    const std::string why = outcome(GetParam(), f.string());
    EXPECT_NE(why.find(f.string()), std::string::npos)
        << f << " must be refused naming it, got: '" << why << "'";
  }
}

TEST_P(FuzzInputs, TheSeedCorpusIsRead) {
  for (const auto& f : inputs("corpus", GetParam()))
    EXPECT_EQ(outcome(GetParam(), f.string()), "") << f;
}

INSTANTIATE_TEST_SUITE_P(Readers, FuzzInputs,
                         ::testing::Values("config", "team", "log", "result", "ledger_row"));

}  // namespace
}  // namespace mslsim
