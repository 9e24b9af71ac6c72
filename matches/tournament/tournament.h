// `mslsim tournament` (docs/design.md §5b, mslsim.tournament/1): a round robin in which every
// ordered pair of teams plays `games` full matches (the real match loop, both teams' whole stacks),
// played as pieces of one batch (matches/batch/batch_ledger.h) on threads and MPI ranks, optionally
// kept in a ledger (its games table: matches/tournament/tournament_ledger.h).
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
// Teams are main's (matches/config/team_file.h): a preset or a team file with its extends chain,
// under
// --config and --set agents.K (both teams' values: here every entrant's). A team plays home and
// away, so one side's values (--set home.agents.K) have no meaning here and are refused.
//
// Variants (--vary agents.KEY=V1,V2,..., repeatable: a grid; parsed as sweep --param is, by
// tools/grid_options.h): every listed team becomes one variant per grid point, named
// NAME[key=value,...] (param_grid.h grid_point_label); the values are set in that variant's own
// agents configuration only (the opponent keeps its own values).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/batch/batch_ledger.h"
#include "matches/config/config.h"
#include "matches/match/log_folder_health.h"
#include "matches/match/match_loop.h"
#include "matches/config/param_grid.h"
#include "matches/tournament/tournament_tally.h"

namespace mslsim {

// The --vary grid checked for a tournament: InputError naming --vary and the key for a key of
// one side (home.agents.K: a tournament's teams play both sides), a key that is not a team's
// (not agents.*), a key or a value given twice.
void check_vary(const std::vector<GridParam>& vary);

// One entrant of the tournament: a team, or a variant of one.
struct Entrant {
  std::string name;  // the team's name, or NAME[key=value,...] for a variant (team.name too)
  nlohmann::json vary = nlohmann::json::object();  // the variant's settings {key: value}
  TeamSpec team;  // resolved: origin and extends as loaded, the variant's values set
};

// {"name", "origin", "extends", "config_hash", "vary"}: the results' teams block of one team
// (team_file.h team_json) and the variant's settings.
nlohmann::json entrant_json(const Entrant& entrant);

// The variant of `base` at one grid point: its name and the settings in its own configuration.
Entrant make_variant(const Entrant& base, const GridPoint& point);

// Every team given (a preset name or a team file) times every point of the --vary grid.
// InputError for an unknown team, a bad --vary (check_vary), one side's values in `base`, two
// entrants of one name, or fewer than two entrants.
std::vector<Entrant> tournament_entrants(const std::vector<std::string>& teams,
                                         const std::vector<GridParam>& vary, const Config& base);

// The seed of game k between teams a and b, in either order: splitmix64 of the master seed,
// the game number and the FNV-1a hash of the two names sorted ("lo\0hi"), kept to 53 bits (read
// exactly by every JSON reader, a SQLite INTEGER, and --seed of `mslsim match`).
std::uint64_t game_seed(std::uint64_t master, std::int64_t game, const std::string& a,
                        const std::string& b);

// Watches one game of a tournament as it is played (a RefBox log's recorder): told after
// begin_match and after every tick, finished when the game ends. Only watches: the game is the
// same with or without one. Made per game, from any thread.
class GameWatcher {
 public:
  virtual ~GameWatcher() = default;
  virtual void see(const MatchLoop& loop) = 0;
  virtual void finish() = 0;
};

struct TournamentRequest {
  Config
      config;  // the world (engine, referee with its half duration, log rate) and both teams' base
  std::uint64_t seed = 1;
  std::vector<std::string> teams;  // preset names or team files
  std::vector<GridParam> vary;     // the --vary grid
  int games = 1;                   // per ordered pair
  int threads = 1;                 // per process (per MPI rank)
  std::optional<std::string> log_dir;
  bool log_gzip = false;  // --log-gz: the logs gzip-compressed (NAME.log.gz, log_file.h)
  bool progress = false;  // progress lines with an ETA on stderr
  // false (--no-games): the records are streamed into the ledger and the standings, not held, and
  // the result has no "game_results" (memory flat in the games, tournament_tally.h).
  bool game_results = true;
  // A watcher for each game, given its teams' names and the stem of its log's file name; null:
  // none. Called concurrently.
  std::function<std::unique_ptr<GameWatcher>(const std::string& home, const std::string& away,
                                             const std::string& stem)>
      watch_game;
};

// The tournament as pieces for run_batch: entrants loaded, validated and resolved once.
class TournamentBatch {
 public:
  explicit TournamentBatch(const TournamentRequest& request);
  std::int64_t pieces() const;
  // Game `piece` played into its record {"home", "away", "game", "seed", "home_goals",
  // "away_goals", "kpi": {"home", "away"}, "simulated_s"} (or with "failure": the reason).
  nlohmann::json play(std::int64_t piece) const;
  // mslsim.tournament/1 of the records (index order; null where a game was not played: then
  // "complete" is false). `pace` fills "timing" only.
  nlohmann::json result(const std::vector<nlohmann::json>& records,
                        const BatchPace& pace = {}) const;
  // The same result of streamed records (--no-games): every block but "game_results".
  nlohmann::json result(const TournamentTally& tally, const BatchPace& pace = {}) const;
  TournamentTally tally() const;  // an empty tally of this tournament's games
  // What makes the results of a ledger: the command, the entrants (entrant_json), games, seed,
  // the configuration's hash and the binary (ledger.h).
  nlohmann::json identity() const;
  nlohmann::json entrants_json() const;  // every entrant's entrant_json, in entrant order
  std::string config_hash() const;       // the world and every entrant's resolved agents.*
  // --log-dir's index.jsonl of a finished result: one line a game (game, home, away, seed,
  // score, file), in piece order. Written by rank 0 (each rank writes the logs it played),
  // beside its name and renamed into place; a failed write stops the log folder.
  void write_log_index(const nlohmann::json& result) const;
  // Why --log-dir stopped logging, when it did (matches/match/log_folder_health.h): the first
  // log that could not be written; its game was played again without a log, the rest too.
  std::optional<std::string> log_failure() const { return logs_ ? logs_->failure() : std::nullopt; }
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
  std::vector<std::string> entrant_names() const;
  nlohmann::json assemble(nlohmann::json standings, std::int64_t records,
                          std::optional<nlohmann::json> games, double simulated_s,
                          double simulated_here_s, const BatchPace& pace) const;

  TournamentRequest req_;
  std::vector<Entrant> entrants_;
  std::vector<std::string> file_names_;  // per entrant, for log names
  engine::EngineParams physics_;
  referee::RefereeParams referee_;
  std::vector<agents::AgentParams> agents_;
  std::shared_ptr<LogFolderHealth> logs_;
  nlohmann::json play_game(std::int64_t piece, bool logged) const;
};

// The whole tournament (with a ledger: resumable; a stop request throws BatchStopped, the ledger
// keeps what was played and --resume finishes it). Under MPI ranks the games are shared among
// them; on a rank other than 0: null (rank 0 has the records, the result, the ledger and the
// --log-dir's index.jsonl; each rank writes the logs of the games it played).
// A --log-dir that stopped logging (a full disk) is told in `log_failure` when given (the result
// is whole, its games those of a run without logs); without it, that is an InputError after it.
nlohmann::json run_tournament(const TournamentRequest& request,
                              const LedgerOptions* ledger = nullptr,
                              std::optional<std::string>* log_failure = nullptr);

}  // namespace mslsim
