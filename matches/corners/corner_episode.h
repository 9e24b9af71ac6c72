// One corner episode: the situation of (seed, episode) set up (corner_setup.h), the
// robots put at their set-play places (corner_fast_positioning.h), then played tick by tick until
// the judge names its outcome (corner_outcome.h). The home team's pusher / receiver spot is the
// situation's.
#pragma once

#include <optional>
#include <string>

#include "agents/agents.h"
#include <nlohmann/json.hpp>

#include "agents/params.h"
#include "matches/corners/corner_outcome.h"
#include "matches/corners/corner_request.h"
#include "matches/corners/corner_trace.h"
#include "matches/match/match_loop.h"

namespace mslsim {

struct CornerEpisode {
  int episode = 0;
  int draw = 0;  // the noise draw played (corner.noise_draw)
  agents::CornerStrategy strategy = agents::CornerStrategy::Auto;
  CornerOutcome outcome = CornerOutcome::Failed;
  double time_to_goal = 0.0;    // s from START, goals only
  std::string chosen = "none";  // the skill the corner taker chose ("push", "pass") or "none"
  std::string failure;          // failed: the reason
  double simulated_s = 0.0;
  std::optional<agents::CornerDecisionRecord> decision;  // how the corner play was decided
  std::optional<CornerTrace> trace;  // what happened after START (request.trace)
  nlohmann::json situation;          // corner_situation_json (null when it could not be worked out)
};

// The two teams of a request, loaded and validated once for a batch, and their engine, referee
// and agent parameters resolved once when they resolve (each episode then copies them; when
// they do not, every episode resolves its own and records why it failed).
struct CornerTeams {
  TeamSpec home, away;
  std::optional<ResolvedMatch> resolved;
};
CornerTeams load_corner_teams(const CornerRequest& request);  // InputError on a bad team

// One episode of the request's teams; `observer` (optional) is told about every tick. `draw`:
// the noise draw to play (docs/corners.md "Repeated draws"), the request's corner.noise_draw
// when absent.
CornerEpisode play_corner_episode(const CornerRequest& request, const CornerTeams& teams,
                                  int episode, agents::CornerStrategy strategy,
                                  TickObserver* observer = nullptr,
                                  std::optional<int> draw = std::nullopt);
// The same, loading the teams first (tests, single episodes).
CornerEpisode play_corner_episode(const CornerRequest& request, int episode,
                                  agents::CornerStrategy strategy);

}  // namespace mslsim
