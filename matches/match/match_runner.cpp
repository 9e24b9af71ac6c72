#include "matches/match/match_runner.h"

#include <chrono>
#include <memory>
#include <optional>

#include "matches/batch/batch_progress.h"

#include "matches/match/match_loop.h"
#include "matches/match/push_tally.h"
#include "matches/config/team_file.h"
#include "matches/version.h"

namespace mslsim {

using nlohmann::json;

json play_match(const MatchRequest& request) {
  MatchSpec spec{request.config, request.seed, 0,
                 load_team(request.home, request.config, TeamScope::Home),
                 load_team(request.away, request.config, TeamScope::Away)};
  const json teams = teams_json(spec.home, spec.away);
  MatchLoop loop(spec);
  std::unique_ptr<MatchLogWriter> log;
  if (request.log_path) {
    log = std::make_unique<MatchLogWriter>(*request.log_path, request.seed, request.config,
                                           loop.world().field(), teams);
    loop.attach_log(log.get());
  }
  const auto start = std::chrono::steady_clock::now();  // timing only, never the simulation
  loop.begin_match();
  if (request.on_tick) request.on_tick(loop);
  json goals = json::array();
  json fouls = json::array();
  PushTally pushes;
  std::optional<MatchProgressLine> progress;
  if (request.progress) {
    const auto& r = loop.referee().params();
    progress.emplace(2.0 * r.half_duration + r.half_time_break,
                     request.config.number("corner.progress_interval"));
  }
  while (loop.referee().play_mode() != referee::PlayMode::Ended) {
    loop.tick();
    if (request.on_tick) request.on_tick(loop);
    pushes.see_tick(loop);
    if (progress) progress->at(loop.time());
    for (const auto& e : loop.referee_events()) {
      if (e.kind == referee::RefereeEventKind::Goal) goals.push_back(loop.event_json(e));
      if (e.kind == referee::RefereeEventKind::Foul) fouls.push_back(loop.event_json(e));
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (progress) progress->finish(loop.time());
  json summary = loop.summary();
  if (log) log->summary(summary);
  const auto score = loop.referee().score();
  return {{"schema", "mslsim.match/1"},
          {"version", std::string(mslsim_version())},
          {"configuration", run_configuration_json(request.config, spec.home, spec.away)},
          {"seed", request.seed},
          {"config_hash", run_config_hash(request.config, spec.home, spec.away)},
          {"home", spec.home.name},
          {"away", spec.away.name},
          {"teams", teams},
          {"score", {{"home", score.home}, {"away", score.away}}},
          {"goals", goals},
          {"fouls", fouls},
          {"pushes", pushes.to_json()},
          {"simulated_s", loop.time()},
          {"timing",
           {{"wall_s", wall},
            {"simulated_s", loop.time()},
            {"realtime_factor", wall > 0 ? loop.time() / wall : 0.0}}}};
}

}  // namespace mslsim
