// `mslsim tournament` (DESIGN §5b, mslsim.tournament/1): a round robin in which every ordered
// pair of teams plays `games` full matches (the real match loop, both teams' whole stacks),
// played as pieces of one batch (matches/batch.h) on threads, optionally kept in a ledger.
//
// Pieces: with T teams there are P = T (T - 1) ordered pairs; piece p is game k = p / P of pair
// q = p % P, the pair (i, (i + d) mod T) with d = 1 + q / T and i = q mod T. So the games go
// round by round (every pairing's game 0, then every game 1, ...), and within a round every
// block of T pieces gives each team one home and one away game: a partly played tournament is
// balanced.
//
// Seeds: game k of (A, B) and game k of (B, A) share one seed, a function of the master seed,
// k and the unordered pair of team names only (not of the other teams, their order, or the
// thread count): game_seed() below. Replaying it: `mslsim match --seed S --home A --away B`.
//
// Variants (--vary KEY=V1,V2,..., repeatable: a grid): every listed team becomes one variant
// per grid point, named NAME[key=value,...]; the values are set in that variant's own agents
// configuration only (the opponent keeps its own values).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/config.h"
#include "matches/match_loop.h"
#include "matches/sweep.h"

namespace mslsim {

// "agents.KEY=v1,v2,..." -> the key and its validated values; InputError naming --vary and the
// key for a key that is unknown, not an agents.* key, a bad value or a value given twice.
SweepParam parse_vary(const std::string& text, const Config& base);

// One entrant of the tournament: a team, or a variant of one.
struct Entrant {
  std::string name;    // the team's name, or NAME[key=value,...] for a variant
  std::string origin;  // "preset thesis2013" or "file teams/mine.json"
  nlohmann::json vary = nlohmann::json::object();  // the variant's settings {key: value}
  TeamSpec team;
};

// The variant of `base` at one grid point: its name and the settings in its own configuration.
Entrant make_variant(const Entrant& base, const std::vector<std::pair<std::string, nlohmann::json>>& point);

// Every team given (a preset name or a team file) times every point of the --vary grid.
// InputError for an unknown team, two entrants of one name, or fewer than two entrants.
std::vector<Entrant> tournament_entrants(const std::vector<std::string>& teams, const std::vector<SweepParam>& vary,
                                         const Config& base);

// The seed of game k between teams a and b, in either order: splitmix64 of the master seed,
// the game number and the FNV-1a hash of the two names sorted ("lo\0hi"), kept to 53 bits (read
// exactly by every JSON reader, a SQLite INTEGER, and --seed of `mslsim match`).
std::uint64_t game_seed(std::uint64_t master, std::int64_t game, const std::string& a, const std::string& b);

struct TournamentRequest {
  Config config;  // the world (engine, referee with its half duration, log rate) and both teams' base
  std::uint64_t seed = 1;
  std::vector<std::string> teams;  // preset names or team files
  std::vector<SweepParam> vary;    // the --vary grid
  int games = 1;                   // per ordered pair
  int threads = 1;
  std::optional<std::string> log_dir;
  std::optional<std::string> ledger;  // --ledger F.sqlite
  bool resume = false;
  bool progress = false;  // progress lines with an ETA on stderr
  std::function<bool()> stop_requested;  // SIGINT / SIGTERM: stop handing out games
};

// The tournament as pieces for run_batch: entrants loaded, validated and resolved once.
class TournamentBatch {
 public:
  explicit TournamentBatch(const TournamentRequest& request);
  std::int64_t pieces() const;
  // Game `piece` played into its record {"home", "away", "game", "seed", "home_goals",
  // "away_goals", "kpi": {"home", "away"}, "simulated_s"} (or with "failure": the reason).
  nlohmann::json play(std::int64_t piece) const;
  // mslsim.tournament/1 of the records (index order; null where a game was not played).
  nlohmann::json result(const std::vector<nlohmann::json>& records, double wall_s) const;
  // What makes the results of a ledger: the command, teams and their hashes, games, seed,
  // the configuration's hash.
  nlohmann::json identity() const;
  // The entrants (indices into entrants()) playing home and away in `piece`, and the resolved
  // parameters its match loop is built from.
  std::pair<int, int> teams_of(std::int64_t piece) const;
  ResolvedMatch match_params(std::int64_t piece) const;
  const std::vector<Entrant>& entrants() const { return entrants_; }
  std::string log_file(std::int64_t piece) const;  // the game's log name inside --log-dir

 private:
  struct Game {
    int home = 0, away = 0;
    std::int64_t game = 0;
  };
  Game game_of(std::int64_t piece) const;

  TournamentRequest req_;
  std::vector<Entrant> entrants_;
  std::vector<std::string> file_names_;  // per entrant, for log names
  engine::EngineParams physics_;
  referee::RefereeParams referee_;
  std::vector<agents::AgentParams> agents_;
};

// The whole tournament; "complete" is false when it was stopped (the ledger keeps what was
// played, --resume finishes it).
nlohmann::json run_tournament(const TournamentRequest& request);

}  // namespace mslsim
