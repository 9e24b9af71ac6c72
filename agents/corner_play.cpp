#include "agents/corner_play.h"

namespace mslsim::agents {

CornerDecisionRecord corner_record(const CornerDecision& d, const TeamFrame& frame) {
  CornerDecisionRecord r;
  r.t = d.t;
  r.at_setup = d.at_setup;
  r.chosen = d.chosen;
  r.free_choice = d.free_choice;
  r.push_rank = d.ranks.push;
  r.pass_rank = d.ranks.pass;
  r.push_soft = d.ranks.push_soft;
  r.pass_soft = d.ranks.pass_soft;
  r.failed = d.ranks.failed;
  r.features = d.features;
  if (d.at_setup) {
    r.spot_push = frame.to_global(d.spot_push);
    r.spot_pass = frame.to_global(d.spot_pass);
  }
  return r;
}

void CornerPlayPart::set_chooser(CornerChooser chooser) {
  chooser_ = std::move(chooser);
  hook_ = nullptr;
  if (chooser_)
    hook_ = [this](const CornerDecision& d) { return chooser_(corner_record(d, *frame_)); };
}

void CornerPlayPart::reset(const PhaseEvent& e) {
  if (e.change == PhaseChange::SetPieceGiven) c_ = reset_on_set_piece(c_, e.next.our_corner(), e.t);
}

PartTick<CornerSpot> CornerPlayPart::tick(const TeamView& team, const Inputs& in) {
  PartTick<CornerSpot> out;
  out.diag.robot = in.receiver;
  const GamePhase& game = team.game;
  const int tk = in.taker;
  const Scene& receiver = team.scene(in.receiver);
  const Scene* taker_view = tk == 0 ? nullptr : team.active[tk - 1] ? &team.scene(tk) : &receiver;
  if (p_->corner_decide == CornerDecide::Setup && game.phase == Phase::Positioning &&
      !c_.decision.made() && tk != 0 && team.active[tk - 1] &&
      in.t - c_.t_given >= p_->corner_decide_delay && in.taker_selector) {
    decide_at_setup(in.t, receiver, team.scene(tk), tk, game, in.nominal, *in.taker_selector);
    out.intent.decided = true;
    out.status = PartStatus::Passed;
    out.diag.decided = c_.decision.chosen == Skill::Push ? "push" : "pass";
  }
  c_.receiver =
      corner_receiver_spot(c_.receiver, {receiver, game.set_piece, in.nominal, positioning(),
                                         in.evaluate && game.phase == Phase::Positioning,
                                         taker_view, tk, game.live_ball});
  out.intent.spot = c_.receiver.spot;
  return out;
}

// The corner play decided before START, from the rankings each play would have from its own
// spot as the taker sees them.
void CornerPlayPart::decide_at_setup(double t, const Scene& receiver, const Scene& taker_view,
                                     int taker, const GamePhase& game, const V2& nominal,
                                     const SkillSelector& selector) {
  const SetupRanks r =
      corner_setup_ranks(receiver, taker_view, taker, game.set_piece, nominal, game.live_ball);
  CornerDecision& d = c_.decision;
  d = decide_corner_play(t, true, r.ranks, c_.strategy, selector, *p_);
  d.spot_push = r.spot_push;
  d.spot_pass = r.spot_pass;
  d.features =
      corner_features({taker_view, game.live_ball, r.spot_pass, r.spot_push, receiver.self_id,
                       r.push, r.ranks.push_soft, r.ranks.pass, r.ranks.pass_soft});
  // A chooser of one's own sees the decision with its spots and features.
  if (c_.strategy == CornerStrategy::Auto && hook_)
    d.chosen = hook_(d) == Skill::Push ? Skill::Push : Skill::Pass;
}

bool CornerPlayPart::on_taker(const TakerStep& st) {
  if (st.corner_decision) c_.decision = *st.corner_decision;
  if (st.decision) c_.active = st.corner;
  return st.corner_decision.has_value();
}

}  // namespace mslsim::agents
