// The corner play as a part of the team (agents/part.h): it owns the play's strategy, its one
// decision (agents/corner_decision.h), whether the current plan comes from an own corner, and the
// receiver's spot (agents/corner_receiver.h); its Params are agents.set_play.*. Before START it
// places the attacker assist, the receiver, at its spot and, with agents.set_play.corner_decide
// setup, decides the play there; after START it hears the taker's decision.
#pragma once

#include "agents/agents.h"
#include "agents/corner_receiver.h"
#include "agents/part.h"
#include "agents/restart_taker.h"
#include "agents/team_view.h"

namespace mslsim::agents {

// A decision in the global frame, as the benchmark and a chooser of one's own see it.
CornerDecisionRecord corner_record(const CornerDecision& d, const TeamFrame& frame);

// The receiver's spot of one tick, and whether the play was decided there (the taker's skill
// selector is then to be forced to it).
struct CornerSpot {
  V2 spot = V2::Zero();
  bool decided = false;
};

class CornerPlayPart {
 public:
  using Params = SetPlayParams;
  CornerPlayPart(const Params& p, const TeamFrame& frame) : p_(&p), frame_(&frame) {}
  // The chooser's hook refers to this part: it stays where it is (as the team agent's Impl does).
  CornerPlayPart(const CornerPlayPart&) = delete;
  CornerPlayPart& operator=(const CornerPlayPart&) = delete;

  void set_strategy(CornerStrategy s) { c_.strategy = s; }
  // Auto's chooser of one's own, if any: it sees the decision in the global frame.
  void set_chooser(CornerChooser chooser);

  // A new set piece given: no corner play active, the receiver's spot to be chosen again; an own
  // corner starts a new decision.
  void reset(const PhaseEvent& e);

  // Before and after START of a set play: the spot of the attacker assist `receiver` (its
  // set-play pose at `nominal`), the play decided first when a setup decision is due (the taker
  // `taker` active, agents.set_play.corner_decide_delay after the CORNER). `evaluate`: an
  // evaluation tick (the spot is judged again while positioning). Passed once decided.
  struct Inputs {
    double t = 0.0;
    int receiver = 0;
    V2 nominal = V2::Zero();
    int taker = 0;
    bool evaluate = false;
    const SkillSelector* taker_selector = nullptr;  // the taker's (a setup decision's input)
  };
  PartTick<CornerSpot> tick(const TeamView& team, const Inputs& in);

  // The taker's step after START: its corner decision, if it made one, and whether the restart
  // it decided is an own corner's. True when the decision is new.
  bool on_taker(const TakerStep& st);

  // The plan's receiver holding the ball turns and shoots when the corner play was the pass.
  bool shoots_after_reception() const {
    return agents::shoots_after_reception(c_.active, c_.decision);
  }
  CornerPositioning positioning() const {
    return corner_positioning(p_->corner_decide, c_.decision);
  }
  const CornerPlay& state() const { return c_; }
  const CornerHook* hook() const { return &hook_; }
  CornerDecisionRecord record() const { return corner_record(c_.decision, *frame_); }

 private:
  void decide_at_setup(double t, const Scene& receiver, const Scene& taker_view, int taker,
                       const GamePhase& game, const V2& nominal, const SkillSelector& selector);

  const Params* p_;
  const TeamFrame* frame_;
  CornerPlay c_;
  CornerChooser chooser_;
  CornerHook hook_;  // the chooser on the decision as made here (team frame)
};

}  // namespace mslsim::agents
