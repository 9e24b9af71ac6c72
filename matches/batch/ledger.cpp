#include "matches/batch/ledger.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "matches/config/config.h"
#include "matches/config/guarded_json.h"
#include "matches/batch/ledger_digest.h"

#ifndef MSLSIM_VERSION
#define MSLSIM_VERSION "unknown"
#endif

namespace mslsim {

using nlohmann::json;

namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw InputError("ledger '" + path + "': " + why);
}

struct DbCloser {
  void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
};
using Db = std::unique_ptr<sqlite3, DbCloser>;
struct StmtFinalizer {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using Stmt = std::unique_ptr<sqlite3_stmt, StmtFinalizer>;

// What an SQLite failure means for the user. While a ledger is being opened every failure is bad
// input (exit 2) that names the file; once it runs, a failure (a full disk) is an internal one.
[[noreturn]] void fail(sqlite3* db, int rc, const std::string& path, const std::string& doing,
                       bool opening) {
  const std::string msg = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  switch (rc & 0xff) {
    case SQLITE_NOTADB: refuse(path, "not an SQLite database, so not an mslsim ledger");
    case SQLITE_CORRUPT:
      refuse(path, "corrupt (" + msg + "): it cannot be resumed; start again with another file");
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      refuse(path, "locked by another process holding a write lock on it (" + msg +
                       "); wait for it or stop it");
    default: break;
  }
  if (opening) refuse(path, doing + ": " + msg);
  throw std::runtime_error("ledger '" + path + "': " + doing + ": " + msg);
}

class Connection {
 public:
  Connection(Db db, std::string path) : db_(std::move(db)), path_(std::move(path)) {}
  sqlite3* get() const { return db_.get(); }
  const std::string& path() const { return path_; }
  bool opening = true;

  void check(int rc, const std::string& doing) const {
    if (rc != SQLITE_OK && rc != SQLITE_ROW && rc != SQLITE_DONE)
      fail(db_.get(), rc, path_, doing, opening);
  }
  void exec(const std::string& sql) const {
    check(sqlite3_exec(db_.get(), sql.c_str(), nullptr, nullptr, nullptr), sql);
  }
  Stmt prepare(const std::string& sql) const {
    sqlite3_stmt* s = nullptr;
    check(sqlite3_prepare_v3(db_.get(), sql.c_str(), -1, SQLITE_PREPARE_PERSISTENT, &s, nullptr),
          sql);
    return Stmt(s);
  }
  // Steps a statement: true while it has a row.
  bool step(sqlite3_stmt* s, const std::string& doing) const {
    const int rc = sqlite3_step(s);
    check(rc, doing);
    return rc == SQLITE_ROW;
  }
  // The first column of the first row of a query, as text (nothing for no row or NULL).
  std::optional<std::string> text(const std::string& sql) const {
    const Stmt s = prepare(sql);
    if (!step(s.get(), sql) || sqlite3_column_type(s.get(), 0) == SQLITE_NULL) return std::nullopt;
    return std::string(reinterpret_cast<const char*>(sqlite3_column_text(s.get(), 0)));
  }
  std::int64_t integer(const std::string& sql) const {
    const Stmt s = prepare(sql);
    return step(s.get(), sql) ? sqlite3_column_int64(s.get(), 0) : 0;
  }

 private:
  Db db_;
  std::string path_;
};

Connection connect(const std::string& path, int flags) {
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &raw, flags, nullptr);
  Db db(raw);
  if (rc != SQLITE_OK) fail(db.get(), rc, path, "cannot be opened", true);
  sqlite3_extended_result_codes(db.get(), 0);
  return Connection(std::move(db), path);
}

// An identifier of the code's own tables and columns, quoted; never user text.
std::string identifier(const std::string& name) {
  const bool ok = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0])) &&
                  std::all_of(name.begin(), name.end(), [](char c) {
                    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                  });
  if (!ok) throw std::logic_error("ledger: '" + name + "' is not a plain SQL identifier");
  return "\"" + name + "\"";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

