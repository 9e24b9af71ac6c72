// A tournament's standings gathered as its game records finish (`tournament --no-games`,
// docs/tournament.md "Memory"): the blocks of tournament_standings without keeping the records.
// Games are folded in the canonical order (game number, home, away) that tournament_standings
// sorts them into, so the numbers are the same bit for bit: a round of games (every ordered pair
// once, one game number) is held only until all of it and every earlier round have arrived, then
// folded and dropped. What stays grows with the teams and one goal difference per game, not with
// the records. Records may arrive in any order (threads, MPI ranks, a resumed ledger first).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/tournament/tournament_standings.h"

namespace mslsim {

class TournamentTally {
 public:
  // `teams`: the entrants' names; `games_per_round`: the pieces of one game number (every ordered
  // pair of teams), piece p being in round p / games_per_round.
  TournamentTally(const std::vector<std::string>& teams, std::int64_t games_per_round,
                  double prior_draws);
  // The record of piece `piece` (TournamentBatch::play); each piece once.
  void add(std::int64_t piece, const nlohmann::json& record);
  // The records added so far came from a resumed ledger: the pace counts only those after.
  void mark_resumed() { simulated_from_ledger_s_ = simulated_s_; }

  // tournament_standings' blocks of every record added (a round still incomplete included).
  nlohmann::json standings() const;
  std::int64_t records() const { return records_; }
  double simulated_s() const { return simulated_s_; }
  double simulated_here_s() const { return simulated_s_ - simulated_from_ledger_s_; }
  // Records held, waiting for their round (bounded by the rounds in flight, not the games).
  std::size_t pending() const;

 private:
  void fold_ready();

  StandingsTally tally_;
  std::int64_t games_per_round_;
  std::int64_t next_round_ = 0;
  std::map<std::int64_t, std::vector<nlohmann::json>> pending_;  // by round
  std::int64_t records_ = 0;
  double simulated_s_ = 0.0, simulated_from_ledger_s_ = 0.0;
};

}  // namespace mslsim
