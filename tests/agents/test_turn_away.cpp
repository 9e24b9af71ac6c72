// The turn to the shot away from the nearest blocker (agents/turn_away.h), blockers placed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "agents/turn_away.h"
#include "matches/config/agent_params.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

struct Fixture {
  AgentParams p = agent_params(Config::defaults());
  FieldGeometry f = kFieldMsl2024;
  Scene s;
  Fixture() {
    p.handling.turn_away = true;
    s.field = &f;
    s.params = &p;
    s.self_id = 3;
    s.self.pos = V2(0.0, 6.0);
    s.self.theta = 0.0;  // facing +x, the mouth (and the ball) at (0.368, 6)
    s.self.has_ball = true;
  }
  void blocker(const V2& at) { s.opponents = {{at, p.robot.radius}}; }
};

}  // namespace

TEST(TurnAway, TheWayThatMovesTheMouthAwayFromTheBlocker) {
  // Facing +x, a counter-clockwise turn moves the mouth towards +y.
  EXPECT_EQ(away_direction(0.0, V2(0.368, 0.0), V2(0.4, 1.0)), -1);  // blocker above: clockwise
  EXPECT_EQ(away_direction(0.0, V2(0.368, 0.0), V2(0.4, -1.0)), 1);  // below: counter-clockwise
  // Facing +y, counter-clockwise moves the mouth towards -x.
  EXPECT_EQ(away_direction(std::numbers::pi / 2, V2(0.0, 0.368), V2(-1.0, 0.4)), -1);
}

TEST(TurnAway, ANearBlockerOnTheShortWayTurnsTheRobotTheLongWay) {
  Fixture fx;
  const double want = std::numbers::pi / 2;  // the goal: a quarter turn counter-clockwise
  // The blocker 0.83 m from the ball on the short way's side: away ranks 1 - 0.83 / 2 = 0.58, the
  // short way 1 - 2 (pi / 2) / (2 pi) = 0.5: clockwise.
  fx.blocker(V2(0.6, 6.8));
  EXPECT_NEAR(short_turn_ranking(want), 0.5, 1e-12);
  EXPECT_NEAR(
      away_turn_ranking((V2(0.6, 6.8) - V2(0.368, 6.0)).norm(), fx.p.handling.turn_away_dist),
      1.0 - std::hypot(0.232, 0.8) / 2.0, 1e-12);
  EXPECT_EQ(turn_direction(fx.s, want), -1);
  // Farther (1.5 m: 0.25 < 0.5): the short way.
  fx.blocker(V2(0.368, 7.5));
  EXPECT_EQ(turn_direction(fx.s, want), 1);
  // On the other side the short way is the away way anyway.
  fx.blocker(V2(0.6, 5.2));
  EXPECT_EQ(turn_direction(fx.s, want), 1);
  // No opponent, or no turn: no direction.
  fx.s.opponents.clear();
  EXPECT_EQ(turn_direction(fx.s, want), 0);
}

TEST(TurnAway, TheCommandedHeadingLeadsTheWayRound) {
  const double want = std::numbers::pi / 2;
  EXPECT_NEAR(turn_heading(0.0, want, -1, 1.0), -1.0, 1e-12);  // a step clockwise
  EXPECT_NEAR(turn_heading(0.0, want, 1, 1.0), 1.0, 1e-12);    // a step counter-clockwise
  EXPECT_NEAR(turn_heading(1.2, want, -1, 1.0), want, 1e-12);  // within a step: straight to it
  // Clockwise past pi: -2.5 rad is 2.5 rad on the way round to pi / 2 the long way.
  EXPECT_NEAR(turn_heading(-2.5, want, -1, 1.0), -2.5 - 1.0 + 2.0 * std::numbers::pi, 1e-12);
}
