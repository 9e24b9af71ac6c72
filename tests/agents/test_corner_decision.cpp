// The corner play's one decision (agents/corner_decision.h): a forced strategy pins it and auto
// takes the selector's free choice, on the same rankings; the receiver positions by it; the
// receiver of a decided pass shoots; the setup decision ranks each play from its own spot.
#include <gtest/gtest.h>

#include "agents/corner_decision.h"
#include "agents/corner_receiver.h"
#include "agents/skill_rankings.h"
#include "corner_world.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;
using test::our_corner;
using test::World;

namespace {

RestartRanks ranks(double push, double pass, double push_soft = 0.0, double pass_soft = 0.0) {
  return {push, pass, push_soft, pass_soft, 0};
}

}  // namespace

// Property over random rankings: push and handle pin the play, auto plays the free choice, and
// the free choice is the same under all three (it is the selector's, not the strategy's): the
// better weighted ranking (weights 1, no current skill, so no hysteresis).
TEST(CornerDecision, ForcedStrategiesPinThePlayAndAutoPlaysTheFreeChoice) {
  SkillSelectorParams equal;
  equal.weights.fill(1.0);
  const SkillSelector sel{equal};
  test::Noise n(19);
  for (int k = 0; k < 500; ++k) {
    const RestartRanks r = ranks(n.uniform(0, 1), n.uniform(0, 1));
    const Skill better = r.push > r.pass ? Skill::Push : Skill::Pass;
    const CornerDecision push =
        decide_corner_play(1.0, false, r, CornerStrategy::Push, sel, SetPlayParams{});
    const CornerDecision handle =
        decide_corner_play(1.0, false, r, CornerStrategy::Handle, sel, SetPlayParams{});
    const CornerDecision automatic =
        decide_corner_play(1.0, false, r, CornerStrategy::Auto, sel, SetPlayParams{});
    EXPECT_EQ(push.chosen, Skill::Push);
    EXPECT_EQ(handle.chosen, Skill::Pass);
    EXPECT_EQ(automatic.chosen, better);
    for (const CornerDecision& d : {push, handle, automatic}) {
      EXPECT_EQ(d.free_choice, better);
      EXPECT_TRUE(d.made());
      EXPECT_DOUBLE_EQ(d.ranks.push, r.push);
    }
  }
}

// A chooser of one's own (CornerHook) replaces auto's choice and nothing else: over random
// rankings a hook answering the opposite of the free choice is played under auto, never asked
// under push or handle (they stay pinned), and the free choice stays the selector's.
TEST(CornerDecision, AHookOfOnesOwnChoosesAutosPlayAndForcedStrategiesStayPinned) {
  SkillSelectorParams equal;
  equal.weights.fill(1.0);
  const SkillSelector sel{equal};
  test::Noise n(23);
  int calls = 0;
  const CornerHook opposite = [&calls](const CornerDecision& d) {
    ++calls;
    return d.free_choice == Skill::Push ? Skill::Pass : Skill::Push;
  };
  for (int k = 0; k < 300; ++k) {
    const RestartRanks r = ranks(n.uniform(0, 1), n.uniform(0, 1));
    const Skill better = r.push > r.pass ? Skill::Push : Skill::Pass;
    const Skill other = better == Skill::Push ? Skill::Pass : Skill::Push;
    calls = 0;
    const CornerDecision push =
        decide_corner_play(1.0, false, r, CornerStrategy::Push, sel, SetPlayParams{}, &opposite);
    const CornerDecision handle =
        decide_corner_play(1.0, false, r, CornerStrategy::Handle, sel, SetPlayParams{}, &opposite);
    EXPECT_EQ(calls, 0);
    const CornerDecision automatic =
        decide_corner_play(1.0, false, r, CornerStrategy::Auto, sel, SetPlayParams{}, &opposite);
    EXPECT_EQ(calls, 1);
    EXPECT_EQ(push.chosen, Skill::Push);
    EXPECT_EQ(handle.chosen, Skill::Pass);
    EXPECT_EQ(automatic.chosen, other);
    EXPECT_EQ(automatic.free_choice, better);
  }
  const CornerHook empty;
  EXPECT_EQ(decide_corner_play(1.0, false, ranks(0.9, 0.1), CornerStrategy::Auto, sel,
                               SetPlayParams{}, &empty)
                .chosen,
            Skill::Push);
}