void require_finite(const json& j, std::int64_t piece) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    throw std::logic_error("ledger: piece " + std::to_string(piece) +
                           "'s record holds NaN or infinity");
  if (j.is_structured())
    for (const auto& v : j) require_finite(v, piece);
}

void bind_text(sqlite3_stmt* s, int i, const std::string& text) {
  sqlite3_bind_text(s, i, text.c_str(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
}

// A JSON value into an SQLite parameter, keeping its type (an object or array as JSON text).
void bind_value(sqlite3_stmt* s, int i, const json* v) {
  if (!v || v->is_null())
    sqlite3_bind_null(s, i);
  else if (v->is_boolean())
    sqlite3_bind_int(s, i, v->get<bool>() ? 1 : 0);
  else if (v->is_number_integer() &&
           (!v->is_number_unsigned() || v->get<std::uint64_t>() <= INT64_MAX))
    sqlite3_bind_int64(s, i, v->get<std::int64_t>());
  else if (v->is_number_float())
    sqlite3_bind_double(s, i, v->get<double>());
  else if (v->is_string())
    bind_text(s, i, v->get_ref<const std::string&>());
  else
    bind_text(s, i, v->dump());
}

std::string create_table_sql(const LedgerTable& t) {
  std::string sql = "CREATE TABLE " + identifier(t.name) + "(";
  for (const auto& c : t.columns) {
    const bool type_ok =
        !c.sql_type.empty() && std::all_of(c.sql_type.begin(), c.sql_type.end(), [](char ch) {
          return std::isalpha(static_cast<unsigned char>(ch));
        });
    if (!type_ok) throw std::logic_error("ledger: '" + c.sql_type + "' is not an SQL column type");
    sql += identifier(c.name) + " " + c.sql_type + ", ";
  }
  return sql + "piece INTEGER PRIMARY KEY REFERENCES pieces(piece))";
}

std::string column_list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

// The first key whose value differs ("teams.home.config_hash"), objects compared key by key.
std::optional<std::string> first_difference(const json& ledger, const json& here,
                                            const std::string& prefix = "") {
  if (!ledger.is_object() || !here.is_object()) {
    if (ledger == here) return std::nullopt;
    return "\"" + prefix + "\" is " + ledger.dump() + " in the ledger, " + here.dump() +
           " in this command";
  }
  std::vector<std::string> keys;
  for (const auto& [k, v] : ledger.items()) keys.push_back(k);
  for (const auto& [k, v] : here.items())
    if (!ledger.contains(k)) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  for (const auto& k : keys) {
    const std::string key = prefix.empty() ? k : prefix + "." + k;
    if (!ledger.contains(k))
      return "\"" + key + "\" is absent from the ledger, " + here[k].dump() + " in this command";
    if (!here.contains(k))
      return "\"" + key + "\" is " + ledger[k].dump() + " in the ledger, absent from this command";
    if (auto d = first_difference(ledger[k], here[k], key)) return d;
  }
  return std::nullopt;
}

std::vector<std::string> table_columns(const Connection& c, const std::string& table) {
  std::vector<std::string> names;
  const Stmt s = c.prepare("SELECT name FROM pragma_table_info(?1) ORDER BY cid");
  bind_text(s.get(), 1, table);
  while (c.step(s.get(), "reading the tables"))
    names.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(s.get(), 0)));
  return names;
}

