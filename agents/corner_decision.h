// The corner play's one decision (thesis §3.3.1: the ball holder's skill selector
// chooses between the push and ball handling). It is made once per own corner: at the taker's
// first ranking after START (agents.set_play.corner_decide taker), or before START
// (setup) from the rankings the two plays would have from their own spots. The corner
// benchmark's forced strategies pin it; auto leaves it to the selector. Everything after it
// depends on the decision alone (a push play is tried as a forced push is, a pass play's
// receiver turns and shoots), so that auto plays exactly the forced play it chose.
#pragma once

#include <functional>
#include <optional>

#include "agents/corner_features.h"
#include "agents/corner_model.h"
#include "agents/params.h"
#include "agents/skill_selector.h"
#include "agents/team_frame.h"

namespace mslsim::agents {

// The two restarts' rankings to one team-mate: the push pass and the flat pass, and the same
// without their yes/no parts (what a restart that must be taken compares when neither ranks).
struct RestartRanks {
  double push = 0.0, pass = 0.0;
  double push_soft = 0.0, pass_soft = 0.0;
  int failed = 0;  // the push's failed hard condition (strategy::PushHardCondition, 0: none)
};

// What a restart is played as: a push pass or a pass, and the skill selector's decision
// behind it when it made one.
struct RestartKickChoice {
  bool push = false;
  bool selected = false;
  std::optional<SkillChoice> choice;
};
// The skill selector's choice between push and pass at a restart (its weights and hysteresis
// over the two rankings). A restart must be taken: when neither ranks, their soft values
// decide, scaled by agents.set_play.fallback_scale far below any real ranking, so that the
// weights still steer; a pass, the restart that is always possible, never ranks below
// agents.set_play.pass_floor.
RestartKickChoice restart_push_or_pass(const RestartRanks& r, const SkillSelector& selector,
                                       const SetPlayParams& p);

struct CornerDecision {
  double t = -1.0;                       // s; < 0: not made yet
  bool at_setup = false;                 // before START (setup) or at the taker
  Skill chosen = Skill::Pass;            // the play: push or pass (ball handling)
  Skill free_choice = Skill::Pass;       // the selector's choice, whatever the strategy pins
  RestartRanks ranks;                    // what it was made on
  std::optional<SkillChoice> selection;  // the selector's record of the free choice
  V2 spot_push = V2::Zero(),
     spot_pass = V2::Zero();  // setup: the spots the plays take (team frame)
  CornerFeatures features;    // what the taker knew (agents/corner_features.h)
  bool made() const { return t >= 0.0; }
};
// A chooser of auto's play of one's own (a Python selector, a plugin's; agents.h CornerChooser):
// given the decision as made (its free choice the skill selector's), it returns the play, push or
// pass.
using CornerHook = std::function<Skill(const CornerDecision&)>;

// The decision at time t: the selector's free choice, pinned by a forced strategy; under auto the
// hook's answer when there is one (the free choice stays the selector's). With a learned model
// (agents.skill_selector.corner_model) the free choice is the model's: the play with the higher
// predicted success on `features`. The features (what the decider knew) are part of the
// decision, so that the hook sees them too.
CornerDecision decide_corner_play(double t, bool at_setup, const RestartRanks& ranks,
                                  CornerStrategy strategy, const SkillSelector& selector,
                                  const SetPlayParams& p, const CornerHook* hook = nullptr,
                                  const CornerFeatures& features = {},
                                  const CornerModel* model = nullptr);

// How the corner receiver positions before START: at its nominal spot while a setup decision
// is pending; as a push play (the push's spot, in its push pose) or a pass play (the pass's
// spot, facing the ball) once it is made; with a taker decision, one positioning for both
// plays (the push's spot while the push would rank there, else the pass's).
enum class CornerPositioning : std::uint8_t { Nominal, Shared, Push, Pass };
CornerPositioning corner_positioning(CornerDecide decide, const CornerDecision& d);

// The receiver of a corner pass turns and shoots (ball handling, thesis §1.2) when the play
// decided was the pass.
bool shoots_after_reception(bool corner_play, const CornerDecision& d);

}  // namespace mslsim::agents
