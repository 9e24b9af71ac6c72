// Restart placement (docs/design.md §3b): throw-in on the touch line where the ball crossed; corner
// in the nearest corner arc; goal kick on the nearest restart spot of the penalty-mark line; free
// kick where the foul happened (nearest restart spot inside a penalty area); penalty on the
// penalty mark; dropped ball where the ball was.
#include <cmath>

#include "tests/referee/referee_test_util.h"

namespace mslsim::referee::test {
namespace {

class Placement : public testing::TestWithParam<Side> {
 protected:
  const FieldGeometry& f = kFieldMsl2024;
  RefereeParams p = rule_params();
  void expect_at(Vec2 got, Vec2 want) {
    EXPECT_NEAR(got.x, want.x, 1e-9);
    EXPECT_NEAR(got.y, want.y, 1e-9);
  }
};

TEST_P(Placement, ThrowInForTheOpponentsWhereTheBallCrossed) {
  const Side s = GetParam();
  const Restart r = out_of_play_restart(f, p, engine::Line::Touch, s.p(7.11, 2.5), s.t(Team::Home));
  EXPECT_EQ(r.kind, RefboxCommandKind::Throwin);
  EXPECT_EQ(r.team, s.t(Team::Away));
  expect_at(r.ball, s.p(7.0, 2.5));
}

TEST_P(Placement, CornerWhenTheDefenderTouchedLast) {
  const Side s = GetParam();
  // Over the home goal line, left of the goal, last touched by a home robot.
  const Restart r =
      out_of_play_restart(f, p, engine::Line::Goal, s.p(-2.5, -11.11), s.t(Team::Home));
  EXPECT_EQ(r.kind, RefboxCommandKind::Corner);
  EXPECT_EQ(r.team, s.t(Team::Away));
  expect_at(r.ball, s.p(-7.0 + 0.25, -11.0 + 0.25));
  const Vec2 corner = s.p(-7.0, -11.0);
  EXPECT_LE(std::hypot(r.ball.x - corner.x, r.ball.y - corner.y), 0.75);
}

TEST_P(Placement, GoalKickWhenTheAttackerTouchedLast) {
  const Side s = GetParam();
  const Restart r = out_of_play_restart(f, p, engine::Line::Goal, s.p(4.0, 11.11), s.t(Team::Home));
  EXPECT_EQ(r.kind, RefboxCommandKind::Goalkick);
  EXPECT_EQ(r.team, s.t(Team::Away));
  expect_at(r.ball, s.p(3.5, 11.0 - 3.6));
}

TEST_P(Placement, NoLastTouchGivesADroppedBallInsideTheField) {
  const Side s = GetParam();
  const Restart r = out_of_play_restart(f, p, engine::Line::Touch, s.p(7.2, 1.0), std::nullopt);
  EXPECT_EQ(r.kind, RefboxCommandKind::DropBall);
  EXPECT_FALSE(r.team.has_value());
  expect_at(r.ball, s.p(7.0, 1.0));
}

TEST_P(Placement, FreeKickWhereTheFoulHappened) {
  const Side s = GetParam();
  const Restart r = foul_restart(f, p, s.t(Team::Home), s.p(1.0, 2.0), true);
  EXPECT_EQ(r.kind, RefboxCommandKind::Freekick);
  EXPECT_EQ(r.team, s.t(Team::Away));
  expect_at(r.ball, s.p(1.0, 2.0));
}

TEST_P(Placement, ChargingInTheOwnPenaltyAreaIsAPenalty) {
  const Side s = GetParam();
  const Restart r = foul_restart(f, p, s.t(Team::Home), s.p(-1.0, -10.0), true);
  EXPECT_EQ(r.kind, RefboxCommandKind::Penalty);
  EXPECT_EQ(r.team, s.t(Team::Away));
  expect_at(r.ball, s.p(0.0, -7.4));
}

TEST_P(Placement, OtherFoulsInAPenaltyAreaMoveToTheNearestRestartSpot) {
  const Side s = GetParam();
  // A non-physical foul of the defenders in their own area.
  Restart r = foul_restart(f, p, s.t(Team::Home), s.p(-1.0, -10.0), false);
  EXPECT_EQ(r.kind, RefboxCommandKind::Freekick);
  EXPECT_EQ(r.team, s.t(Team::Away));
  expect_at(r.ball, s.p(-3.5, -7.4));
  // An attacker's foul in the opponents' area: free kick for the defenders from their spot.
  r = foul_restart(f, p, s.t(Team::Home), s.p(2.0, 10.0), true);
  EXPECT_EQ(r.kind, RefboxCommandKind::Freekick);
  EXPECT_EQ(r.team, s.t(Team::Away));
  expect_at(r.ball, s.p(3.5, 7.4));
}

TEST_P(Placement, DroppedBallWhereTheBallWas) {
  const Side s = GetParam();
  Restart r = dropped_ball_restart(f, p, s.p(2.0, 3.0));
  EXPECT_EQ(r.kind, RefboxCommandKind::DropBall);
  expect_at(r.ball, s.p(2.0, 3.0));
  r = dropped_ball_restart(f, p, s.p(-0.5, 9.5));  // inside a penalty area
  expect_at(r.ball, s.p(-3.5, 7.4));
  r = dropped_ball_restart(f, p, s.p(7.5, 0.0));  // beyond the touch line
  expect_at(r.ball, s.p(7.0, 0.0));
}

TEST_P(Placement, KickoffOnTheCentreMark) {
  const Side s = GetParam();
  const Restart r = kickoff_restart(s.t(Team::Away));
  EXPECT_EQ(r.kind, RefboxCommandKind::Kickoff);
  EXPECT_EQ(r.team, s.t(Team::Away));
  expect_at(r.ball, {0.0, 0.0});
}

INSTANTIATE_TEST_SUITE_P(BothSides, Placement, testing::Values(Side{false}, Side{true}), side_name);

}  // namespace
}  // namespace mslsim::referee::test
