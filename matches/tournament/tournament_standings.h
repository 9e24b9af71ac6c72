// The standings of a tournament (docs/design.md §5b mslsim.tournament/1) from its game records, the
// same for `mslsim tournament` and for `mslsim standings LEDGER` (which reads the records back
// from the ledger's games table): points (3 a win, 1 a draw), goals, the Bradley-Terry rating
// with its 95% interval (matches/tournament/rating.h), the pairwise table and the teams' KPIs
// summed.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace mslsim {

// A game record: {"home", "away", "game", "seed", "home_goals", "away_goals",
// "kpi": {"home": {..}, "away": {..}}, ...}; a record with "failure" is not counted.
//
// Returns {"standings", "pairings", "kpis", "rating", "games_played", "games_failed"} over the
// teams named (a record naming another team is an InputError). Computed in a canonical order
// (teams by name, games by game number, home, away), so the same games give the same numbers
// bit for bit whatever order the records come in.
//  - standings: [{team, played, won, drawn, lost, goals_for, goals_against, goal_difference,
//    points, score (wins + half the draws), rating, rating_ci: [lo, hi]}], ordered by rating
//    (then points, goal difference, goals for, name);
//  - pairings: one per pair of teams a < b (by name): {a, b, games, a_wins, draws, b_wins,
//    a_goals, b_goals, mean_goal_difference (a - b per game), ci95 ([lo, hi] of that mean, a
//    Student t interval over the games; null under two games)};
//  - kpis: {team: the KPIs summed over its games; possession_share is its possession time over
//    both sides' in those games}.
nlohmann::json tournament_standings(const std::vector<std::string>& teams,
                                    const std::vector<nlohmann::json>& games, double prior_draws);

// The same blocks built one game at a time, for a tournament whose records are streamed rather
// than held (matches/tournament/tournament_tally.h): the games must be added in the canonical
// order (canonical_less), a failed record anywhere. Its memory is the teams' tallies and one
// goal difference per game (an int), not the records.
class StandingsTally {
 public:
  StandingsTally(const std::vector<std::string>& teams, double prior_draws);
  void add(const nlohmann::json& game);
  nlohmann::json result() const;
  // The canonical order of game records: by game number, then home, then away (names).
  static bool canonical_less(const nlohmann::json& a, const nlohmann::json& b);

 private:
  struct Tally {
    int played = 0, won = 0, drawn = 0, lost = 0, goals_for = 0, goals_against = 0;
    int points() const { return 3 * won + drawn; }
    double score() const { return won + 0.5 * drawn; }
  };
  // Per pair a < b: the goal differences a - b, game by game, and the goals.
  struct PairGames {
    std::vector<int> differences;
    int a_goals = 0, b_goals = 0;
  };
  int index_of(const nlohmann::json& name) const;

  std::vector<std::string> names_;  // sorted
  double prior_draws_;
  std::vector<Tally> tally_;
  std::vector<nlohmann::json> kpis_;
  std::vector<double> possession_both_;
  std::map<std::pair<int, int>, PairGames> by_pair_;
  std::int64_t played_ = 0, failed_ = 0;
};

// The terminal tables of a result holding the blocks above: standings, pairings, KPIs.
std::string standings_table(const nlohmann::json& result);

}  // namespace mslsim
