// The restart taker of an own set piece (docs/design.md §3b): the field robot nearest the placed
// ball. Before START it goes round the ball to its place behind it; after START it waits for the
// receivers to settle (agents.set_play.taker_wait), then a penalty is shot, and any other
// restart (indirect) is passed or push-passed to a team-mate, the corner play for an own
// corner. Its kick is confirmed when seen leaving (agents/team_plan.h RestartKick).
#pragma once

#include <optional>
#include <span>

#include "agents/corner_decision.h"
#include "agents/part.h"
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
  int mate = 0;  // for whom
  bool valid = false;
  RestartRanks ranks() const;  // the decision's inputs
};

// The restart taker's state between ticks: who takes, its rankings, its kick.
struct RestartTakerState {
  int id = 0;  // the taker, 0 = none chosen yet
  TakerRankings rankings;
  RestartKick kick;
};
// A new set piece given: no taker chosen, no kick sent, the rankings to be made again.
inline RestartTakerState reset_on_set_piece(RestartTakerState s) {
  s.id = 0;
  s.kick = {};
  s.rankings.valid = false;
  return s;
}

// ---- the taker's step --------------------------------------------------------------------------

struct TakerInputs {
  double t = 0.0;
  const TeamPlan& plan;
  const RestartTakerState& taker;
  bool evaluate = false;  // an evaluation tick: the rankings are made again
  // An own corner: the strategy (pins the decision) and the decision once made.
  CornerStrategy corner_strategy = CornerStrategy::Auto;
  const CornerDecision& corner_decision;
  const SkillSelector& selector;
  bool must_release = false;  // the hold-still budget is used up (agents/rule_keeping.h)
  const CornerHook* corner_hook = nullptr;  // auto's chooser of one's own, if any
};
struct TakerStep {
  RobotIntent intent;
  TeamPlan plan;  // the plan it passes in (its kick not yet marked: see `confirmed`)
  RestartTakerState taker;
  std::optional<SentKick> confirmed;  // its kick was seen leaving this tick
  // The decision it made this tick (push or pass; at a corner, the corner play's).
  std::optional<RestartKickChoice> decision;
  bool corner = false;                            // ... at an own corner
  std::optional<CornerDecision> corner_decision;  // the corner play, decided this tick
};
// After START of an own set piece. The taker alone: the team-mates hold their set-play spots.
// At an own corner the play is the corner decision's (made here at the taker's first ranking
// when not made before START); every other restart is the skill selector's (restart_push_or_pass).
TakerStep taker_step(const TeamView& team, const TakerInputs& in);

// ---- the part ----------------------------------------------------------------------------------

// The restart taker as a part (agents/part.h): it owns who takes, its rankings, its kick and its
// retouch lock; its Params are agents.set_play.*. It chooses itself while an own set piece is
// positioned, steps after START, sees its kick go when the ball is in play, and stays off the
// ball under the lock until a team-mate has it.
class RestartTaker {
 public:
  using Params = SetPlayParams;
  explicit RestartTaker(const Params& p) : p_(&p) {}

  // A new set piece given: no taker chosen, no kick sent, the rankings to be made again.
  void reset(const PhaseEvent& e);
  // Positioning an own set piece: the field robot nearest the placed ball takes, chosen once.
  void choose(const TeamView& team);
  // The restart's ball is in play at `t`: a kick still pending went (returned, to be counted),
  // and the taker of an own set piece is locked (agents.set_play.retouch_lock).
  std::optional<SentKick> on_in_play(double t, bool ours);
  // The lock's release (release_lock): another team-mate holds the ball as the locked robot's
  // worldmodel sees it (the ball seen by the coordinator `coordinator_view`), or an opponent
  // intercepted it.
  void watch_lock(const TeamView& team, double t, const Scene& coordinator_view);

  // The taker's step after START (taker_step; `in.taker` is this part's state). Passed when its
  // kick was seen leaving; diagnostics name the restart chosen ("push" / "pass").
  struct Inputs {
    double t = 0.0;
    const TeamPlan& plan;
    bool evaluate = false;
    CornerStrategy corner_strategy = CornerStrategy::Auto;
    const CornerDecision& corner_decision;
    const SkillSelector& selector;
    bool must_release = false;
    const CornerHook* corner_hook = nullptr;
  };
  PartTick<TakerStep> tick(const TeamView& team, const Inputs& in);

  int id() const { return s_.id; }
  int locked() const { return lock_.id; }
  const RestartTakerState& state() const { return s_; }
  const RetouchLock& lock() const { return lock_; }

 private:
  const Params* p_;
  RestartTakerState s_;
  RetouchLock lock_;
};

}  // namespace mslsim::agents
