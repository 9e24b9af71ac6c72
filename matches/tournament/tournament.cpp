#include "matches/tournament/tournament.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>

#include "matches/config/agent_params.h"
#include "matches/config/config_rules.h"
#include "matches/config/engine_params.h"
#include "matches/match/kpi.h"
#include "matches/match/log_file.h"
#include "matches/match/match_log.h"
#include "matches/config/referee_params.h"
#include "matches/config/team_file.h"
#include "matches/tournament/tournament_ledger.h"
#include "matches/tournament/tournament_standings.h"
#include "matches/tournament/tournament_tally.h"

namespace mslsim {

using nlohmann::json;

namespace {

constexpr const char* kAgentsPrefix = "agents.";
// Game seeds keep 53 bits: every JSON reader (jq, JavaScript) reads them exactly, and they fit
// a SQLite INTEGER.
constexpr int kSeedDrop = 64 - 53;

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint64_t fnv1a64(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

// A file name part: letters, digits, '.', '-' and '_' kept, anything else '_'.
std::string file_safe(const std::string& s) {
  std::string out;
  for (char c : s)
    out +=
        (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return out;
}

}  // namespace

void check_vary(const std::vector<GridParam>& vary) {
  for (std::size_t i = 0; i < vary.size(); ++i) {
    const GridParam& p = vary[i];
    const ScopedKey key = parse_scoped_key(p.key, "--vary");
    if (key.scope)
      throw InputError("--vary " + p.key + ": a tournament's teams play both home and away; vary " +
                       key.key + " (it applies to the variant's own team)");
    if (key.key.rfind(kAgentsPrefix, 0) != 0)
      throw InputError("--vary " + p.key +
                       ": not a team's key (only agents.* keys differ between teams; " +
                       "set the world's keys with --set)");
    for (std::size_t j = 0; j < i; ++j)
      if (vary[j].key == p.key) throw InputError("--vary " + p.key + " given twice");
    for (std::size_t a = 0; a < p.values.size(); ++a)
      for (std::size_t b = 0; b < a; ++b)
        if (p.values[a] == p.values[b])
          throw InputError("--vary " + p.key + ": the value " + p.values[a].dump() +
                           " is given twice");
  }
}

json entrant_json(const Entrant& e) {
  json j = team_json(e.team);
  j["vary"] = e.vary;
  return j;
}

Entrant make_variant(const Entrant& base, const GridPoint& point) {
  Entrant v = base;
  for (const auto& [key, value] : point) {
    v.team.config.set_value(key, value, "--vary");
    v.vary[key] = value;
  }
  check_config_rules(v.team.config, "--vary grid point " + grid_point_label(point) + " of team '" +
                                        base.name + "'");
  if (!point.empty()) v.name = base.name + "[" + grid_point_label(point) + "]";
  v.team.name = v.name;
  return v;
}

std::vector<Entrant> tournament_entrants(const std::vector<std::string>& teams,
                                         const std::vector<GridParam>& vary, const Config& base) {
  check_vary(vary);
  for (TeamScope side : {TeamScope::Home, TeamScope::Away})
    if (!base.team_values(side).empty())
      throw InputError("--set " + std::string(to_string(side)) + "." +
                       base.team_values(side).begin()->first +
                       ": a tournament's teams play both home and away, so one side's values have "
                       "no team; set " +
                       "agents.K for every team, vary it with --vary, or give a team file");
  const auto grid = grid_points(vary);
  std::vector<Entrant> out;
  std::set<std::string> names;
  for (const auto& t : teams) {
    Entrant e;
    e.team = load_team(t, base);
    e.name = e.team.name;
    for (const auto& point : grid) {
      Entrant v = make_variant(e, point);
      if (!names.insert(v.name).second)
        throw InputError("--teams: two teams are named '" + v.name + "' (" + t + " and another)");
      out.push_back(std::move(v));
    }
  }
  if (out.size() < 2)
    throw InputError("--teams: a tournament needs at least two teams (or variants), got " +
                     std::to_string(out.size()));
  return out;
}

std::uint64_t game_seed(std::uint64_t master, std::int64_t game, const std::string& a,
                        const std::string& b) {
  const auto& [lo, hi] = std::minmax(a, b);
  const std::uint64_t pair = fnv1a64(lo + std::string(1, '\0') + hi);
  return splitmix64(master ^ splitmix64(pair ^ splitmix64(static_cast<std::uint64_t>(game)))) >>
         kSeedDrop;
}

TournamentBatch::TournamentBatch(const TournamentRequest& request) : req_(request) {
  if (req_.games < 1) throw InputError("--games must be >= 1, got " + std::to_string(req_.games));
  entrants_ = tournament_entrants(req_.teams, req_.vary, req_.config);
  physics_ = engine_params(req_.config);
  referee_ = referee_params(req_.config);
  for (const auto& e : entrants_) agents_.push_back(agent_params(e.team.config));
  std::set<std::string> seen;
  for (const auto& e : entrants_) file_names_.push_back(file_safe(e.name));
  for (const auto& f : file_names_)
    if (!seen.insert(f).second) {  // two names alike once made file-safe: number them instead
      for (std::size_t i = 0; i < file_names_.size(); ++i)
        file_names_[i] = "team" + std::to_string(i);
      break;
    }
  if (req_.log_dir) {
    std::error_code ec;
    std::filesystem::create_directories(*req_.log_dir, ec);
    if (ec)
      throw InputError("--log-dir '" + *req_.log_dir + "': cannot be created (" + ec.message() +
                       ")");
    logs_ = std::make_shared<LogFolderHealth>(*req_.log_dir);
  }
}

std::int64_t TournamentBatch::pieces() const {
  const auto n = static_cast<std::int64_t>(entrants_.size());
  return n * (n - 1) * req_.games;
}

TournamentBatch::Game TournamentBatch::game_of(std::int64_t piece) const {
  const auto n = static_cast<std::int64_t>(entrants_.size());
  const std::int64_t pairs = n * (n - 1);
  const std::int64_t pair = piece % pairs;
  // Diagonal d = 1 .. n-1: (i, i + d mod n) for i = 0 .. n-1, every team once home, once away.
  const std::int64_t d = pair / n + 1, home = pair % n;
  return {static_cast<int>(home), static_cast<int>((home + d) % n), piece / pairs};
}

std::string TournamentBatch::log_file(std::int64_t piece) const {
  const Game g = game_of(piece);
  return "game_" + std::to_string(g.game) + "_" + file_names_[static_cast<std::size_t>(g.home)] +
         "_vs_" + file_names_[static_cast<std::size_t>(g.away)] +
         (req_.log_gzip ? ".log.gz" : ".log");
}

std::pair<int, int> TournamentBatch::teams_of(std::int64_t piece) const {
  const Game g = game_of(piece);
  return {g.home, g.away};
}

ResolvedMatch TournamentBatch::match_params(std::int64_t piece) const {
  const Game g = game_of(piece);
  return {physics_,
          referee_,
          agents_[static_cast<std::size_t>(g.home)],
          agents_[static_cast<std::size_t>(g.away)],
          req_.config.number("log.rate_hz"),
          entrants_[static_cast<std::size_t>(g.home)].team.plugin,
          entrants_[static_cast<std::size_t>(g.away)].team.plugin,
          entrants_[static_cast<std::size_t>(g.home)].name,
          entrants_[static_cast<std::size_t>(g.away)].name};
}

json TournamentBatch::play(std::int64_t piece) const {
  if (!logs_ || logs_->stopped()) return play_game(piece, false);
  try {
    return play_game(piece, true);
  } catch (const LogWriteError& e) {  // the log folder failed, not the game: play it unlogged
    logs_->stop(e.what());
    std::error_code ec;
    std::filesystem::remove(std::filesystem::path(*req_.log_dir) / log_file(piece), ec);
    return play_game(piece, false);
  }
}

json TournamentBatch::play_game(std::int64_t piece, bool logged) const {
  const Game g = game_of(piece);
  const Entrant& home = entrants_[static_cast<std::size_t>(g.home)];
  const Entrant& away = entrants_[static_cast<std::size_t>(g.away)];
  const std::uint64_t seed = game_seed(req_.seed, g.game, home.name, away.name);
  json record = {{"home", home.name}, {"away", away.name}, {"game", g.game}, {"seed", seed}};
  try {
    MatchLoop loop(match_params(piece), seed, 0);
    std::unique_ptr<MatchLogWriter> log;
    if (logged) {
      const auto path = std::filesystem::path(*req_.log_dir) / log_file(piece);
      log = std::make_unique<MatchLogWriter>(path.string(), seed, req_.config, loop.world().field(),
                                             teams_json(home.team, away.team));
      loop.attach_log(log.get());
    }
    std::unique_ptr<GameWatcher> watcher;
    if (req_.watch_game)
      watcher = req_.watch_game(home.name, away.name,
                                std::filesystem::path(log_file(piece)).stem().string());
    KpiCollector kpis(referee_.goalkeeper_id);
    loop.begin_match();
    kpis.on_step(kpi_step(loop));
    if (watcher) watcher->see(loop);
    while (loop.referee().play_mode() != referee::PlayMode::Ended) {
      loop.tick();
      kpis.on_step(kpi_step(loop));
      if (watcher) watcher->see(loop);
    }
    if (watcher) watcher->finish();
    if (log) log->summary(loop.summary());
    const auto score = loop.referee().score();
    record["home_goals"] = score.home;
    record["away_goals"] = score.away;
    record["kpi"] = {{"home", kpi_json(kpis.kpis().home, kpis.kpis().away)},
                     {"away", kpi_json(kpis.kpis().away, kpis.kpis().home)}};
    record["simulated_s"] = loop.time();
  } catch (const LogWriteError& e) {
    if (logged) throw;  // the log folder's failure: play() plays the game again without it
    record["failure"] = e.what();
    record["simulated_s"] = 0.0;
  } catch (const std::exception& e) {
    record["failure"] = e.what();
    record["simulated_s"] = 0.0;
  }
  return record;
}

json TournamentBatch::identity() const {
  json id = {{"command", "tournament"},
             {"teams", entrants_json()},
             {"games", req_.games},
             {"seed", req_.seed},
             {"config_hash", config_hash()}};
  id.update(binary_identity());
  return id;
}

json TournamentBatch::entrants_json() const {
  json teams = json::array();
  for (const auto& e : entrants_) teams.push_back(entrant_json(e));
  return teams;
}

std::string TournamentBatch::config_hash() const {
  std::vector<TeamSpec> teams;
  for (const auto& e : entrants_) teams.push_back(e.team);
  return run_config_hash(req_.config, teams);
}

json TournamentBatch::result(const std::vector<json>& records, const BatchPace& pace) const {
  json games = json::array();
  double simulated = 0.0, simulated_here = 0.0;  // all games; the games this call played
  for (std::size_t i = 0; i < records.size(); ++i) {
    const json& r = records[i];
    if (r.is_null()) continue;
    simulated += r.value("simulated_s", 0.0);
    if (!pace.from_ledger.count(static_cast<std::int64_t>(i)))
      simulated_here += r.value("simulated_s", 0.0);
    json g = r;
    g.erase("simulated_s");  // timing, not a result
    games.push_back(std::move(g));
  }
  json s = tournament_standings(entrant_names(), games.get<std::vector<json>>(),
                                req_.config.number("tournament.rating_prior_draws"));
  const auto played = static_cast<std::int64_t>(games.size());
  return assemble(std::move(s), played, std::move(games), simulated, simulated_here, pace);
}

json TournamentBatch::result(const TournamentTally& tally, const BatchPace& pace) const {
  return assemble(tally.standings(), tally.records(), std::nullopt, tally.simulated_s(),
                  tally.simulated_here_s(), pace);
}

TournamentTally TournamentBatch::tally() const {
  const auto n = static_cast<std::int64_t>(entrants_.size());
  return TournamentTally(entrant_names(), n * (n - 1),
                         req_.config.number("tournament.rating_prior_draws"));
}

std::vector<std::string> TournamentBatch::entrant_names() const {
  std::vector<std::string> names;
  for (const auto& e : entrants_) names.push_back(e.name);
  return names;
}

json TournamentBatch::assemble(json s, std::int64_t records, std::optional<json> games,
                               double simulated, double simulated_here,
                               const BatchPace& pace) const {
  const double wall = pace.wall_s;
  json result = {{"schema", "mslsim.tournament/1"},
                 {"seed", req_.seed},
                 {"games", req_.games},
                 {"half_duration_s", req_.config.number("referee.half_duration")},
                 {"config_hash", config_hash()},
                 {"teams", entrants_json()},
                 {"games_total", pieces()},
                 {"games_played", s["games_played"]},
                 {"games_failed", s["games_failed"]},
                 {"complete", records == pieces()},
                 {"standings", s["standings"]},
                 {"pairings", s["pairings"]},
                 {"kpis", s["kpis"]},
                 {"rating", s["rating"]}};
  if (games) result["game_results"] = std::move(*games);
  // This call's own pace: the games it played (a resumed ledger's games came for free).
  result["timing"] = {{"wall_s", wall},
                      {"simulated_s", simulated},
                      {"threads", req_.threads},
                      {"games_per_s", wall > 0 ? static_cast<double>(pace.played) / wall : 0.0},
                      {"realtime_factor", wall > 0 ? simulated_here / wall : 0.0}};
  return result;
}

void TournamentBatch::write_log_index(const json& result) const {
  if (!logs_ || logs_->stopped()) return;  // the logs are not whole: no index claims they are
  const auto path = std::filesystem::path(*req_.log_dir) / "index.jsonl";
  const std::string tmp = path.string() + ".partial";
  try {
    LogLineWriter index(tmp, false);
    // game_results are the games in piece order; a finished tournament has every piece.
    std::int64_t piece = 0;
    for (const json& r : result["game_results"])
      index.write_line(
          json{{"game", r["game"]},
               {"home", r["home"]},
               {"away", r["away"]},
               {"seed", r["seed"]},
               {"score", {{"home", r.value("home_goals", 0)}, {"away", r.value("away_goals", 0)}}},
               {"file", log_file(piece++)}}
              .dump());
    index.close();
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw LogWriteError("log index '" + path.string() + "': " + ec.message());
  } catch (const LogWriteError& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    logs_->stop(e.what());
  }
}

json run_tournament(const TournamentRequest& req, const LedgerOptions* ledger,
                    std::optional<std::string>* log_failure) {
  const TournamentBatch batch(req);
  if (!req.game_results && req.log_dir)
    throw InputError("--no-games with --log-dir: the log folder's index lists every game");
  std::optional<TournamentTally> tally;
  if (!req.game_results) tally.emplace(batch.tally());
  RecordedBatch run{batch.pieces(),
                    [&](std::int64_t i) { return batch.play(i); },
                    req.threads,
                    [&](const std::vector<json>& records, const BatchPace& pace) {
                      return tally ? batch.result(*tally, pace) : batch.result(records, pace);
                    },
                    req.progress ? "tournament" : "",
                    req.config.number("corner.progress_interval"),
                    "games",
                    "",
                    {},
                    {}};
  if (tally) {
    run.stream = [&](std::int64_t piece, const json& record) { tally->add(piece, record); };
    run.streamed_from_ledger = [&] { tally->mark_resumed(); };
  }
  json result = ledger ? run_recorded_batch(run, ledger, batch.identity(), games_table())
                       : run_recorded_batch(run);
  if (result.is_null()) return result;  // another MPI rank: rank 0 has the records
  if (req.log_dir) batch.write_log_index(result);
  if (const auto failure = batch.log_failure()) {
    if (!log_failure) throw InputError(*failure);
    *log_failure = failure;
  }
  return result;
}

}  // namespace mslsim
