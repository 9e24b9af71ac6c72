#include "matches/tournament.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <cctype>

#include "matches/agent_params.h"
#include "matches/batch.h"
#include "matches/engine_params.h"
#include "matches/kpi.h"
#include "matches/match_log.h"
#include "matches/referee_params.h"
#include "matches/team_file.h"
#include "matches/tournament_ledger.h"
#include "matches/tournament_standings.h"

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

// A value as it appears in a variant's name: strings bare, everything else as JSON.
std::string value_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (!v.is_number_float()) return v.dump();
  char buf[32];  // the shortest text that reads back as the number: 2, 0.25
  const auto r = std::to_chars(buf, buf + sizeof buf, v.get<double>());
  return std::string(buf, r.ptr);
}

// A file name part: letters, digits, '.', '-' and '_' kept, anything else '_'.
std::string file_safe(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return out;
}

// "games: 12/60 (3 resumed), 0.42 /s, ETA 1m54s" on stderr, at most every interval_s.
class TournamentProgress {
 public:
  TournamentProgress(std::int64_t total, std::int64_t resumed, double interval_s)
      : total_(total), done_(resumed), resumed_(resumed), interval_s_(interval_s),
        start_(std::chrono::steady_clock::now()), last_(start_) {}
  void count() {
    ++done_;
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_).count() < interval_s_ && done_ != total_) return;
    last_ = now;
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double rate = wall > 0 ? static_cast<double>(done_ - resumed_) / wall : 0.0;
    std::cerr << "tournament: " << done_ << "/" << total_ << " games";
    if (resumed_ > 0) std::cerr << " (" << resumed_ << " resumed)";
    std::cerr << ", " << std::fixed << std::setprecision(2) << rate << " games/s, ETA "
              << (rate > 0 ? duration_text(static_cast<double>(total_ - done_) / rate) : std::string("?")) << "\n";
  }
  static std::string duration_text(double s) {
    const auto total = static_cast<long long>(std::llround(s));
    const long long h = total / 3600, m = total / 60 % 60, sec = total % 60;
    std::ostringstream o;
    if (h > 0) o << h << "h" << std::setw(2) << std::setfill('0') << m << "m";
    else if (m > 0) o << m << "m" << std::setw(2) << std::setfill('0') << sec << "s";
    else o << sec << "s";
    return o.str();
  }

 private:
  std::int64_t total_, done_, resumed_;
  double interval_s_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace

SweepParam parse_vary(const std::string& text, const Config& base) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("--vary '" + text + "': expected agents.KEY=v1,v2,...");
  const std::string key = text.substr(0, eq);
  if (key.rfind("home.", 0) == 0 || key.rfind("away.", 0) == 0)
    throw InputError("--vary '" + text + "': a tournament's teams play both home and away; vary " +
                     key.substr(5) + " (it applies to the variant's own team)");
  if (!Config::find_key(key)) {
    const auto near = closest_config_key(key);
    throw InputError("--vary '" + text + "': unknown configuration key '" + key + "'" +
                     (near ? " (did you mean '" + *near + "'?)" : ""));
  }
  if (key.rfind(kAgentsPrefix, 0) != 0)
    throw InputError("--vary '" + text + "': " + key + " is not a team's key (only agents.* keys differ between teams)");
  SweepParam p = parse_sweep_param(text, base, "--vary");
  for (std::size_t i = 0; i < p.values.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (p.values[i] == p.values[j])
        throw InputError("--vary '" + text + "': the value " + p.values[i].dump() + " is given twice");
  return p;
}

Entrant make_variant(const Entrant& base, const std::vector<std::pair<std::string, json>>& point) {
  Entrant v = base;
  std::string label;
  for (const auto& [key, value] : point) {
    v.team.config.set_value(key, value, "--vary");
    v.vary[key] = value;
    label += (label.empty() ? "" : ",") + key + "=" + value_text(value);
  }
  if (!point.empty()) v.name = base.name + "[" + label + "]";
  v.team.name = v.name;
  return v;
}

