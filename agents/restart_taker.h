// The restart taker of an own set piece (DESIGN §3b): the field robot nearest the placed ball.
// Before START it goes round the ball to its place behind it; after START it waits for the
// receivers to settle (agents.set_play.taker_wait), then a penalty is shot, and any other
// restart (indirect) is passed or push-passed to a team-mate, the corner play for an own
// corner. Its kick is confirmed when seen leaving (agents/team_plan.h RestartKick).
#pragma once

#include <optional>
#include <span>

#include "agents/robot_intent.h"
#include "agents/rule_keeping.h"
#include "agents/skill_rankings.h"
#include "agents/skill_selector.h"
#include "agents/team_plan.h"
#include "agents/team_view.h"

namespace mslsim::agents {

// Who takes: the active field robot (not the goalkeeper) nearest `ball`; 0 when none.
int choose_taker(const V2& ball, const std::array<Scene, kRobotsPerTeam>& scenes,
                 const std::array<bool, kRobotsPerTeam>& active, int goalkeeper_id);

// The taker's rankings of its two restarts to one team-mate, cached at agents.rates.evaluation_hz
// like the attacker main's (12 push rankings a tick were a fifth of a corner episode's cost).
struct TakerRankings {
  PushPlan push;           // the push pass
  double pass = 0.0;       // the flat pass
  double push_soft = 0.0;  // the same without the hard conditions and lanes
  double pass_soft = 0.0;
  int mate = 0;            // for whom
  bool valid = false;
};

// The restart taker's state between ticks: who takes, its rankings, its kick.
struct RestartTakerState {
  int id = 0;  // the taker, 0 = none chosen yet
  TakerRankings rankings;
  RestartKick kick;
};

// ---- the decision between push and pass --------------------------------------------------------

// What the restart is played as: a push pass (to the team-mate's push) or a pass, and the
// skill selector's decision behind it when it made one.
struct RestartKickChoice {
  bool push = false;
  bool selected = false;
  std::optional<SkillChoice> choice;
};
// The one decision between push and pass at a restart. At an own corner (`corner` set) a
// forced strategy pins it (push, handle); auto, and every other restart, leaves it to the
// skill selector (its weights and hysteresis) over the two rankings. A restart must be taken:
// when neither ranks (a hard condition of the push fails, the pass lane is blocked), their soft
// values decide, scaled by agents.set_play.fallback_scale far below any real ranking, so that the
// weights still steer the choice; and a pass, the restart that is always possible, never ranks
// below agents.set_play.pass_floor.
RestartKickChoice restart_push_or_pass(const TakerRankings& r, std::optional<CornerStrategy> corner,
                                       const SkillSelector& selector, const SetPlayParams& p);

// ---- the taker's step --------------------------------------------------------------------------

struct TakerInputs {
  double t = 0.0;
  const TeamPlan& plan;
  const RestartTakerState& taker;
  bool evaluate = false;  // an evaluation tick: the rankings are made again
  CornerStrategy corner_strategy = CornerStrategy::Auto;
  const SkillSelector& selector;
  bool must_release = false;  // the hold-still budget is used up (agents/rule_keeping.h)
};
struct TakerStep {
  RobotIntent intent;
  TeamPlan plan;  // the plan it passes in (its kick not yet marked: see `confirmed`)
  RestartTakerState taker;
  std::optional<SentKick> confirmed;  // its kick was seen leaving this tick
  // The decision it made this tick (push or pass; at a corner, the corner play's).
  std::optional<RestartKickChoice> decision;
  bool corner = false;  // ... at an own corner
};
// After START of an own set piece. The taker alone: the team-mates hold their set-play spots.
TakerStep taker_step(const TeamView& team, const TakerInputs& in);

}  // namespace mslsim::agents
