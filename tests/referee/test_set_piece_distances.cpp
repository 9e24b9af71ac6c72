// Set-piece distances (docs/design.md §3b): opponents 3 m (one defender excepted in its own penalty
// area, not at kick-off or goal kick), the taker's team-mates 2 m, everyone 1 m at a dropped
// ball; kick-off: own half and opponents outside the centre circle; penalty: all but the taker
// and the defending goalkeeper in its goal area keep 3 m.
#include <algorithm>

#include "tests/referee/referee_test_util.h"

namespace mslsim::referee::test {
namespace {

class Distances : public testing::TestWithParam<Side> {
 protected:
  const FieldGeometry& f = kFieldMsl2024;
  RefereeParams p = rule_params();
  Side s = GetParam();
  std::vector<engine::RobotState> rs = spread_robots(s);
  engine::RobotState& home(int id) { return find(rs, s.t(Team::Home), id); }
  engine::RobotState& away(int id) { return find(rs, s.t(Team::Away), id); }
  void put(engine::RobotState& r, double x, double y) {
    const Vec2 q = s.p(x, y);
    r.x = q.x;
    r.y = q.y;
  }
  std::vector<RobotRef> check(RefboxCommandKind k, std::optional<Team> taking, Vec2 ball) {
    return too_close_robots(f, p, k, taking, ball, rs);
  }
  bool has(const std::vector<RobotRef>& v, Team t, int id) {
    return std::find(v.begin(), v.end(), RobotRef{t, id}) != v.end();
  }
};

TEST_P(Distances, FreeKickOpponentsThreeMetresTeamMatesTwoTakerExempt) {
  const Vec2 ball = s.p(1.0, 2.0);
  put(home(4), 1.3, 2.0);   // the taker, 0.3 m away
  put(home(5), 1.0, 3.9);   // team-mate at 1.9 m
  put(away(2), 1.0, 4.95);  // opponent at 2.95 m
  put(away(3), 4.05, 2.0);  // opponent at 3.05 m
  auto v = check(RefboxCommandKind::Freekick, s.t(Team::Home), ball);
  EXPECT_EQ(v.size(), 2u);
  EXPECT_TRUE(has(v, s.t(Team::Home), 5));
  EXPECT_TRUE(has(v, s.t(Team::Away), 2));
  EXPECT_EQ(set_piece_taker(rs, s.t(Team::Home), ball), (RobotRef{s.t(Team::Home), 4}));
  put(home(5), 1.0, 4.05);
  put(away(2), 1.0, 5.05);
  EXPECT_TRUE(check(RefboxCommandKind::Freekick, s.t(Team::Home), ball).empty());
}

TEST_P(Distances, OneDefenderMayStayInItsPenaltyArea) {
  // A free kick for home just outside the away penalty area.
  const Vec2 ball = s.p(0.0, 8.0);
  put(home(4), 0.0, 7.6);
  put(away(1), 0.0, 10.5);  // keeper inside the area, 2.5 m from the ball
  put(away(2), 1.0, 9.5);   // field robot inside the area, 1.8 m
  auto v = check(RefboxCommandKind::Freekick, s.t(Team::Home), ball);
  ASSERT_EQ(v.size(), 1u);  // the keeper is the excepted one
  EXPECT_TRUE(has(v, s.t(Team::Away), 2));
  put(away(1), 6.0, 5.0);  // keeper away: now robot 2 is the one excepted
  EXPECT_TRUE(check(RefboxCommandKind::Freekick, s.t(Team::Home), ball).empty());
  put(away(3), -2.0, 7.5);  // outside the area and too close: no exception
  v = check(RefboxCommandKind::Freekick, s.t(Team::Home), ball);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(has(v, s.t(Team::Away), 3));
}

TEST_P(Distances, GoalKickHasNoException) {
  // A goal kick for home at its own restart spot; an away robot in ITS own area is far away,
  // and an away robot within 3 m is flagged even though it stands in home's penalty area.
  const Vec2 ball = s.p(3.5, -7.4);
  put(home(2), 3.5, -7.8);
  put(away(4), 2.0, -9.0);  // 2.19 m, inside home's penalty area
  auto v = check(RefboxCommandKind::Goalkick, s.t(Team::Home), ball);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(has(v, s.t(Team::Away), 4));
}

TEST_P(Distances, KickoffOwnHalfAndCentreCircle) {
  const Vec2 ball{0.0, 0.0};
  put(home(3), 0.0, -0.4);  // the taker
  put(away(3), 0.0, 2.1);   // outside the 2 m circle though within 3 m: fine at kick-off
  EXPECT_TRUE(check(RefboxCommandKind::Kickoff, s.t(Team::Home), ball).empty());
  put(away(3), 0.0, 1.9);  // inside the circle
  put(home(4), 3.0, 0.2);  // in the opponent half
  auto v = check(RefboxCommandKind::Kickoff, s.t(Team::Home), ball);
  EXPECT_EQ(v.size(), 2u);
  EXPECT_TRUE(has(v, s.t(Team::Away), 3));
  EXPECT_TRUE(has(v, s.t(Team::Home), 4));
  put(away(3), 0.0, 2.1);
  put(home(4), 3.0, -0.2);
  put(home(3), 0.0, 0.4);  // even the taker must be in its own half
  v = check(RefboxCommandKind::Kickoff, s.t(Team::Home), ball);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(has(v, s.t(Team::Home), 3));
}

TEST_P(Distances, DroppedBallEveryoneOneMetre) {
  const Vec2 ball = s.p(-2.0, 1.0);
  put(home(2), -2.0, 0.05);  // 0.95 m
  put(away(2), -2.0, 2.05);  // 1.05 m
  auto v = check(RefboxCommandKind::DropBall, std::nullopt, ball);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(has(v, s.t(Team::Home), 2));
  put(away(2), -2.0, 1.9);  // 0.9 m
  v = check(RefboxCommandKind::DropBall, std::nullopt, ball);
  EXPECT_EQ(v.size(), 2u);
}

TEST_P(Distances, PenaltyKeeperInItsGoalAreaAndTheTakerExempt) {
  const Vec2 ball = s.p(0.0, 7.4);  // home's penalty at the away goal
  put(home(4), 0.0, 7.0);           // taker
  put(away(3), 0.0, 4.0);           // 3.4 m
  put(away(1), 0.0, 10.8);          // keeper in its goal area, 3.4 m — fine anyway
  put(home(5), 2.0, 6.0);           // team-mate at 2.44 m: too close at a penalty
  auto v = check(RefboxCommandKind::Penalty, s.t(Team::Home), ball);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(has(v, s.t(Team::Home), 5));
  put(home(5), 4.0, 5.0);
  put(away(1), 0.0, 9.5);  // keeper out of its goal area, 2.1 m: too close
  v = check(RefboxCommandKind::Penalty, s.t(Team::Home), ball);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(has(v, s.t(Team::Away), 1));
  put(away(1), 0.5, 10.3);  // back in its goal area (2.94 m): exempt
  EXPECT_TRUE(check(RefboxCommandKind::Penalty, s.t(Team::Home), ball).empty());
}

TEST_P(Distances, InactiveRobotsAreIgnored) {
  const Vec2 ball = s.p(1.0, 2.0);
  put(away(2), 1.0, 2.5);
  away(2).active = false;
  EXPECT_TRUE(check(RefboxCommandKind::Freekick, s.t(Team::Home), ball).empty());
}

INSTANTIATE_TEST_SUITE_P(BothSides, Distances, testing::Values(Side{false}, Side{true}), side_name);

}  // namespace
}  // namespace mslsim::referee::test