std::vector<Entrant> tournament_entrants(const std::vector<std::string>& teams, const std::vector<SweepParam>& vary,
                                         const Config& base) {
  for (std::size_t i = 0; i < vary.size(); ++i)
    for (std::size_t j = i + 1; j < vary.size(); ++j)
      if (vary[i].key == vary[j].key) throw InputError("--vary " + vary[i].key + " given twice");
  const auto presets = team_preset_names();
  const auto grid = sweep_grid(vary);
  std::vector<Entrant> out;
  std::set<std::string> names;
  for (const auto& t : teams) {
    const bool preset = std::find(presets.begin(), presets.end(), t) != presets.end();
    Entrant e;
    e.team = load_team(t, base);
    e.name = e.team.name;
    e.origin = (preset ? "preset " : "file ") + t;
    for (const auto& point : grid) {
      Entrant v = make_variant(e, point);
      if (!names.insert(v.name).second)
        throw InputError("--teams: two teams are named '" + v.name + "' (" + t + " and another)");
      out.push_back(std::move(v));
    }
  }
  if (out.size() < 2) throw InputError("--teams: a tournament needs at least two teams (or variants), got " +
                                       std::to_string(out.size()));
  return out;
}

std::uint64_t game_seed(std::uint64_t master, std::int64_t game, const std::string& a, const std::string& b) {
  const auto& [lo, hi] = std::minmax(a, b);
  const std::uint64_t pair = fnv1a64(lo + std::string(1, '\0') + hi);
  return splitmix64(master ^ splitmix64(pair ^ splitmix64(static_cast<std::uint64_t>(game)))) >> kSeedDrop;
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
      for (std::size_t i = 0; i < file_names_.size(); ++i) file_names_[i] = "team" + std::to_string(i);
      break;
    }
  if (req_.log_dir) std::filesystem::create_directories(*req_.log_dir);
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
  return "game_" + std::to_string(g.game) + "_" + file_names_[static_cast<std::size_t>(g.home)] + "_vs_" +
         file_names_[static_cast<std::size_t>(g.away)] + ".log";
}

std::pair<int, int> TournamentBatch::teams_of(std::int64_t piece) const {
  const Game g = game_of(piece);
  return {g.home, g.away};
}

ResolvedMatch TournamentBatch::match_params(std::int64_t piece) const {
  const Game g = game_of(piece);
  return {physics_, referee_, agents_[static_cast<std::size_t>(g.home)], agents_[static_cast<std::size_t>(g.away)],
          req_.config.number("log.rate_hz")};
}

json TournamentBatch::play(std::int64_t piece) const {
  const Game g = game_of(piece);
  const Entrant& home = entrants_[static_cast<std::size_t>(g.home)];
  const Entrant& away = entrants_[static_cast<std::size_t>(g.away)];
  const std::uint64_t seed = game_seed(req_.seed, g.game, home.name, away.name);
  json record = {{"home", home.name}, {"away", away.name}, {"game", g.game}, {"seed", seed}};
  try {
    MatchLoop loop(match_params(piece), seed, 0);
    std::unique_ptr<MatchLogWriter> log;
    if (req_.log_dir) {
      const auto path = std::filesystem::path(*req_.log_dir) / log_file(piece);
      log = std::make_unique<MatchLogWriter>(path.string(), seed, req_.config, loop.world().field());
      loop.attach_log(log.get());
    }
    KpiCollector kpis(referee_.goalkeeper_id);
    loop.begin_match();
    kpis.on_step(kpi_step(loop));
    while (loop.referee().play_mode() != referee::PlayMode::Ended) {
      loop.tick();
      kpis.on_step(kpi_step(loop));
    }
    if (log) log->summary(loop.summary());
    const auto score = loop.referee().score();
    record["home_goals"] = score.home;
    record["away_goals"] = score.away;
    record["kpi"] = {{"home", kpi_json(kpis.kpis().home, kpis.kpis().away)},
                     {"away", kpi_json(kpis.kpis().away, kpis.kpis().home)}};
    record["simulated_s"] = loop.time();
  } catch (const std::exception& e) {
    record["failure"] = e.what();
    record["simulated_s"] = 0.0;
  }
  return record;
}

json TournamentBatch::identity() const {
  json teams = json::array();
  for (const auto& e : entrants_) teams.push_back({{"name", e.name}, {"config_hash", e.team.config.hash()}});
  return {{"command", "tournament"}, {"teams", teams},       {"games", req_.games},
          {"seed", req_.seed},       {"config_hash", req_.config.hash()}};
}