// Is this an mslsim ledger of a schema this binary reads? (Not SQLite, foreign, corrupt: refused.)
void check_is_ledger(const Connection& c, bool quick_check) {
  const std::int64_t app = c.integer("PRAGMA application_id");
  if (app != kLedgerApplicationId) {
    if (c.integer("SELECT count(*) FROM sqlite_schema") == 0)
      refuse(c.path(), "an empty SQLite database, not an mslsim ledger");
    refuse(c.path(), "an SQLite database of something else, not an mslsim ledger (application_id " +
                         std::to_string(app) + ")");
  }
  if (quick_check) {
    const auto verdict = c.text("PRAGMA quick_check");
    if (verdict != "ok")
      refuse(c.path(), "corrupt (" + verdict.value_or("no verdict") + "): it cannot be resumed");
  }
  const std::int64_t version = c.integer("PRAGMA user_version");
  if (version < kLedgerSchemaVersion)
    refuse(c.path(),
           "written by an older mslsim (ledger schema version " + std::to_string(version) +
               ", without digests); this binary reads version " +
               std::to_string(kLedgerSchemaVersion) + ": start the run again with another file");
  if (version > kLedgerSchemaVersion)
    refuse(c.path(), "written by a newer mslsim (ledger schema version " + std::to_string(version) +
                         "; this binary reads up to " + std::to_string(kLedgerSchemaVersion) + ")");
  const std::vector<std::string> run = table_columns(c, "run"), pieces = table_columns(c, "pieces");
  if (run.empty() || pieces.empty())
    refuse(c.path(), "carries the mslsim application id but has no run or pieces table");
  if (c.text("SELECT schema FROM run WHERE id = 1") != std::string(kLedgerSchema))
    refuse(c.path(), "not a " + std::string(kLedgerSchema) +
                         " ledger (its run table has no such schema row)");
}

json parse_stored(const Connection& c, const std::string& text, const std::string& what) {
  try {
    return read_guarded_json(text, what);
  } catch (const InputError& e) {
    refuse(c.path(), std::string("corrupt: ") + e.what());
  }
}

// The stored identity, checked against its digest: its text (what every other digest is keyed
// with) and its JSON.
std::pair<std::string, json> read_identity(const Connection& c) {
  const Stmt s = c.prepare("SELECT identity, digest FROM run WHERE id = 1");
  if (!c.step(s.get(), "reading the identity")) refuse(c.path(), "corrupt: no run row");
  const char* text = reinterpret_cast<const char*>(sqlite3_column_text(s.get(), 0));
  const char* digest = reinterpret_cast<const char*>(sqlite3_column_text(s.get(), 1));
  const std::string identity = text ? text : "";
  if (!digest || identity_digest(identity) != digest)
    refuse(c.path(),
           "run row: the identity does not match its digest (the ledger was edited); it cannot be "
           "trusted");
  return {identity, parse_stored(c, identity, "the identity")};
}

std::map<std::int64_t, json> read_records(const Connection& c, const std::string& identity) {
  std::map<std::int64_t, json> out;
  const Stmt s = c.prepare("SELECT piece, record, digest FROM pieces ORDER BY piece");
  while (c.step(s.get(), "reading the pieces")) {
    const std::int64_t piece = sqlite3_column_int64(s.get(), 0);
    const char* raw = reinterpret_cast<const char*>(sqlite3_column_text(s.get(), 1));
    const char* digest = reinterpret_cast<const char*>(sqlite3_column_text(s.get(), 2));
    const std::string text = raw ? raw : "";
    if (!digest || content_digest(identity, piece, text) != digest)
      refuse(c.path(), "pieces row " + std::to_string(piece) +
                           ": the record does not match its digest (edited, moved, or copied from "
                           "another ledger)");
    out.emplace_hint(out.end(), piece,
                     parse_stored(c, text, "pieces row " + std::to_string(piece) + "'s record"));
  }
  return out;
}

std::optional<json> read_result(const Connection& c, const std::string& identity) {
  const Stmt s = c.prepare("SELECT result, result_digest FROM run WHERE id = 1");
  if (!c.step(s.get(), "reading the result") || sqlite3_column_type(s.get(), 0) == SQLITE_NULL)
    return std::nullopt;
  const std::string text = reinterpret_cast<const char*>(sqlite3_column_text(s.get(), 0));
  const char* digest = reinterpret_cast<const char*>(sqlite3_column_text(s.get(), 1));
  if (!digest || content_digest(identity, kResultPiece, text) != digest)
    refuse(c.path(), "run row: the stored result does not match its digest (edited or forged)");
  return parse_stored(c, text, "the result");
}