// The push weight steers auto (thesis §2.2.2.1: rankings x weights): 0.5 x 0.8 < 1 x 0.5.
TEST(CornerDecision, TheWeightsSteerTheFreeChoice) {
  SkillSelectorParams half;
  half.weights.fill(1.0);
  half.weights[static_cast<int>(Skill::Push)] = 0.5;
  const CornerDecision d = decide_corner_play(2.0, true, ranks(0.8, 0.5), CornerStrategy::Auto,
                                              SkillSelector{half}, SetPlayParams{});
  EXPECT_EQ(d.chosen, Skill::Pass);
  ASSERT_TRUE(d.selection);
  EXPECT_DOUBLE_EQ(d.selection->weighted[static_cast<int>(Skill::Push)], 0.4);
  EXPECT_TRUE(d.at_setup);
  // Neither ranks: the soft values decide (x fallback_scale), the weights still steering.
  EXPECT_EQ(decide_corner_play(2.0, false, ranks(0, 0, 0.9, 0.2), CornerStrategy::Auto,
                               SkillSelector{half}, SetPlayParams{})
                .chosen,
            Skill::Push);
  EXPECT_EQ(decide_corner_play(2.0, false, ranks(0, 0, 0.3, 0.2), CornerStrategy::Auto,
                               SkillSelector{half}, SetPlayParams{})
                .chosen,
            Skill::Pass);
}

// The receiver's positioning: one for both plays with a taker decision, whatever was chosen;
// with a setup decision the nominal spot until it is made, then the chosen play's own.
TEST(CornerDecision, ThePositioningFollowsTheDecision) {
  CornerDecision none;
  CornerDecision push;
  push.t = 0.3;
  push.chosen = Skill::Push;
  CornerDecision pass = push;
  pass.chosen = Skill::Pass;
  for (const CornerDecision& d : {none, push, pass})
    EXPECT_EQ(corner_positioning(CornerDecide::Taker, d), CornerPositioning::Shared);
  EXPECT_EQ(corner_positioning(CornerDecide::Setup, none), CornerPositioning::Nominal);
  EXPECT_EQ(corner_positioning(CornerDecide::Setup, push), CornerPositioning::Push);
  EXPECT_EQ(corner_positioning(CornerDecide::Setup, pass), CornerPositioning::Pass);
}

// Ball handling at a corner is receive, turn and shoot (thesis §1.2): the receiver shoots when
// the decided play was the pass, not a push play's pusher, not outside a corner play.
TEST(CornerDecision, TheReceiverOfADecidedPassShoots) {
  CornerDecision pass;
  pass.t = 1.0;
  pass.chosen = Skill::Pass;
  CornerDecision push = pass;
  push.chosen = Skill::Push;
  EXPECT_TRUE(shoots_after_reception(true, pass));
  EXPECT_FALSE(shoots_after_reception(true, push));
  EXPECT_FALSE(shoots_after_reception(false, pass));
  EXPECT_FALSE(shoots_after_reception(true, CornerDecision{}));
}

// Before START each play is ranked from its own spot: with open lanes both stand at the nominal
// spot and the pass ranks as pass_ranking does there; with a defender on the lane the spots move
// (the push's less, its drift costing more: corner_push_drift_cost 0.5 > corner_spot_drift_cost
// 0.2), and each ranking is the one of its own spot.
TEST(CornerDecision, TheSetupRanksEachPlayFromItsOwnSpot) {
  World w;
  const SetPiece sp = our_corner();
  const V2 nominal = corner_spot(sp, w.p.set_play, w.f);
  Scene receiver = w.s;
  receiver.self_id = 3;
  receiver.self.pos = nominal;
  Scene taker = w.s;
  taker.self_id = 4;
  taker.self.pos = sp.ball + V2(0.3, 0.3);
  const SetupRanks open = corner_setup_ranks(receiver, taker, 4, sp, nominal, sp.ball);
  EXPECT_EQ(open.spot_push, nominal);
  EXPECT_EQ(open.spot_pass, nominal);
  RobotTrack at;
  at.id = 3;
  at.valid = true;
  at.pos = nominal;
  EXPECT_DOUBLE_EQ(open.ranks.pass, pass_ranking(taker, sp.ball, at));
  const V2 mid = 0.5 * (sp.ball + nominal);
  w.opponent(mid.x(), mid.y());
  receiver.opponents = w.s.opponents;
  taker.opponents = w.s.opponents;
  const SetupRanks blocked = corner_setup_ranks(receiver, taker, 4, sp, nominal, sp.ball);
  EXPECT_NE(blocked.spot_pass, nominal);
  EXPECT_LE((blocked.spot_push - nominal).norm(), (blocked.spot_pass - nominal).norm() + 1e-12);
  at.pos = blocked.spot_pass;
  EXPECT_DOUBLE_EQ(blocked.ranks.pass, pass_ranking(taker, sp.ball, at));
}
