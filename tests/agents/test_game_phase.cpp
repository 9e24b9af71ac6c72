// The game phase (agents/game_phase.h) against the RefBox sequence of docs/design.md §3b: STOP, a
// set-piece command with its placed ball, positioning, START, the ball in play after 0.5 m
// (or, for the defenders, after 7 s).
#include <gtest/gtest.h>

#include <cmath>

#include "agents/game_phase.h"
#include "team_fixture.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

RefboxCommand command(RefboxCommandKind kind, double t, std::optional<Team> team = std::nullopt,
                      Vec2 ball = {0.0, 0.0}) {
  RefboxCommand c;
  c.kind = kind;
  c.t = t;
  c.team = team;
  c.ball = ball;
  return c;
}

}  // namespace

TEST(GamePhase, TheRefboxSequenceOfASetPiece) {
  const TeamFrame home(Team::Home);
  GamePhase g;
  PhaseStep st = apply_refbox(g, command(RefboxCommandKind::Stop, 1.0), Team::Home, home);
  EXPECT_EQ(st.next.phase, Phase::Stopped);
  EXPECT_EQ(st.change, PhaseChange::Stopped);
  st = apply_refbox(st.next, command(RefboxCommandKind::Corner, 2.0, Team::Home, {6.75, 10.75}),
                    Team::Home, home);
  EXPECT_EQ(st.next.phase, Phase::Positioning);
  EXPECT_EQ(st.change, PhaseChange::SetPieceGiven);
  EXPECT_TRUE(st.next.set_piece.ours);
  EXPECT_TRUE(st.next.our_corner());
  EXPECT_EQ(st.next.set_piece.ball, V2(6.75, 10.75));
  EXPECT_EQ(st.next.live_ball, V2(6.75, 10.75));
  st = apply_refbox(st.next, command(RefboxCommandKind::Start, 5.0), Team::Home, home);
  EXPECT_EQ(st.next.phase, Phase::Restart);
  EXPECT_EQ(st.change, PhaseChange::Started);
  EXPECT_DOUBLE_EQ(st.next.t_start, 5.0);
  EXPECT_TRUE(st.next.set_play());
  // START without a set piece before it resumes play; half time halts.
  EXPECT_EQ(
      apply_refbox(GamePhase{}, command(RefboxCommandKind::Start, 6.0), Team::Home, home).change,
      PhaseChange::Resumed);
  const PhaseStep halted =
      apply_refbox(st.next, command(RefboxCommandKind::HalfTime, 7.0), Team::Home, home);
  EXPECT_EQ(halted.next.phase, Phase::Halted);
  EXPECT_TRUE(halted.next.stopped());
}

// The away team sees the same corner in its own frame (docs/design.md §2: turned by pi) and as
// theirs.
TEST(GamePhase, TheAwayTeamSeesTheSetPieceInItsFrame) {
  const PhaseStep st =
      apply_refbox(GamePhase{}, command(RefboxCommandKind::Corner, 2.0, Team::Home, {6.75, 10.75}),
                   Team::Away, TeamFrame(Team::Away));
  EXPECT_FALSE(st.next.set_piece.ours);
  EXPECT_FALSE(st.next.our_corner());
  EXPECT_EQ(st.next.set_piece.ball, V2(-6.75, -10.75));
}

// A dropped ball is in play at START (no restart phase).
TEST(GamePhase, ADroppedBallIsInPlayAtStart) {
  const TeamFrame home(Team::Home);
  PhaseStep st =
      apply_refbox(GamePhase{}, command(RefboxCommandKind::DropBall, 1.0, std::nullopt, {1, 2}),
                   Team::Home, home);
  st = apply_refbox(st.next, command(RefboxCommandKind::Start, 2.0), Team::Home, home);
  EXPECT_EQ(st.next.phase, Phase::Play);
  EXPECT_EQ(st.change, PhaseChange::Started);
}

// In play once the ball moved 0.5 m (docs/design.md §3b), believed beyond two of the estimate's
// sigmas; seeded random displacements and noises.
TEST(GamePhase, InPlayOnceTheBallMovedHalfAMetreBeyondItsNoise) {
  test::Noise n(5);
  GamePhase g;
  g.phase = Phase::Restart;
  g.set_piece.ours = true;
  g.set_piece.ball = V2(6.5, 10.5);
  for (int k = 0; k < 1000; ++k) {
    BallBelief b;
    b.valid = b.own = true;
    b.sigma = n.uniform(0.0, 0.2);
    const double d = n.uniform(0.0, 1.2);
    const double a = n.uniform(-3.14, 3.14);
    b.pos = g.set_piece.ball + d * V2(std::cos(a), std::sin(a));
    const double edge = 0.5 + 2.0 * b.sigma;
    if (std::abs(d - edge) < 1e-9) continue;  // rounding decides on the edge
    EXPECT_EQ(watch_restart(g, &b, 1.0, SetPlayParams{}).in_play, d > edge)
        << d << " sigma " << b.sigma;
  }
  EXPECT_FALSE(watch_restart(g, nullptr, 1.0, SetPlayParams{}).in_play);  // nobody sees the ball
}

// Not kicked within 7 s of START, the defenders may approach (docs/design.md §3b): the ball is in
// play for the passive team, never by the clock for the taking team; the passive team keeps its
// distance from the ball where it is while nudged less than 0.5 m.
TEST(GamePhase, TheKickLimitAndTheNudgedBall) {
  GamePhase g;
  g.phase = Phase::Restart;
  g.t_start = 10.0;
  g.set_piece.ball = V2(6.5, 10.5);
  BallBelief b;
  b.valid = b.own = true;
  b.pos = g.set_piece.ball + V2(-0.3, 0.0);
  g.set_piece.ours = false;
  EXPECT_FALSE(watch_restart(g, &b, 16.9, SetPlayParams{}).in_play);
  EXPECT_TRUE(watch_restart(g, &b, 17.0, SetPlayParams{}).in_play);
  EXPECT_EQ(watch_restart(g, &b, 12.0, SetPlayParams{}).live_ball, b.pos);
  g.set_piece.ours = true;
  EXPECT_FALSE(watch_restart(g, &b, 30.0, SetPlayParams{}).in_play);
  EXPECT_EQ(watch_restart(g, &b, 12.0, SetPlayParams{}).live_ball, g.set_piece.ball);
}

// The team's most certain own view: the smallest sigma among its robots in play that see the
// ball themselves.
TEST(GamePhase, TheMostCertainOwnViewOfTheBall) {
  test::TeamFixture t;
  t.ball(V2(1, 1));
  for (int i = 0; i < kRobotsPerTeam; ++i) t.scenes[i].ball.sigma = 0.1 * (5 - i);
  EXPECT_EQ(most_certain_own_ball(t.scenes, t.active), &t.scenes[4].ball);
  t.active[4] = false;
  t.scenes[3].ball.own = false;
  EXPECT_EQ(most_certain_own_ball(t.scenes, t.active), &t.scenes[2].ball);
  for (Scene& s : t.scenes) s.ball.valid = false;
  EXPECT_EQ(most_certain_own_ball(t.scenes, t.active), nullptr);
}
