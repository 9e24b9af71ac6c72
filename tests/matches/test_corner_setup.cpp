// The start of a corner episode (matches/corners/corner_setup.h): the situation's poses, the
// defence reduced to its keeper and corner.defenders field robots, and the referee's CORNER for
// home with the ball inside the corner arc (MSL rules: inset from both lines).
#include <gtest/gtest.h>

#include <cmath>

#include "matches/corners/corner_setup.h"
#include "matches/config/team_file.h"

namespace mslsim {
namespace {

MatchSpec spec(const Config& c) {
  return {c, 4, 0, load_team("thesis2013", c), load_team("thesis2013", c)};
}

TEST(CornerSetup, RobotsStandWhereTheSituationPutsThem) {
  const Config c = Config::defaults();
  for (int k = 0; k < 5; ++k) {
    const CornerSituation s = corner_situation(c, 4, k);
    MatchLoop loop(spec(c));
    set_up_corner(loop, s, agents::CornerStrategy::Auto, 4);
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      const auto& h = loop.world().robot(Team::Home, i + 1);
      const auto& a = loop.world().robot(Team::Away, i + 1);
      EXPECT_TRUE(h.active && a.active);
      EXPECT_NEAR(h.x, s.home_start[i].x, 1e-6);
      EXPECT_NEAR(h.y, s.home_start[i].y, 1e-6);
      EXPECT_NEAR(a.x, s.away_start[i].x, 1e-6);
      EXPECT_NEAR(a.y, s.away_start[i].y, 1e-6);
    }
  }
}

TEST(CornerSetup, TheDefenceKeepsItsKeeperAndTheFirstDefenders) {
  const Config c = Config::defaults();
  for (int defenders = 0; defenders <= 4; ++defenders) {
    MatchLoop loop(spec(c));
    set_up_corner(loop, corner_situation(c, 4, 0), agents::CornerStrategy::Push, defenders);
    int active = 0;
    for (int id = 1; id <= kRobotsPerTeam; ++id) {
      active += loop.world().robot(Team::Away, id).active;
      EXPECT_TRUE(loop.world().robot(Team::Home, id).active);
    }
    EXPECT_EQ(active, 1 + defenders);
    EXPECT_TRUE(loop.world().robot(Team::Away, 1).active) << "the keeper stays";
  }
}

TEST(CornerSetup, TheRefereeGivesHomeACornerAtTheSituationsSide) {
  const Config c = Config::defaults();
  const double inset = c.number("referee.corner_ball_inset");
  for (int k = 0; k < 6; ++k) {
    const CornerSituation s = corner_situation(c, 8, k);
    MatchLoop loop(spec(c));
    const Vec2 ball = set_up_corner(loop, s, agents::CornerStrategy::Handle, 4);
    const FieldGeometry& f = loop.world().field();
    EXPECT_NEAR(ball.x, s.corner_x_sign * (f.half_width() - inset), 1e-9);
    EXPECT_NEAR(ball.y, f.half_length() - inset, 1e-9);
    EXPECT_EQ(loop.referee().play_mode(), referee::PlayMode::SetPiece);
    bool corner = false;
    for (const auto& e : loop.referee_events())
      if (e.kind == referee::RefereeEventKind::Refbox &&
          e.command.kind == RefboxCommandKind::Corner) {
        corner = true;
        EXPECT_EQ(e.command.team, Team::Home);
      }
    EXPECT_TRUE(corner) << k;
    EXPECT_NEAR(loop.world().state().ball.x, ball.x, 1e-9);
    EXPECT_NEAR(loop.world().state().ball.y, ball.y, 1e-9);
  }
}

}  // namespace
}  // namespace mslsim