json TournamentBatch::result(const std::vector<json>& records, double wall_s) const {
  std::vector<std::string> names;
  for (const auto& e : entrants_) names.push_back(e.name);
  json games = json::array();
  double simulated = 0.0;
  for (const auto& r : records) {
    if (r.is_null()) continue;
    simulated += r.value("simulated_s", 0.0);
    json g = r;
    g.erase("simulated_s");  // timing, not a result
    games.push_back(std::move(g));
  }
  json s = tournament_standings(names, games.get<std::vector<json>>(), req_.config.number("tournament.rating_prior_draws"));
  json teams = json::array();
  for (const auto& e : entrants_)
    teams.push_back({{"name", e.name}, {"origin", e.origin}, {"vary", e.vary}, {"config_hash", e.team.config.hash()}});
  return {{"schema", "mslsim.tournament/1"},
          {"seed", req_.seed},
          {"games", req_.games},
          {"half_duration_s", req_.config.number("referee.half_duration")},
          {"config_hash", req_.config.hash()},
          {"teams", teams},
          {"games_total", pieces()},
          {"games_played", s["games_played"]},
          {"games_failed", s["games_failed"]},
          {"complete", static_cast<std::int64_t>(games.size()) == pieces()},
          {"standings", s["standings"]},
          {"pairings", s["pairings"]},
          {"kpis", s["kpis"]},
          {"rating", s["rating"]},
          {"game_results", games},
          {"timing", {{"wall_s", wall_s}, {"simulated_s", simulated}, {"threads", req_.threads}}}};
}

json run_tournament(const TournamentRequest& req) {
  const TournamentBatch batch(req);
  std::unique_ptr<GameLedger> ledger;
  if (req.resume && !req.ledger) throw InputError("--resume needs --ledger F.sqlite");
  if (req.ledger) {
    ledger = open_game_ledger(*req.ledger, batch.identity(), req.resume);
    if (auto stored = ledger->result()) return *stored;  // finished before: nothing to play
  }
  const std::map<std::int64_t, json> done = ledger ? ledger->done() : std::map<std::int64_t, json>{};
  std::optional<TournamentProgress> progress;
  if (req.progress)
    progress.emplace(batch.pieces(), static_cast<std::int64_t>(done.size()), req.config.number("corner.progress_interval"));
  BatchHooks hooks;
  hooks.finished = [&](std::int64_t i, const json& record) {
    if (ledger) ledger->record(i, record);
    if (progress) progress->count();
  };
  hooks.stop_requested = req.stop_requested;
  const BatchOutcome out = run_batch(batch.pieces(), [&](std::int64_t i) { return batch.play(i); }, req.threads, done,
                                     hooks);
  json result = batch.result(out.records, out.wall_s);
  // This call's own pace: the games it played (a resumed ledger's games came for free).
  double simulated_here = 0.0;
  for (std::int64_t i = 0; i < batch.pieces(); ++i)
    if (const json& r = out.records[static_cast<std::size_t>(i)]; !r.is_null() && !done.count(i))
      simulated_here += r.value("simulated_s", 0.0);
  result["timing"]["games_from_ledger"] = done.size();
  result["timing"]["games_per_s"] = out.wall_s > 0 ? static_cast<double>(out.played) / out.wall_s : 0.0;
  result["timing"]["realtime_factor"] = out.wall_s > 0 ? simulated_here / out.wall_s : 0.0;
  if (req.log_dir) {
    std::ofstream index(std::filesystem::path(*req.log_dir) / "index.jsonl", std::ios::trunc);
    for (std::int64_t i = 0; i < batch.pieces(); ++i) {
      const json& r = out.records[static_cast<std::size_t>(i)];
      if (r.is_null()) continue;
      index << json{{"game", r["game"]},
                    {"home", r["home"]},
                    {"away", r["away"]},
                    {"seed", r["seed"]},
                    {"score", {{"home", r.value("home_goals", 0)}, {"away", r.value("away_goals", 0)}}},
                    {"file", batch.log_file(i)}}
                   .dump()
            << "\n";
    }
  }
  if (ledger) {
    ledger->flush();
    if (out.complete) ledger->finish(result);
  }
  return result;
}

}  // namespace mslsim
