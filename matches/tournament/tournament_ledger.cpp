#include "matches/tournament/tournament_ledger.h"

#include <filesystem>
#include <set>
#include <string_view>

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
  static const char* const kSetPieceColumns[kSetPieceKinds] = {
      "kickoffs", "free_kicks", "goal_kicks", "throw_ins", "corners", "penalties"};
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
    std::vector<LedgerColumn> c = {{"home", "TEXT", "/home"},
                                   {"away", "TEXT", "/away"},
                                   {"game", "INTEGER", "/game"},
                                   {"seed", "INTEGER", "/seed"},
                                   {"home_goals", "INTEGER", "/home_goals"},
                                   {"away_goals", "INTEGER", "/away_goals"}};
    for (const char* side : {"home", "away"})
      for (const auto& k : kpi_columns())
        c.push_back({std::string(side) + "_" + k.suffix, k.sql_type,
                     "/kpi/" + std::string(side) + k.pointer});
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

namespace {
std::vector<std::pair<std::int64_t, json>> read_game_rows(const std::string& path);
}  // namespace

std::vector<json> read_ledger_games(const std::string& path) {
  std::vector<json> games;
  for (auto& [piece, game] : read_game_rows(path)) games.push_back(std::move(game));
  return games;
}

VerifiedGames read_verified_games(const std::string& path) {
  // The table before the snapshot: every row read has its record in the later snapshot (a record
  // and its row commit together), while a record without a row may be a game finished between.
  const auto rows = read_game_rows(path);
  VerifiedGames out{read_ledger(path), {}};
  const LedgerSnapshot& ledger = out.ledger;
  std::vector<json>& games = out.games;
  std::set<std::string> teams;
  if (ledger.identity.contains("teams") && ledger.identity["teams"].is_array())
    for (const auto& t : ledger.identity["teams"])
      if (t.is_object() && t.contains("name") && t["name"].is_string())
        teams.insert(t["name"].get<std::string>());
  for (const auto& [piece, game] : rows) {
    const std::string row = "ledger '" + path + "': games row of piece " + std::to_string(piece);
    const auto record = ledger.records.find(piece);
    if (record == ledger.records.end())
      throw InputError(row + " has no record in pieces (the ledger was edited)");
    json expected = json::object();  // the record's values where the table keeps them
    for (const auto& c : games_columns()) {
      const json::json_pointer at(c.json_pointer);
      if (record->second.contains(at) && !record->second.at(at).is_null())
        expected[at] = record->second.at(at);
    }
    if (expected != game) throw InputError(row + " differs from its record (the table was edited)");
    for (const char* side : {"home_goals", "away_goals"})
      if (game.contains(side) &&
          (!game[side].is_number_integer() || game[side].get<std::int64_t>() < 0))
        throw InputError(row + ": " + side + " " + game[side].dump() + " is impossible");
    for (const char* side : {"home", "away"})
      if (!game.contains(side) || !game[side].is_string() ||
          (!teams.empty() && !teams.count(game[side].get<std::string>())))
        throw InputError(row + ": " + side + " " +
                         (game.contains(side) ? game[side].dump() : std::string("missing")) +
                         " is not an entrant of the run");
    if (game["home"] == game["away"])
      throw InputError(row + ": a team cannot play itself (" + game["home"].dump() + ")");
    games.push_back(game);
  }
  if (ledger.result && rows.size() != ledger.records.size())  // finished: nothing is on its way
    throw InputError("ledger '" + path + "': " + std::to_string(ledger.records.size()) +
                     " pieces but " + std::to_string(rows.size()) +
                     " games rows (the ledger was edited)");
  return out;
}

namespace {
std::vector<std::pair<std::int64_t, json>> read_game_rows(const std::string& path) {
  const std::string where = "ledger '" + path + "'";
  if (!std::filesystem::is_regular_file(path)) throw InputError(where + ": no such file");
  ReadConnection c;
  if (sqlite3_open_v2(path.c_str(), &c.db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK)
    throw InputError(where + ": cannot be opened: " + sqlite3_errmsg(c.db));
  sqlite3_busy_timeout(c.db, kBusyTimeoutMs);
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(c.db, "SELECT * FROM games ORDER BY game, home, away", -1, &stmt,
                         nullptr) != SQLITE_OK) {
    const std::string why = sqlite3_errmsg(c.db);
    throw InputError(where + (why.find("no such table") != std::string::npos
                                  ? ": no games table (not a tournament ledger)"
                                  : ": not a readable ledger: " + why));
  }
  std::vector<std::pair<std::int64_t, json>> games;
  int rc = SQLITE_OK;
  while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
    std::vector<std::pair<std::string, json>> row;
    std::int64_t piece = -1;
    for (int i = 0; i < sqlite3_column_count(stmt); ++i) {
      json v;
      switch (sqlite3_column_type(stmt, i)) {
        case SQLITE_INTEGER: v = static_cast<std::int64_t>(sqlite3_column_int64(stmt, i)); break;
        case SQLITE_FLOAT: v = sqlite3_column_double(stmt, i); break;
        case SQLITE_TEXT:
          v = std::string(reinterpret_cast<const char*>(sqlite3_column_text(stmt, i)));
          break;
        default: break;
      }
      if (std::string_view(sqlite3_column_name(stmt, i)) == "piece" && v.is_number_integer())
        piece = v.get<std::int64_t>();
      row.emplace_back(sqlite3_column_name(stmt, i), std::move(v));
    }
    games.emplace_back(piece, game_from_row(row));
  }
  const std::string why = rc == SQLITE_DONE ? "" : sqlite3_errmsg(c.db);
  sqlite3_finalize(stmt);
  if (rc != SQLITE_DONE) throw InputError(where + ": reading the games table failed: " + why);
  return games;
}
}  // namespace

}  // namespace mslsim
