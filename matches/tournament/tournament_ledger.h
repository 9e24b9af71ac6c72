// The tournament's ledger (docs/design.md §5b; the ledger of matches/batch/ledger.h, which corners,
// sweeps and tournaments share): its `games` table, one row a finished game, and the reader behind
// `mslsim standings LEDGER`, which reads the games table back, also while a tournament is still
// writing it (SQLite WAL: readers never block the writer).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/batch/ledger.h"

namespace mslsim {

// The games table's columns and where each value sits in a game record: home TEXT, away TEXT, game
// INTEGER, seed INTEGER, home_goals INTEGER, away_goals INTEGER (docs/design.md §5b), then each
// side's KPIs (home_shots, ..., away_distance_m; matches/match/kpi.h), simulated_s REAL and failure
// TEXT (NULL for a game played to its end).
const std::vector<LedgerColumn>& games_columns();

// A game record from one row of the games table (the columns' values at their pointers; NULL
// values left out).
nlohmann::json game_from_row(const std::vector<std::pair<std::string, nlohmann::json>>& row);

// The ledger's games table (matches/batch/ledger.h LedgerTable): the columns above, one row a
// finished game, written in the transaction that records the game.
LedgerTable games_table();

// Every game in the ledger's games table so far. InputError naming the file when it is
// missing, not SQLite, or has no games table.
std::vector<nlohmann::json> read_ledger_games(const std::string& path);

// The ledger (read_ledger) and its games table, each row checked against its piece's
// digest-checked record: a row that differs from its record or has none, goals below zero, a team
// playing itself or one that is not an entrant, and in a finished ledger a record without its row,
// are InputErrors naming the ledger and the row's piece.
struct VerifiedGames {
  LedgerSnapshot ledger;
  std::vector<nlohmann::json> games;
};
VerifiedGames read_verified_games(const std::string& path);

}  // namespace mslsim
