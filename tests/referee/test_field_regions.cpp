// Field regions against the rulebook dimensions (docs/design.md §3b): 22 x 14 m, penalty area
// 2.25 x 6.9 m, goal area 0.75 x 3.9 m, penalty mark 3.6 m; the lines belong to their areas.
#include <cmath>

#include "tests/referee/referee_test_util.h"

namespace mslsim::referee::test {
namespace {

class FieldRegions : public testing::TestWithParam<Side> {};

TEST_P(FieldRegions, PenaltyAreaEdgesBelongToTheArea) {
  const Side s = GetParam();
  const auto& f = kFieldMsl2024;
  const Team home = s.t(Team::Home);                               // defends y = -11 (as built)
  EXPECT_TRUE(in_penalty_area(f, home, s.p(0.0, -11.0)));          // on the goal line
  EXPECT_TRUE(in_penalty_area(f, home, s.p(3.45, -8.75)));         // the far corner of the area
  EXPECT_FALSE(in_penalty_area(f, home, s.p(3.46, -9.0)));         // beside it
  EXPECT_FALSE(in_penalty_area(f, home, s.p(0.0, -8.74)));         // in front of it
  EXPECT_FALSE(in_penalty_area(f, home, s.p(0.0, -11.01)));        // behind the goal line
  EXPECT_FALSE(in_penalty_area(f, other(home), s.p(0.0, -10.0)));  // not the other team's area
  EXPECT_TRUE(in_penalty_area(f, other(home), s.p(-1.0, 10.0)));
}

TEST_P(FieldRegions, GoalAreaEdges) {
  const Side s = GetParam();
  const auto& f = kFieldMsl2024;
  const Team home = s.t(Team::Home);
  EXPECT_TRUE(in_goal_area(f, home, s.p(1.95, -10.25)));
  EXPECT_FALSE(in_goal_area(f, home, s.p(1.96, -10.5)));
  EXPECT_FALSE(in_goal_area(f, home, s.p(0.0, -10.24)));
  EXPECT_TRUE(in_goal_area(f, other(home), s.p(0.0, 10.5)));
}

TEST_P(FieldRegions, OwnHalfAndSpots) {
  const Side s = GetParam();
  const auto& f = kFieldMsl2024;
  const Team home = s.t(Team::Home);
  EXPECT_TRUE(in_own_half(home, s.p(4.0, -0.1)));
  EXPECT_TRUE(in_own_half(home, s.p(4.0, 0.0)));  // the centre line belongs to both halves
  EXPECT_FALSE(in_own_half(home, s.p(4.0, 0.1)));
  const Vec2 mark = penalty_mark(f, home);
  const Vec2 want_mark = s.p(0.0, -11.0 + 3.6);
  EXPECT_NEAR(mark.x, want_mark.x, 1e-12);
  EXPECT_NEAR(mark.y, want_mark.y, 1e-12);
  // The restart spot on the side of the point, on the penalty-mark line, outside the area.
  const Vec2 spot = nearest_restart_spot(f, 3.5, home, s.p(2.0, -10.0));
  const Vec2 want_spot = s.p(3.5, -7.4);
  EXPECT_NEAR(spot.x, want_spot.x, 1e-12);
  EXPECT_NEAR(spot.y, want_spot.y, 1e-12);
  EXPECT_FALSE(in_penalty_area(f, home, spot));
}

TEST_P(FieldRegions, CornerSpotIsInsideTheNearestCornerArc) {
  const Side s = GetParam();
  for (const auto* f : {&kFieldMsl2024, &kFieldMsl2016}) {
    const Team home = s.t(Team::Home);
    const Vec2 spot = corner_spot(*f, 0.25, home, s.p(-1.0, -f->half_length()));
    const Vec2 corner = s.p(-f->half_width(), -f->half_length());
    EXPECT_LE(std::hypot(spot.x - corner.x, spot.y - corner.y), f->corner_arc_radius);
    EXPECT_TRUE(in_field(*f, spot));
  }
}

INSTANTIATE_TEST_SUITE_P(BothSides, FieldRegions, testing::Values(Side{false}, Side{true}),
                         side_name);

TEST(FieldRegions, Msl2016Dimensions) {
  const auto& f = kFieldMsl2016;  // 18 x 12 m, penalty area 2.25 x 6.5, mark 3.0 m
  EXPECT_TRUE(in_penalty_area(f, Team::Home, {3.25, -6.75}));
  EXPECT_FALSE(in_penalty_area(f, Team::Home, {3.26, -7.0}));
  EXPECT_NEAR(penalty_mark(f, Team::Away).y, 6.0, 1e-12);
}

}  // namespace
}  // namespace mslsim::referee::test
