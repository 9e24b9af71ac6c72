// The tournament's ledger (DESIGN §5b): its `games` table, one row a finished game, and the
// seam to the ledger of matches/ledger.h (corners, sweeps and tournaments share it), and the
// reader behind `mslsim standings LEDGER`, which reads the games table back, also while a
// tournament is still writing it (SQLite WAL: readers never block the writer).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mslsim {

// One column of the games table and where its value sits in a game record.
struct GameColumn {
  std::string name;
  std::string sql_type;  // TEXT, INTEGER, REAL
  std::string json_pointer;
};

// home TEXT, away TEXT, game INTEGER, seed INTEGER, home_goals INTEGER, away_goals INTEGER
// (DESIGN §5b), then each side's KPIs (home_shots, ..., away_distance_m; matches/kpi.h),
// simulated_s REAL and failure TEXT (NULL for a game played to its end).
const std::vector<GameColumn>& games_columns();

// A game record from one row of the games table (the columns' values at their pointers; NULL
// values left out).
nlohmann::json game_from_row(const std::vector<std::pair<std::string, nlohmann::json>>& row);

// What the tournament asks of a ledger.
class GameLedger {
 public:
  virtual ~GameLedger() = default;
  virtual std::map<std::int64_t, nlohmann::json> done() const = 0;  // games finished before
  virtual void record(std::int64_t piece, const nlohmann::json& game) = 0;
  virtual void flush() = 0;
  virtual void finish(const nlohmann::json& result) = 0;
  virtual std::optional<nlohmann::json> result() const = 0;  // the result of a finished ledger
};

// Whether this build has the ledger (matches/ledger.h); without it --ledger is refused.
bool game_ledger_available();

// Opens (or, with resume, reopens) the ledger at `path` for a tournament of this identity (the
// binary's own identity added). InputError naming the file when it cannot be (not a ledger,
// another run's, locked, ...).
std::unique_ptr<GameLedger> open_game_ledger(const std::string& path, const nlohmann::json& identity, bool resume);

// Every game in the ledger's games table so far. InputError naming the file when it is
// missing, not SQLite, or has no games table.
std::vector<nlohmann::json> read_ledger_games(const std::string& path);

}  // namespace mslsim
