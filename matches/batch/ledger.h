// A crash-safe ledger of a batch (docs/design.md §5b, docs/ledger.md): one SQLite file in WAL mode
// that holds the run's identity, every finished piece's record and, once the batch is done, its
// result. A batch killed at any moment (SIGKILL included) and resumed from its ledger plays only
// the pieces not recorded, so its result is that of an uninterrupted run: nothing is lost (a piece
// is either recorded whole or played again) and nothing is counted twice (a piece has one row).
//
// Tables (schema mslsim.ledger/1, PRAGMA application_id kLedgerApplicationId, user_version 2):
//   run(id = 1, schema, identity, created_utc, result, finished_utc, digest, result_digest)
//                                                      the run; result NULL until done
//   pieces(piece INTEGER PRIMARY KEY, record TEXT, digest TEXT)   a finished piece's JSON record
//   sessions(session, started_utc, pieces_at_start, command_line, plugins)  each session that
//                                                      changed it; plugins: the digests of the
//                                                      plugin teams' libraries it played with
// Every stored identity, record and result carries its digest (ledger_digest.h), checked on
// every read: a mismatch is an InputError naming the ledger and the row.
//   and a kind's own table when given (games for tournaments, episodes for corners and sweeps):
//   one row a finished piece, its columns read from the record, written in the same transaction.
//
// A Ledger is used from one thread at a time (run_batch's `finished` hook is serialised).
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mslsim {

inline constexpr const char* kLedgerSchema = "mslsim.ledger/1";
inline constexpr int kLedgerSchemaVersion = 2;           // PRAGMA user_version (2: digests)
inline constexpr int kLedgerApplicationId = 0x4D534C4C;  // PRAGMA application_id: "MSLL"

// When pending records are committed: after this many pieces or this long after the first
// pending one, whichever comes first (checked at each record; flush() and finish() commit at
// once). A kill loses at most the pending pieces, which a resume plays again.
inline constexpr int kLedgerCommitPieces = 16;
inline constexpr std::chrono::milliseconds kLedgerCommitInterval{500};
// How long opening waits for another connection's write lock before calling the file locked.
inline constexpr std::chrono::milliseconds kLedgerLockWait{200};
// How long a commit waits for a reader's momentary lock (a WAL checkpoint) during the run.
inline constexpr std::chrono::milliseconds kLedgerBusyWait{5000};

// One column of a kind's own table, read from the record by a JSON pointer ("/outcome"). A
// missing value is NULL; an object or array is stored as its JSON text.
struct LedgerColumn {
  std::string name;
  std::string sql_type;  // TEXT, INTEGER, REAL
  std::string json_pointer;
};
struct LedgerTable {
  std::string
      name;  // e.g. games(home TEXT, ...); a `piece INTEGER PRIMARY KEY` column is added last
  std::vector<LedgerColumn> columns;
};

class Ledger {
 public:
  // Creates `path` with `identity` (a JSON object: the command, every argument and key that
  // changes results, the config hash, the binary version), or with resume=true reopens it and
  // checks the identity. Exit-2 errors (InputError) naming the file: exists without --resume;
  // --resume of a missing file; identity differs (the first differing key, both values); not a
  // ledger (foreign SQLite or not SQLite); corrupt; locked by another process. A new ledger is
  // built beside `path` and linked into place complete, so `path` never holds half a ledger.
  static Ledger open(const std::string& path, const nlohmann::json& identity, bool resume,
                     std::optional<LedgerTable> table = std::nullopt);

  Ledger(Ledger&&) noexcept;
  Ledger& operator=(Ledger&&) noexcept;
  ~Ledger();  // commits what is pending

  std::map<std::int64_t, nlohmann::json> done() const;  // finished pieces' records
  // This session's plugin teams {team name: library digest}, written in its sessions row (set it
  // before the first record; an empty object or null writes NULL), and the newest row's that has
  // any (docs/plugins.md "Plugins and the ledger").
  void set_session_plugins(const nlohmann::json& plugins);
  std::optional<nlohmann::json> last_session_plugins() const;
  // Durable within a bounded delay (kLedgerCommitPieces / kLedgerCommitInterval). A piece is
  // recorded once: a second record of it is a std::logic_error, and so is a record holding NaN
  // or infinity (JSON has no text for them). Doubles read back bit for bit.
  void record(std::int64_t piece, const nlohmann::json& record);
  void flush();                                  // commit what is pending now
  void finish(const nlohmann::json& result);     // the final result stored; marks the run complete
  std::optional<nlohmann::json> result() const;  // the stored result of a finished ledger
  const std::string& path() const;

 private:
  struct Impl;
  explicit Ledger(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// A ledger read without writing or locking it, finished or still being written by another
// process (`mslsim standings`). The same exit-2 errors as Ledger::open for a missing, foreign or
// corrupt file.
struct LedgerSnapshot {
  nlohmann::json identity;
  std::map<std::int64_t, nlohmann::json> records;
  std::optional<nlohmann::json> result;
};
LedgerSnapshot read_ledger(const std::string& path);

// The version of this binary for an identity: {"version": "0.1.0", "binary": FNV-1a 64 of the
// executable file}. Two builds that may play differently never share a ledger.
nlohmann::json binary_identity();

// This process's command line (from /proc/self/cmdline), each argument quoted for a POSIX shell
// where it needs it: what the ledger's sessions table keeps and the resume message prints.
std::vector<std::string> process_arguments();
std::string shell_command(const std::vector<std::string>& args);
std::string process_command_line();

}  // namespace mslsim