// A kind's own table and the pieces agree row for row (a deleted or added row is an edit).
void check_table_matches_pieces(const Connection& c, const std::string& table) {
  const std::string t = identifier(table);
  const std::pair<std::string, std::string> checks[] = {
      {"SELECT piece FROM " + t +
           " WHERE piece NOT IN (SELECT piece FROM pieces) ORDER BY piece LIMIT 1",
       " has no record in pieces (the pieces row was deleted)"},
      {"SELECT piece FROM pieces WHERE piece NOT IN (SELECT piece FROM " + t +
           ") ORDER BY piece LIMIT 1",
       " has no row in " + table + " (that row was deleted)"}};
  for (const auto& [sql, what] : checks) {
    const Stmt s = c.prepare(sql);
    if (c.step(s.get(), "comparing " + table + " with pieces"))
      refuse(c.path(), table + " and pieces disagree: piece " +
                           std::to_string(sqlite3_column_int64(s.get(), 0)) + what);
  }
}

void remove_with_sidecars(const std::string& path) {
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path + suffix, ec);
}

// On disk before it matters (a power cut; a kill alone loses nothing the kernel has).
void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// A new ledger: built complete under a temporary name beside `path`, then hard-linked into place
// (which fails when `path` appeared meanwhile) so that a kill never leaves half a ledger there.
void create_ledger(const std::string& path, const json& identity,
                   const std::optional<LedgerTable>& table) {
  const std::string tmp =
      path + ".creating." + std::to_string(::getpid());  // one a process: racers never share it
  remove_with_sidecars(tmp);
  {
    Connection c = connect(tmp, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    try {
      c.exec("PRAGMA synchronous = OFF");  // synced once below, before it is linked into place
      c.exec("PRAGMA journal_mode = WAL");
      c.exec("BEGIN IMMEDIATE");
      c.exec("PRAGMA application_id = " + std::to_string(kLedgerApplicationId));
      c.exec("PRAGMA user_version = " + std::to_string(kLedgerSchemaVersion));
      c.exec(
          "CREATE TABLE run(id INTEGER PRIMARY KEY CHECK (id = 1), schema TEXT NOT NULL, identity "
          "TEXT NOT NULL, "
          "created_utc TEXT NOT NULL, result TEXT, finished_utc TEXT, digest TEXT NOT NULL, "
          "result_digest TEXT)");
      c.exec(
          "CREATE TABLE pieces(piece INTEGER PRIMARY KEY, record TEXT NOT NULL, digest TEXT NOT "
          "NULL)");
      c.exec(
          "CREATE TABLE sessions(session INTEGER PRIMARY KEY, started_utc TEXT NOT NULL, "
          "pieces_at_start INTEGER NOT NULL, command_line TEXT, plugins TEXT)");
      if (table) c.exec(create_table_sql(*table));
      const Stmt s = c.prepare(
          "INSERT INTO run(id, schema, identity, created_utc, digest) VALUES (1, ?1, ?2, ?3, ?4)");
      bind_text(s.get(), 1, kLedgerSchema);
      bind_text(s.get(), 2, identity.dump());
      bind_text(s.get(), 3, utc_now());
      bind_text(s.get(), 4, identity_digest(identity.dump()));
      c.step(s.get(), "writing the identity");
      c.exec("COMMIT");
    } catch (...) {
      remove_with_sidecars(tmp);
      throw;
    }
  }  // closed: the WAL is checkpointed into the file and removed
  sync_file(tmp);
  if (::link(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    if (err == EEXIST) {  // it did not exist when this command began: another one created it since
      remove_with_sidecars(tmp);
      refuse(path,
             "was created a moment ago by another mslsim starting the same ledger; that one runs "
             "it, this one "
             "does not (add --resume once it has ended to continue it, or give another --ledger "
             "file)");
    }
    std::error_code ec;  // a file system without hard links: rename (the check above stands)
    fs::rename(tmp, path, ec);
    if (ec) {
      remove_with_sidecars(tmp);
      refuse(path, "cannot be created: " + ec.message());
    }
  } else {
    ::unlink(tmp.c_str());
  }
  sync_file(fs::absolute(path).parent_path().string());  // the new name itself
}

class LockFile {
 public:
  LockFile() = default;
  explicit LockFile(int fd) : fd_(fd) {}
  LockFile(LockFile&& o) noexcept : fd_(std::exchange(o.fd_, -1)) {}
  LockFile& operator=(LockFile&& o) noexcept {
    std::swap(fd_, o.fd_);
    return *this;
  }
  ~LockFile() {
    if (fd_ >= 0) ::close(fd_);
  }

 private:
  int fd_ = -1;
};

// One writer a ledger: an advisory lock (flock, independent of SQLite's own fcntl locks) held as
// long as the ledger is open, so a second mslsim on the same file is refused at once. It is
// released only after SQLite has closed the file (closing a descriptor drops a process's fcntl
// locks on that file).
LockFile lock_ledger(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) refuse(path, std::string("cannot be opened: ") + std::strerror(errno));
  LockFile lock(fd);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
    refuse(path,
           "in use by another mslsim process (it holds the ledger's lock); wait for it to end or "
           "stop it");
  return lock;
}

}  // namespace

