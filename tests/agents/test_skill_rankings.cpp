// The skill rankings (agents/skill_rankings.h): how free a pass's receiver is, hand-worked and
// as a property over seeded scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "agents/skill_rankings.h"
#include "corner_world.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;
using test::World;

// ---- receiver_freedom ------------------------------------------------------------------------

TEST(SkillRankings, ReceiverFreedomHandWorked) {
  World w;
  // A receiver at (0, 5) served from (0, 9), facing the goal already: no turn needed; an opponent
  // 4 m away: gap 4 - 0.3 - 0.3 = 3.4 m at 5 m/s = 0.68 s of the 1 s wanted.
  EXPECT_EQ(receiver_freedom(w.s, V2(0, 9), V2(0, 5)), 1.0);  // no opponents
  w.opponent(4, 5);
  EXPECT_NEAR(receiver_freedom(w.s, V2(0, 9), V2(0, 5)), 0.68, 1e-12);
  // Served from the side (5, 5): a quarter turn at 2.5 rad/s = 0.6283 s; the opponent at (0, 0),
  // gap 4.4 m = 0.88 s: 0.88 - 0.6283 = 0.2517.
  w.s.opponents.clear();
  w.opponent(0, 0);
  EXPECT_NEAR(receiver_freedom(w.s, V2(5, 5), V2(0, 5)), 0.88 - 0.5 * std::numbers::pi / 2.5,
              1e-12);
  // An opponent next to the receiver: no time at all.
  w.s.opponents.clear();
  w.opponent(0.55, 5);
  EXPECT_EQ(receiver_freedom(w.s, V2(0, 9), V2(0, 5)), 0.0);
  // The check off (pass_pressure_time = 0): always free.
  w.p.skill_selector.pass_pressure_time = 0.0;
  EXPECT_EQ(receiver_freedom(w.s, V2(0, 9), V2(0, 5)), 1.0);
}

TEST(SkillRankings, ReceiverFreedomIgnoresTheKeeperInItsGoalArea) {
  World w;
  // Receiver (0.5, 9) served along its line to the goal (no turn).
  const V2 rec(0.5, 9.0), from = rec + 0.5 * (V2(0, 11) - rec);
  w.opponent(0.5, 10.6);  // the keeper inside the goal area (y > 10.25, |x| < 1.95)
  EXPECT_NEAR(receiver_freedom(w.s, from, rec), 1.0, 1e-12);
  // The same robot just in front of the goal area counts: gap 1.2 - 0.6 = 0.6 m = 0.12 s.
  w.s.opponents.clear();
  w.opponent(0.5, 10.2);
  EXPECT_NEAR(receiver_freedom(w.s, from, rec), 0.12, 1e-9);
  // Beside the goal area (|x| > 1.95) at the keeper's depth it counts too.
  w.s.opponents.clear();
  w.opponent(2.1, 10.6);
  EXPECT_LT(receiver_freedom(w.s, from, V2(2.1, 9.2)), 1.0);
}

TEST(SkillRankings, ReceiverFreedomIsMonotoneInTheOpponentsDistance) {
  test::Noise n(111);
  for (int k = 0; k < 1000; ++k) {
    World w;
    const V2 rec(n.uniform(-6, 6), n.uniform(-8, 8)), from(n.uniform(-6, 6), n.uniform(-10, 10));
    const double a = n.uniform(-std::numbers::pi, std::numbers::pi);
    const V2 dir(std::cos(a), std::sin(a));
    double last = -1.0;
    for (double d = 0.0; d <= 10.0; d += 0.5) {
      w.s.opponents.clear();
      w.opponent(rec.x() + d * dir.x(),
                 std::min(rec.y() + d * dir.y(), 10.0));  // never in the goal area
      const double f = receiver_freedom(w.s, from, rec);
      EXPECT_GE(f, 0.0);
      EXPECT_LE(f, 1.0);
      if (d <= 0.6) {
        EXPECT_EQ(f, 0.0) << k;  // in contact
      }
      if (rec.y() + d * dir.y() <= 10.0) {
        EXPECT_GE(f, last - 1e-12) << k << " at " << d;
        last = f;
      }
    }
  }
}
