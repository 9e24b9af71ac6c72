// Goal validity (docs/design.md §3b): indirect restarts need a second robot of the team (or an
// opponent's touch), the shooter must be in the opponent half, own goals count, no goal over
// the crossbar; an invalid goal restarts with a goal kick (a corner when a team's own restart
// went straight into its own goal).
#include <vector>

#include "tests/referee/referee_test_util.h"

namespace mslsim::referee::test {
namespace {

class GoalValidity : public testing::TestWithParam<Side> {
 protected:
  const FieldGeometry& f = kFieldMsl2024;
  RefereeParams p = rule_params();
  Side s = GetParam();
  // The ball enters the away goal (as built) a little right of centre.
  Vec2 away_goal() const { return s.p(0.4, 11.05); }

  GoalDecision judge(std::optional<RobotRef> last, Vec2 shooter_at, std::optional<Team> restart,
                     std::vector<RobotRef> touchers, double z = 0.0) const {
    GoalContext ctx;
    ctx.last_touch = last;
    ctx.last_touch_robot_position = shooter_at;
    ctx.restart_team = restart;
    ctx.touchers = touchers;
    return judge_goal(f, p, kBallRadius, away_goal(), z, ctx);
  }
  RobotRef home(int id) const { return {s.t(Team::Home), id}; }
  RobotRef away(int id) const { return {s.t(Team::Away), id}; }
};

TEST_P(GoalValidity, AGoalAfterAPassIsValidAndTheConcedingTeamKicksOff) {
  const auto d = judge(home(3), s.p(1.0, 6.0), s.t(Team::Home), {home(2), home(3)});
  EXPECT_TRUE(d.valid);
  EXPECT_EQ(d.credited, s.t(Team::Home));
  EXPECT_EQ(d.scorer, home(3));
  EXPECT_EQ(d.restart.kind, RefboxCommandKind::Kickoff);
  EXPECT_EQ(d.restart.team, s.t(Team::Away));
}

TEST_P(GoalValidity, TheTakerAloneScoringFromItsRestartIsIndirect) {
  const auto d = judge(home(2), s.p(1.0, 6.0), s.t(Team::Home), {home(2)});
  EXPECT_FALSE(d.valid);
  EXPECT_EQ(d.reason, GoalInvalidReason::Indirect);
  EXPECT_EQ(d.restart.kind, RefboxCommandKind::Goalkick);
  EXPECT_EQ(d.restart.team, s.t(Team::Away));
  EXPECT_NEAR(d.restart.ball.y, s.p(0.0, 7.4).y, 1e-9);
}

TEST_P(GoalValidity, AnOpponentsTouchLiftsTheIndirectRule) {
  const auto d = judge(home(2), s.p(1.0, 6.0), s.t(Team::Home), {home(2), away(1)});
  EXPECT_TRUE(d.valid);
}

TEST_P(GoalValidity, TheOpponentsRestartDoesNotRestrictTheOtherTeam) {
  const auto d = judge(home(4), s.p(1.0, 8.0), s.t(Team::Away), {away(3), home(4)});
  EXPECT_TRUE(d.valid);
}

TEST_P(GoalValidity, AShotFromTheOwnHalfIsNoGoal) {
  const auto d = judge(home(3), s.p(1.0, -0.5), s.t(Team::Home), {home(2), home(3)});
  EXPECT_FALSE(d.valid);
  EXPECT_EQ(d.reason, GoalInvalidReason::ShooterOwnHalf);
  EXPECT_EQ(d.restart.kind, RefboxCommandKind::Goalkick);
  EXPECT_EQ(d.restart.team, s.t(Team::Away));
  // From the centre line itself it counts (the line belongs to both halves).
  EXPECT_TRUE(judge(home(3), s.p(1.0, 0.0), s.t(Team::Home), {home(2), home(3)}).valid);
}

TEST_P(GoalValidity, AnOwnGoalCountsForTheAttackers) {
  // The away keeper deflects a home shot into its own goal; its position does not matter.
  const auto d = judge(away(1), s.p(0.0, 10.5), s.t(Team::Home), {home(2), home(3), away(1)});
  EXPECT_TRUE(d.valid);
  EXPECT_EQ(d.credited, s.t(Team::Home));
  EXPECT_EQ(d.scorer, away(1));
  EXPECT_EQ(d.restart.kind, RefboxCommandKind::Kickoff);
  EXPECT_EQ(d.restart.team, s.t(Team::Away));
}

TEST_P(GoalValidity, AnOwnRestartStraightIntoTheOwnGoalIsACorner) {
  const auto d = judge(away(2), s.p(0.0, 9.0), s.t(Team::Away), {away(2)});
  EXPECT_FALSE(d.valid);
  EXPECT_EQ(d.reason, GoalInvalidReason::Indirect);
  EXPECT_EQ(d.restart.kind, RefboxCommandKind::Corner);
  EXPECT_EQ(d.restart.team, s.t(Team::Home));
}

TEST_P(GoalValidity, OverTheCrossbarIsNoGoal) {
  // Crossbar underside at 1.0 m; the ball (0.22 m) must pass wholly under it.
  const auto over = judge(home(3), s.p(1.0, 6.0), s.t(Team::Home), {home(2), home(3)}, 0.80);
  EXPECT_FALSE(over.valid);
  EXPECT_EQ(over.reason, GoalInvalidReason::OverCrossbar);
  EXPECT_EQ(over.restart.kind, RefboxCommandKind::Goalkick);
  const auto under = judge(home(3), s.p(1.0, 6.0), s.t(Team::Home), {home(2), home(3)}, 0.77);
  EXPECT_TRUE(under.valid);
}

TEST_P(GoalValidity, ABallNobodyTouchedSinceTheRestartIsNoGoal) {
  const auto d = judge(std::nullopt, {}, s.t(Team::Home), {});
  EXPECT_FALSE(d.valid);
  EXPECT_EQ(d.reason, GoalInvalidReason::Indirect);
}

INSTANTIATE_TEST_SUITE_P(BothSides, GoalValidity, testing::Values(Side{false}, Side{true}),
                         side_name);

}  // namespace
}  // namespace mslsim::referee::test
