#include "matches/tournament/tournament_ledger.h"

#include <filesystem>

#include <sqlite3.h>

#include "matches/config/config.h"
#include "matches/match/kpi.h"

namespace mslsim {

using nlohmann::json;

namespace {

// Each side's KPI columns: name suffix, SQL type, pointer below /kpi/<side>.
struct KpiColumn {
  const char* suffix;
  const char* sql_type;
  std::string pointer;
};

std::vector<KpiColumn> kpi_columns() {
  std::vector<KpiColumn> c = {{"shots", "INTEGER", "/shots"},
                              {"shots_on_target", "INTEGER", "/shots_on_target"},
                              {"passes", "INTEGER", "/passes"},
                              {"passes_completed", "INTEGER", "/passes_completed"},
                              {"pushes", "INTEGER", "/pushes"},
                              {"pushes_scored", "INTEGER", "/pushes_scored"},
                              {"possession_s", "REAL", "/possession_s"},
                              {"possession_share", "REAL", "/possession_share"}};
  static const char* const kSetPieceColumns[kSetPieceKinds] = {"kickoffs", "free_kicks", "goal_kicks",
                                                               "throw_ins", "corners",   "penalties"};
  for (int i = 0; i < kSetPieceKinds; ++i)
    c.push_back({kSetPieceColumns[i], "INTEGER",
                 "/set_pieces/" + std::string(to_string(static_cast<SetPieceKind>(i)))});
  c.push_back({"fouls", "INTEGER", "/fouls"});
  c.push_back({"distance_m", "REAL", "/distance_m"});
  return c;
}

}  // namespace

const std::vector<LedgerColumn>& games_columns() {
  static const std::vector<LedgerColumn> columns = [] {
    std::vector<LedgerColumn> c = {{"home", "TEXT", "/home"},           {"away", "TEXT", "/away"},
                                 {"game", "INTEGER", "/game"},        {"seed", "INTEGER", "/seed"},
                                 {"home_goals", "INTEGER", "/home_goals"}, {"away_goals", "INTEGER", "/away_goals"}};
    for (const char* side : {"home", "away"})
      for (const auto& k : kpi_columns())
        c.push_back({std::string(side) + "_" + k.suffix, k.sql_type, "/kpi/" + std::string(side) + k.pointer});
    c.push_back({"simulated_s", "REAL", "/simulated_s"});
    c.push_back({"failure", "TEXT", "/failure"});
    return c;
  }();
  return columns;
}

json game_from_row(const std::vector<std::pair<std::string, json>>& row) {
  json g = json::object();
  for (const auto& [name, value] : row) {
    if (value.is_null()) continue;
    for (const auto& c : games_columns())
      if (c.name == name) g[json::json_pointer(c.json_pointer)] = value;
  }
  return g;
}

LedgerTable games_table() { return {"games", games_columns()}; }

namespace {

// A read-only connection that waits for the writer's short transactions.
struct ReadConnection {
  sqlite3* db = nullptr;
  ~ReadConnection() { sqlite3_close(db); }
};

constexpr int kBusyTimeoutMs = 10000;

}  // namespace

std::vector<json> read_ledger_games(const std::string& path) {
  const std::string where = "ledger '" + path + "'";
  if (!std::filesystem::is_regular_file(path)) throw InputError(where + ": no such file");
  ReadConnection c;
  if (sqlite3_open_v2(path.c_str(), &c.db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK)
    throw InputError(where + ": cannot be opened: " + sqlite3_errmsg(c.db));
  sqlite3_busy_timeout(c.db, kBusyTimeoutMs);
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(c.db, "SELECT * FROM games ORDER BY game, home, away", -1, &stmt, nullptr) != SQLITE_OK) {
    const std::string why = sqlite3_errmsg(c.db);
    throw InputError(where + (why.find("no such table") != std::string::npos
                                  ? ": no games table (not a tournament ledger)"
                                  : ": not a readable ledger: " + why));
  }
  std::vector<json> games;
  int rc = SQLITE_OK;
  while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
    std::vector<std::pair<std::string, json>> row;
    for (int i = 0; i < sqlite3_column_count(stmt); ++i) {
      json v;
      switch (sqlite3_column_type(stmt, i)) {
        case SQLITE_INTEGER: v = static_cast<std::int64_t>(sqlite3_column_int64(stmt, i)); break;
        case SQLITE_FLOAT: v = sqlite3_column_double(stmt, i); break;
        case SQLITE_TEXT: v = std::string(reinterpret_cast<const char*>(sqlite3_column_text(stmt, i))); break;
        default: break;
      }
      row.emplace_back(sqlite3_column_name(stmt, i), std::move(v));
    }
    games.push_back(game_from_row(row));
  }
  const std::string why = rc == SQLITE_DONE ? "" : sqlite3_errmsg(c.db);
  sqlite3_finalize(stmt);
  if (rc != SQLITE_DONE) throw InputError(where + ": reading the games table failed: " + why);
  return games;
}

}  // namespace mslsim
