#include "tools/command_requests.h"

#include <sstream>

#include "tools/corner_options.h"
#include "tools/grid_options.h"

namespace mslsim::tools {

namespace {

// The command line checks these bounds as it parses (common_options.h at_least, greater_than);
// callers without it (the Python module) get the same message from here.
void check_bound(double value, double lo, bool inclusive, const std::string& flag) {
  if (inclusive ? value >= lo : value > lo) return;
  std::ostringstream m;
  m << flag << ": must be " << (inclusive ? ">= " : "> ") << lo << ", got " << value;
  throw InputError(m.str());
}

}  // namespace

CornerRequest corners_request(const CornersArgs& a) {
  check_bound(a.episodes, 1, true, "--episodes");
  if (!a.decide.empty() && a.decide != "setup" && a.decide != "taker")
    throw InputError("--decide: " + a.decide + " not in {setup,taker}");
  CornerRequest request;
  request.config = resolve_config(a.common);
  if (!a.decide.empty())
    request.config.set_value("agents.set_play.corner_decide", a.decide, "--decide");
  request.seed = a.common.seed;
  request.episodes = a.episodes;
  check_bound(a.draws, 1, true, "--draws");
  request.draws = a.draws;
  if (!a.strategies.empty()) request.strategies = parse_corner_strategies(a.strategies);
  request.home = a.home;
  request.away = a.away;
  request.threads = thread_count(a.common);
  request.shard = parse_shard(a.shard);
  if (!a.log_dir.empty()) request.log_dir = a.log_dir;
  set_log_options(request, a.log_gz, a.log_only);
  request.progress = !a.quiet;
  request.trace = a.trace;
  request.episode_results = !a.no_episodes;
  return request;
}

MatchRequest match_request(const MatchArgs& a) {
  if (a.half_duration != 0.0) check_bound(a.half_duration, 0, false, "--half-duration");
  Config config = resolve_config(a.common);
  if (a.half_duration > 0)
    config.set_value("referee.half_duration", a.half_duration, "--half-duration");
  MatchRequest request{config, a.common.seed, a.home, a.away, std::nullopt};
  if (!a.log.empty()) request.log_path = a.log;
  request.progress = !a.quiet;
  return request;
}

std::pair<CornerRequest, std::vector<GridParam>> sweep_request(const SweepArgs& a) {
  check_bound(a.episodes, 1, true, "--episodes");
  if (a.params.empty()) throw InputError("--param is required");
  CornerRequest request;
  request.config = resolve_config(a.common);
  request.seed = a.common.seed;
  request.episodes = a.episodes;
  check_bound(a.draws, 1, true, "--draws");
  request.draws = a.draws;
  request.strategies = {agents::CornerStrategy::Auto};
  if (!a.strategies.empty()) request.strategies = parse_corner_strategies(a.strategies);
  request.home = a.home;
  request.away = a.away;
  request.threads = thread_count(a.common);
  request.progress = !a.quiet;
  std::vector<GridParam> grid;
  for (const auto& p : a.params) grid.push_back(parse_grid_param(p, "--param"));
  return {std::move(request), std::move(grid)};
}

TournamentRequest tournament_request(const TournamentArgs& a) {
  if (a.teams.empty()) throw InputError("--teams is required");
  check_bound(a.games, 1, true, "--games");
  if (a.half_duration != 0.0) check_bound(a.half_duration, 0, false, "--half-duration");
  TournamentRequest request;
  request.config = resolve_config(a.common);
  if (a.half_duration > 0)
    request.config.set_value("referee.half_duration", a.half_duration, "--half-duration");
  request.seed = a.common.seed;
  request.teams = a.teams;
  for (const auto& v : a.vary) request.vary.push_back(parse_grid_param(v, "--vary"));
  request.games = a.games;
  request.threads = thread_count(a.common);
  if (!a.log_dir.empty()) request.log_dir = a.log_dir;
  if (a.log_gz && a.log_dir.empty())
    throw InputError("--log-gz needs --log-dir DIR (the logs it applies to)");
  request.log_gzip = a.log_gz;
  request.progress = !a.quiet;
  request.game_results = !a.no_games;
  return request;
}

}  // namespace mslsim::tools
