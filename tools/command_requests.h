// The running commands' requests from their option values: the one path from what a user gives
// (the command line's options, the Python module's arguments; docs/design.md §5, §5d) to what the
// matches library plays. The cmd_*.cpp files parse options into these structs; python/ fills them
// from keyword arguments. Bad values: InputError naming the option, the same message either way.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "matches/config/default_team.h"
#include "matches/config/param_grid.h"
#include "matches/corners/corner_request.h"
#include "matches/match/match_runner.h"
#include "matches/tournament/tournament.h"
#include "tools/common_options.h"

namespace mslsim::tools {

struct CornersArgs {
  CommonOptions common;
  std::vector<std::string> strategies;  // push, handle, auto (empty: all)
  int episodes = 100;
  int draws = 1;      // noise draws of every situation
  std::string table;  // --table F.csv[.gz]; empty: none
  std::string shard = "1/1";
  std::string log_dir;  // empty: no logs
  bool log_gz = false;
  std::string log_only;
  std::string home{kDefaultTeam}, away{kDefaultTeam};
  std::string decide;  // setup | taker | empty
  bool quiet = false;
  bool trace = false;
  bool no_episodes = false;  // --no-episodes
};
CornerRequest corners_request(const CornersArgs& args);

struct MatchArgs {
  CommonOptions common;
  std::string home{kDefaultTeam}, away{kDefaultTeam};
  double half_duration = 0.0;  // s; 0: referee.half_duration
  std::string log;             // empty: no log
  bool quiet = false;
};
MatchRequest match_request(const MatchArgs& args);

struct SweepArgs {
  CommonOptions common;
  std::vector<std::string> params;      // key=v1,v2,...
  std::vector<std::string> strategies;  // empty: auto
  int episodes = 100;
  int draws = 1;  // noise draws of every situation
  std::string home{kDefaultTeam}, away{kDefaultTeam};
  bool quiet = false;
};
std::pair<CornerRequest, std::vector<GridParam>> sweep_request(const SweepArgs& args);

struct TournamentArgs {
  CommonOptions common;
  std::vector<std::string> teams;
  std::vector<std::string> vary;  // KEY=V1,V2,..
  int games = 0;
  double half_duration = 0.0;  // s; 0: referee.half_duration
  std::string log_dir;
  bool log_gz = false;  // --log-gz: the logs gzip-compressed (needs log_dir)
  bool quiet = false;
  bool no_games = false;  // --no-games
};
TournamentRequest tournament_request(const TournamentArgs& args);

}  // namespace mslsim::tools
