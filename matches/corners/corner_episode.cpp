#include "matches/corners/corner_episode.h"

#include <filesystem>
#include <memory>

#include "messages/seed_mix.h"
#include "matches/corners/corner_fast_positioning.h"
#include "matches/corners/corner_logs.h"
#include "matches/corners/corner_results.h"
#include "matches/corners/corner_setup.h"
#include "matches/corners/corner_situation.h"
#include "matches/config/team_file.h"

namespace mslsim {

using agents::CornerStrategy;

namespace {

constexpr const char* kReceiverDistKey = "agents.set_play.corner_receiver_dist";
constexpr const char* kReceiverXKey = "agents.set_play.corner_receiver_x";
constexpr const char* kSituationOrigin = "corner situation";

// The episode's match loop. The situation's pusher / receiver spot is the home team's set-play
// spot for this episode: set in the batch's resolved parameters (checked as the configuration
// would check it), or, without those, in a copy of the team's configuration.
// The seed of the episode's noise streams: the batch's, or another draw of them for the same
// situations (corner.noise_draw).
std::uint64_t noise_seed(const CornerRequest& req, int noise_draw) {
  const auto draw = static_cast<std::uint64_t>(noise_draw);
  return draw == 0 ? req.seed : mix64(req.seed ^ (draw * kGoldenGamma));
}

std::unique_ptr<MatchLoop> episode_loop(const CornerRequest& req, int episode, int draw,
                                        const CornerSituation& sit, const CornerTeams& teams) {
  const auto k = static_cast<std::uint64_t>(episode);
  const std::uint64_t seed = noise_seed(req, draw);
  if (teams.resolved) {
    Config::validate(kReceiverDistKey, sit.receiver_dist, kSituationOrigin);
    Config::validate(kReceiverXKey, sit.receiver_x, kSituationOrigin);
    ResolvedMatch r = *teams.resolved;
    r.home.set_play.corner_receiver_dist = sit.receiver_dist;
    r.home.set_play.corner_receiver_x = sit.receiver_x;
    return std::make_unique<MatchLoop>(r, seed, k);
  }
  TeamSpec home = teams.home;
  home.config.set_value(kReceiverDistKey, sit.receiver_dist, kSituationOrigin);
  home.config.set_value(kReceiverXKey, sit.receiver_x, kSituationOrigin);
  return std::make_unique<MatchLoop>(MatchSpec{req.config, seed, k, home, teams.away});
}

}  // namespace

CornerTeams load_corner_teams(const CornerRequest& req) {
  CornerTeams teams{load_team(req.home, req.config, TeamScope::Home),
                    load_team(req.away, req.config, TeamScope::Away), std::nullopt};
  try {
    teams.resolved = resolve_match(req.config, teams.home, teams.away);
  } catch (const std::exception&) {
    teams.resolved.reset();
  }
  return teams;
}

CornerEpisode play_corner_episode(const CornerRequest& req, const CornerTeams& teams, int episode,
                                  CornerStrategy strategy, TickObserver* observer,
                                  std::optional<int> draw) {
  CornerEpisode result;
  result.episode = episode;
  result.draw = draw.value_or(static_cast<int>(req.config.integer("corner.noise_draw")));
  result.strategy = strategy;
  const CornerSituation sit = corner_situation(req.config, req.seed, episode);
  result.situation = corner_situation_json(sit);
  const std::unique_ptr<MatchLoop> loop_owner = episode_loop(req, episode, result.draw, sit, teams);
  MatchLoop& loop = *loop_owner;
  std::unique_ptr<MatchLogWriter> log;
  if (req.log_dir && logs_strategy(req.log_only, agents::to_string(strategy))) {
    const auto path = std::filesystem::path(*req.log_dir) /
                      corner_log_name(episode, agents::to_string(strategy), req.log_gzip,
                                      req.draws > 1 ? result.draw : -1);
    log = std::make_unique<MatchLogWriter>(path.string(), req.seed, req.config,
                                           loop.world().field(), teams_json(teams.home, teams.away),
                                           corner_log_header(sit, strategy));
    loop.attach_log(log.get());
  }
  loop.set_tick_observer(observer);
  set_up_corner(loop, sit, strategy, req.config.integer("corner.defenders"));
  if (strategy == CornerStrategy::Auto && req.selector) {
    const std::uint64_t episode_seed = noise_seed(req, result.draw);
    loop.team(Team::Home)
        .set_corner_chooser([&req, episode, episode_seed](const agents::CornerDecisionRecord& d) {
          nlohmann::json decision = corner_decision_json(d);
          decision.erase("chosen");
          decision["episode"] = episode;
          decision["seed"] = req.seed;
          decision["noise_seed"] = episode_seed;
          return req.selector(decision);
        });
  }
  const double duration = req.config.number("corner.duration");
  CornerJudge judge(loop.referee().params().goalkeeper_id, duration);
  if (req.config.flag("corner.fast_positioning"))
    fast_position(loop, fast_positioning(req.config), judge);
  // A generous cap on positioning + play: the referee gives START by its positioning time.
  const double cap = loop.referee().params().positioning_time +
                     loop.referee().params().stop_duration + duration + 5.0;
  std::optional<CornerTracer> tracer;
  if (req.trace) tracer.emplace(loop.world().field());
  while (!judge.outcome() && loop.time() < cap) {
    loop.tick();
    judge.see_tick(loop.time(), loop.referee_events(), loop.engine_events());
    if (tracer && judge.start()) {
      CornerTracer::Statuses home{};
      for (int id = 1; id <= kRobotsPerTeam; ++id)
        home[static_cast<std::size_t>(id - 1)] = loop.team(Team::Home).status(id);
      tracer->see_tick(loop.time() - *judge.start(), loop.engine_events(), loop.world().state(),
                       home);
    }
  }
  if (tracer) result.trace = tracer->trace();
  result.outcome = judge.outcome().value_or(CornerOutcome::Timeout);
  result.time_to_goal = judge.time_to_goal();
  if (!judge.start()) {
    result.outcome = CornerOutcome::Failed;
    result.failure = "the referee never gave START";
  }
  const auto choice = loop.team(Team::Home).corner_choice();
  result.chosen = choice ? std::string(agents::to_string(*choice)) : "none";
  result.decision = loop.team(Team::Home).corner_decision();
  result.simulated_s = loop.time();
  if (log) {
    log->event(corner_outcome_event(result, loop.time()));
    log->summary(loop.summary());
    if (!keeps_log(req.log_only, agents::to_string(strategy), to_string(result.outcome),
                   result.chosen))
      std::filesystem::remove(log->path());  // --log-only: not one of the logs asked for
  }
  return result;
}

CornerEpisode play_corner_episode(const CornerRequest& req, int episode, CornerStrategy strategy) {
  CornerTeams teams{load_team(req.home, req.config, TeamScope::Home),
                    load_team(req.away, req.config, TeamScope::Away), std::nullopt};
  return play_corner_episode(req, teams, episode, strategy);
}

}  // namespace mslsim