struct Ledger::Impl {
  LockFile lock;  // declared first: released last
  Connection db;
  std::optional<LedgerTable> table;
  std::vector<json::json_pointer> pointers;
  Stmt insert_piece, insert_row;
  std::string identity;  // the stored identity's text: what every digest is keyed with
  json session_plugins;  // this session's plugin digests (set_session_plugins)
  bool in_transaction = false, finished = false, session_noted = false;
  int pending = 0;
  std::chrono::steady_clock::time_point since;

  Impl(LockFile l, Connection c, std::optional<LedgerTable> t)
      : lock(std::move(l)), db(std::move(c)), table(std::move(t)) {}
  ~Impl() {
    try {
      commit();
    } catch (...) {  // a destructor must not throw; what was committed stays
    }
  }
  void begin() {
    if (in_transaction) return;
    db.exec("BEGIN IMMEDIATE");
    in_transaction = true;
    pending = 0;
    since = std::chrono::steady_clock::now();
    if (!session_noted) note_session();
  }
  // The session's row, written with this session's first change: a resume refused before it
  // does any work leaves the file as it was.
  void note_session() {
    // A ledger made before sessions had their plugins gets the column (additive: older binaries
    // read the rows as before).
    const auto columns = table_columns(db, "sessions");
    if (std::find(columns.begin(), columns.end(), "plugins") == columns.end())
      db.exec("ALTER TABLE sessions ADD COLUMN plugins TEXT");
    const Stmt s = db.prepare(
        "INSERT INTO sessions(started_utc, pieces_at_start, command_line, plugins) VALUES (?1, "
        "(SELECT count(*) FROM pieces), ?2, ?3)");
    bind_text(s.get(), 1, utc_now());
    bind_text(s.get(), 2, process_command_line());
    if (session_plugins.is_object() && !session_plugins.empty())
      bind_text(s.get(), 3, session_plugins.dump());
    else
      sqlite3_bind_null(s.get(), 3);
    db.step(s.get(), "recording the session");
    session_noted = true;
  }
  void commit() {
    if (!in_transaction) return;
    db.exec("COMMIT");
    in_transaction = false;
    pending = 0;
  }
};

