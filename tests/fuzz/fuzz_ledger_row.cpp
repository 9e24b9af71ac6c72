// libFuzzer: a ledger's piece record (its text with a matching digest, so that the fuzzer
// reaches the reader behind the digest check) read as resume and standings read it.
#include <sqlite3.h>

#include "matches/batch/ledger.h"
#include "matches/batch/ledger_digest.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

const nlohmann::json kIdentity = {{"command", "fuzz"}};

// One ledger a process, with one piece whose record each input replaces.
const std::string& ledger_path() {
  static const std::string path = [] {
    const std::string p = "/tmp/mslsim_fuzz_ledger_" + std::to_string(::getpid()) + ".sqlite";
    for (const char* s : {"", "-wal", "-shm"}) std::remove((p + s).c_str());
    mslsim::Ledger l = mslsim::Ledger::open(p, kIdentity, false);
    l.record(0, nlohmann::json::object());
    return p;
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = ledger_path();
  const std::string text(reinterpret_cast<const char*>(data), size);
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, "UPDATE pieces SET record = ?1, digest = ?2 WHERE piece = 0", -1, &s,
                     nullptr);
  const std::string digest = mslsim::content_digest(kIdentity.dump(), 0, text);
  sqlite3_bind_text(s, 1, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 2, digest.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_step(s);
  sqlite3_finalize(s);
  sqlite3_close(db);
  return mslsim::fuzz::accepted_or_refused([&] { mslsim::read_ledger(path); });
}
