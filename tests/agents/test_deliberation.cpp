// The deliberative layer's gate (agents/deliberation.h, docs/design.md §1): every_tick always
// deliberates; on_events only on new information, an outcome of the last deliberation, or a due
// clock; and a plan mark changes with each thing it marks.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "agents/deliberation.h"

using namespace mslsim::agents;

namespace {

constexpr double kTick = 0.005;  // s, the default match tick
const DeliberationOutcome kNothing{};

}  // namespace

TEST(Deliberation, EveryTickIsAlwaysDue) {
  DeliberationGate g(Deliberation::EveryTick);
  EXPECT_TRUE(g.due(0.0));
  g.deliberated(kNothing, 10.0);
  for (int k = 1; k < 100; ++k) EXPECT_TRUE(g.due(k * kTick)) << k;
}

TEST(Deliberation, OnEventsIsDueFirstThenOnlyOnNews) {
  DeliberationGate g(Deliberation::OnEvents);
  EXPECT_TRUE(g.due(0.0));  // nothing deliberated yet
  g.deliberated(kNothing, 0.1);
  EXPECT_FALSE(g.due(kTick));
  EXPECT_FALSE(g.due(2 * kTick));
  g.news();  // a vision frame
  EXPECT_TRUE(g.due(3 * kTick));
  g.deliberated(kNothing, 0.1);
  EXPECT_FALSE(g.due(4 * kTick));
}

TEST(Deliberation, OnEventsIsDueAtItsClock) {
  DeliberationGate g(Deliberation::OnEvents);
  g.deliberated(kNothing, 0.1);  // the next team packet at 0.1 s
  EXPECT_FALSE(g.due(0.095));
  EXPECT_TRUE(g.due(0.1));          // a tick landing on the clock
  EXPECT_TRUE(g.due(0.1 - 1e-13));  // ... up to rounding
  EXPECT_TRUE(g.due(0.105));        // the first tick after it
}

TEST(Deliberation, EachOutcomeOfADeliberationCallsForAnother) {
  for (const DeliberationOutcome o :
       {DeliberationOutcome{.plan_changed = true}, DeliberationOutcome{.decided = true},
        DeliberationOutcome{.pushed = true}, DeliberationOutcome{.kicking = 0b00100}}) {
    DeliberationGate g(Deliberation::OnEvents);
    g.deliberated(o, 1.0);
    EXPECT_TRUE(g.due(kTick));
    g.deliberated(kNothing, 1.0);  // settled
    EXPECT_FALSE(g.due(2 * kTick));
  }
}

TEST(Deliberation, AKickRepeatedWhileUnconfirmedIsNoNewKick) {
  DeliberationGate g(Deliberation::OnEvents);
  g.deliberated({.kicking = 0b00010}, 1.0);  // robot 2 kicks
  EXPECT_TRUE(g.due(kTick));
  g.deliberated({.kicking = 0b00010}, 1.0);  // ... and again: the same restart kick
  EXPECT_FALSE(g.due(2 * kTick));
  g.deliberated({.kicking = 0b01010}, 1.0);  // robot 4 kicks too
  EXPECT_TRUE(g.due(3 * kTick));
  g.deliberated({}, 1.0);
  g.deliberated({.kicking = 0b00010}, 1.0);  // robot 2 again after a pause: a new kick
  EXPECT_TRUE(g.due(4 * kTick));
}

// Seeded random sequences of news and outcomes against a second statement of the rule: the
// gate is due at a tick exactly when news came since the last deliberation, that deliberation
// had an outcome, or its clock is due.
TEST(Deliberation, OnEventsFollowsTheRuleOverRandomSequences) {
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    std::mt19937_64 rng(seed);
    std::bernoulli_distribution news(0.3), outcome(0.1);
    DeliberationGate g(Deliberation::OnEvents);
    bool pending = true, carried = false;
    double wake = 0.0;
    for (int k = 0; k < 400; ++k) {
      const double t = k * kTick;
      if (news(rng)) {
        g.news();
        pending = true;
      }
      const bool expected = pending || carried || t >= wake;
      ASSERT_EQ(g.due(t), expected) << "seed " << seed << " tick " << k;
      if (!expected) continue;
      carried = outcome(rng);
      wake = t + 0.1025;  // between two ticks: no rounding at the edge
      pending = false;
      g.deliberated({.decided = carried}, wake);
    }
  }
}

TEST(Deliberation, APlanMarkChangesWithEachThingItMarks) {
  TeamPlan plan;
  GamePhase game;
  const PlanMark m = plan_mark(plan, game, 0, 0, false);
  EXPECT_EQ(plan_mark(plan, game, 0, 0, false), m);
  EXPECT_NE(plan_mark(plan, game, 2, 0, false), m);  // a taker chosen
  EXPECT_NE(plan_mark(plan, game, 0, 3, false), m);  // a retouch lock
  EXPECT_NE(plan_mark(plan, game, 0, 0, true), m);   // a corner play decided
  GamePhase restart = game;
  restart.phase = Phase::Restart;
  EXPECT_NE(plan_mark(plan, restart, 0, 0, false), m);
  TeamPlan shot = plan;
  shot.shot = true;
  EXPECT_NE(plan_mark(shot, game, 0, 0, false), m);
  TeamPlan push = plan;
  push.kind = TeamPlan::Kind::Push;
  EXPECT_NE(plan_mark(push, game, 0, 0, false), m);
  TeamPlan receiver = plan;
  receiver.receiver = 4;
  EXPECT_NE(plan_mark(receiver, game, 0, 0, false), m);
}

// The restart's and the corner's timers: the first of START (or the CORNER) + each delay that
// is still ahead, by hand: START at 2.0 s with delays 0.5, 1.0 and 3.0 s.
TEST(Deliberation, TheNextTimerIsTheFirstStillAhead) {
  EXPECT_DOUBLE_EQ(next_clock_after(2.1, 2.0, {0.5, 1.0, 3.0}), 2.5);
  EXPECT_DOUBLE_EQ(next_clock_after(2.5, 2.0, {0.5, 1.0, 3.0}), 3.0);  // 2.5 is due now: passed
  EXPECT_DOUBLE_EQ(next_clock_after(2.7, 2.0, {3.0, 1.0, 0.5}), 3.0);  // order does not matter
  EXPECT_DOUBLE_EQ(next_clock_after(4.9, 2.0, {0.5, 1.0, 3.0}), 5.0);
  EXPECT_EQ(next_clock_after(5.0, 2.0, {0.5, 1.0, 3.0}), std::numeric_limits<double>::infinity());
  EXPECT_EQ(next_clock_after(0.0, 0.0, {}), std::numeric_limits<double>::infinity());
}

// A timer woken at is a deliberation at the first strategy tick at or after it, even with no news.
TEST(Deliberation, OnEventsWakesAtATimerWithoutNews) {
  DeliberationGate g(Deliberation::OnEvents);
  g.deliberated(kNothing, next_clock_after(1.0, 0.8, {0.3}));  // due at 1.1 s
  for (int k = 1; k < 20; ++k) EXPECT_FALSE(g.due(1.0 + k * kTick)) << k;
  EXPECT_TRUE(g.due(1.0 + 20 * kTick));
}