Ledger::Ledger(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Ledger::Ledger(Ledger&&) noexcept = default;
Ledger& Ledger::operator=(Ledger&&) noexcept = default;
Ledger::~Ledger() = default;

Ledger Ledger::open(const std::string& path, const json& identity, bool resume,
                    std::optional<LedgerTable> table) {
  if (!identity.is_object()) throw std::logic_error("ledger: the identity must be a JSON object");
  if (table) create_table_sql(*table);  // checks the identifiers before anything is written
  std::error_code ec;
  const bool exists = fs::exists(fs::symlink_status(path, ec)) || fs::exists(path, ec);
  if (!resume && exists)
    refuse(path, "already exists: add --resume to continue it, or remove it to start again");
  if (resume && !exists)
    refuse(path, "does not exist: there is nothing to resume (leave out --resume to start it)");
  if (fs::is_directory(path, ec)) refuse(path, "is a directory, not a ledger");
  if (!resume) create_ledger(path, identity, table);

  LockFile lock = lock_ledger(path);
  auto impl = std::make_unique<Impl>(std::move(lock), connect(path, SQLITE_OPEN_READWRITE),
                                     std::move(table));
  const Connection& c = impl->db;
  sqlite3_busy_timeout(c.get(), static_cast<int>(kLedgerLockWait.count()));
  check_is_ledger(c, resume);
  const auto [stored_text, stored] = read_identity(c);
  impl->identity = stored_text;
  if (const auto diff = first_difference(stored, identity)) {
    const auto started = c.text("SELECT command_line FROM sessions ORDER BY session LIMIT 1");
    refuse(path, "belongs to another run: " + *diff +
                     ". Resume it with the command that started it and --resume" +
                     (started ? " (it was started as: " + *started + ")" : "") +
                     ", or give another --ledger file");
  }
  if (impl->table) {
    std::vector<std::string> expected;
    for (const auto& col : impl->table->columns) expected.push_back(col.name);
    expected.emplace_back("piece");
    const auto found = table_columns(c, impl->table->name);
    if (found != expected)
      refuse(path, "its table " + impl->table->name + " has columns (" + column_list(found) +
                       "), expected (" + column_list(expected) + ")");
  }
  // Everything stored must match its digest, and a kind's table its pieces, before any work.
  if (impl->table) check_table_matches_pieces(c, impl->table->name);
  read_records(c, impl->identity);
  impl->finished = read_result(c, impl->identity).has_value();
  // Another connection's write lock shows here (a WAL database lets it read above).
  c.exec("PRAGMA synchronous = NORMAL");  // WAL: a commit survives a kill; a power cut may drop the
                                          // last few
  c.exec("BEGIN IMMEDIATE");
  c.exec("ROLLBACK");  // nothing written: the session's row waits for the first change
  sqlite3_busy_timeout(c.get(), static_cast<int>(kLedgerBusyWait.count()));
  impl->insert_piece = c.prepare("INSERT INTO pieces(piece, record, digest) VALUES (?1, ?2, ?3)");
  if (impl->table) {
    std::vector<std::string> names;
    for (const LedgerColumn& col : impl->table->columns) {
      names.push_back(identifier(col.name));
      impl->pointers.emplace_back(col.json_pointer);
    }
    names.emplace_back("piece");
    std::string params;  // ?1,?2,...
    for (std::size_t i = 1; i <= names.size(); ++i) {
      params += i > 1 ? ",?" : "?";
      params += std::to_string(i);
    }
    impl->insert_row = c.prepare("INSERT INTO " + identifier(impl->table->name) + "(" +
                                 column_list(names) + ") VALUES (" + params + ")");
  }
  impl->db.opening = false;
  return Ledger(std::move(impl));
}

void Ledger::set_session_plugins(const json& plugins) {
  if (impl_->session_noted)
    throw std::logic_error("ledger: the session's plugins are set after its first change");
  impl_->session_plugins = plugins;
}

std::optional<json> Ledger::last_session_plugins() const {
  const auto columns = table_columns(impl_->db, "sessions");
  if (std::find(columns.begin(), columns.end(), "plugins") == columns.end()) return std::nullopt;
  const auto text = impl_->db.text(
      "SELECT plugins FROM sessions WHERE plugins IS NOT NULL ORDER BY session DESC LIMIT 1");
  if (!text) return std::nullopt;
  return parse_stored(impl_->db, *text, "the sessions table's plugins");
}

std::map<std::int64_t, json> Ledger::done() const {
  return read_records(impl_->db, impl_->identity);
}

void Ledger::record(std::int64_t piece, const json& record) {
  Impl& m = *impl_;
  if (m.finished)
    throw std::logic_error("ledger: piece " + std::to_string(piece) + " recorded after finish()");
  require_finite(record, piece);
  m.begin();
  sqlite3_stmt* s = m.insert_piece.get();
  sqlite3_reset(s);
  sqlite3_bind_int64(s, 1, piece);
  const std::string text =
      record.dump();  // nlohmann writes the shortest text that reads back bit for bit
  bind_text(s, 2, text);
  bind_text(s, 3, content_digest(m.identity, piece, text));
  const int rc = sqlite3_step(s);
  sqlite3_reset(s);
  if ((rc & 0xff) == SQLITE_CONSTRAINT)
    throw std::logic_error("ledger: piece " + std::to_string(piece) + " recorded twice");
  m.db.check(rc, "recording piece " + std::to_string(piece));
  if (m.table) {
    sqlite3_stmt* r = m.insert_row.get();
    sqlite3_reset(r);
    for (std::size_t i = 0; i < m.pointers.size(); ++i)
      bind_value(r, static_cast<int>(i + 1),
                 record.contains(m.pointers[i]) ? &record.at(m.pointers[i]) : nullptr);
    sqlite3_bind_int64(r, static_cast<int>(m.pointers.size() + 1), piece);
    const int rrc = sqlite3_step(r);
    sqlite3_reset(r);
    m.db.check(rrc, "recording piece " + std::to_string(piece) + " in " + m.table->name);
  }
  if (++m.pending >= kLedgerCommitPieces ||
      std::chrono::steady_clock::now() - m.since >= kLedgerCommitInterval)
    m.commit();
}

void Ledger::flush() { impl_->commit(); }

void Ledger::finish(const json& result) {
  Impl& m = *impl_;
  m.begin();
  const Stmt s = m.db.prepare(
      "UPDATE run SET result = ?1, finished_utc = ?2, result_digest = ?3 WHERE id = 1");
  const std::string text = result.dump();
  bind_text(s.get(), 1, text);
  bind_text(s.get(), 2, utc_now());
  bind_text(s.get(), 3, content_digest(m.identity, kResultPiece, text));
  m.db.step(s.get(), "storing the result");
  m.commit();
  m.finished = true;
  // Everything into the main file, so that the .sqlite alone is the whole ledger. A reader
  // holding a snapshot may keep part of the WAL: that is fine, it is checkpointed at close.
  sqlite3_wal_checkpoint_v2(m.db.get(), nullptr, SQLITE_CHECKPOINT_TRUNCATE, nullptr, nullptr);
}

std::optional<json> Ledger::result() const { return read_result(impl_->db, impl_->identity); }

const std::string& Ledger::path() const { return impl_->db.path(); }

LedgerSnapshot read_ledger(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) refuse(path, "does not exist");
  if (fs::is_directory(path, ec)) refuse(path, "is a directory, not a ledger");
  Connection c = connect(path, SQLITE_OPEN_READONLY);
  sqlite3_busy_timeout(c.get(), static_cast<int>(kLedgerBusyWait.count()));
  c.exec("BEGIN");  // one snapshot: the identity, records and result agree
  check_is_ledger(c, false);
  LedgerSnapshot snap;
  const auto [identity_text, identity] = read_identity(c);
  snap.identity = identity;
  snap.records = read_records(c, identity_text);
  snap.result = read_result(c, identity_text);
  c.exec("COMMIT");
  return snap;
}

json binary_identity() {
  static const json identity = [] {
    const auto digest = file_digest("/proc/self/exe");  // the running executable's bytes
    return json{{"version", MSLSIM_VERSION}, {"binary", digest.value_or("unknown")}};
  }();
  return identity;
}

std::vector<std::string> process_arguments() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::vector<std::string> args;
  std::string arg;
  while (std::getline(in, arg, '\0')) args.push_back(arg);
  return args;
}

std::string shell_command(const std::vector<std::string>& args) {
  std::string out;
  for (const auto& a : args) {
    const bool plain = !a.empty() && std::all_of(a.begin(), a.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || std::strchr("-_./=,:+@%", ch);
    });
    std::string quoted = "'";
    for (char ch : a) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    out += (out.empty() ? "" : " ") + (plain ? a : quoted + "'");
  }
  return out;
}

std::string process_command_line() { return shell_command(process_arguments()); }

}  // namespace mslsim
