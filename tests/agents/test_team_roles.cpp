// What the team's role assignment is given (agents/team_roles.h) against the rules it keeps:
// an own set play's taker and a plan's passer, then its receiver, must be attacker main; a robot
// that has just kicked, or the taker under its retouch lock, does not hold the ball; an opponents'
// set piece makes the team defend at once, and the switch back waits agents.roles.min_dwell; the
// role spots and times to the ball are worked by hand.
#include <gtest/gtest.h>

#include <array>

#include "agents/team_roles.h"
#include "team_fixture.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

constexpr double kNever = -1e9;  // s: a kick long ago

struct Inputs {
  test::TeamFixture t;
  RoleAssignment roles{t.p.roles};
  TeamPlan plan;
  std::array<double, kRobotsPerTeam> kicked_at{kNever, kNever, kNever, kNever, kNever};
  CornerReceiverState receiver;
  int taker = 0;
  int locked = 0;
  int coordinator = 2;

  Inputs() {
    // Keeper 1 on its line; 2 to 5 in a row across the own half, facing the opponent goal.
    for (int id = 2; id <= kRobotsPerTeam; ++id) t.place(id, V2(2.0 * (id - 3.5), -3.0), kHalfPi);
    t.ball(V2(0.0, 0.0));
  }
  TeamRoleInputs at(double now, DefensiveSwitch defensive = {}) {
    const RoleContext c{now,      t.scene(coordinator), taker, locked, plan, kicked_at, receiver,
                        defensive};
    return team_role_inputs(t.view, c, roles);
  }
  static constexpr double kHalfPi = 1.5707963267948966;
};

void own_set_piece(test::TeamFixture& t, RefboxCommandKind kind, const V2& ball) {
  t.game.phase = Phase::Positioning;
  t.game.set_piece.kind = kind;
  t.game.set_piece.ours = true;
  t.game.set_piece.ball = ball;
  t.ball(ball);
}

}  // namespace

// Every robot in play at its own pose; a robot out of play is not (and stands nowhere).
TEST(TeamRoles, PositionsAreTheRobotsOwn) {
  Inputs s;
  s.t.active[4] = false;
  const RoleInputs in = s.at(1.0).in;
  EXPECT_EQ(in.t, 1.0);
  for (int id = 1; id <= 4; ++id) {
    EXPECT_TRUE(in.active[id - 1]) << id;
    EXPECT_EQ(in.pos[id - 1], s.t.scene(id).self.pos) << id;
  }
  EXPECT_FALSE(in.active[4]);
  EXPECT_EQ(in.pos[4], V2::Zero());
}

// An own set play's taker must be attacker main, and the roles are frozen while the robots
// position (the referee waits for them); a free play freezes nothing and forces no one.
TEST(TeamRoles, AnOwnSetPlaysTakerIsForcedAndTheRolesFreeze) {
  Inputs s;
  const RoleInputs free_play = s.at(1.0).in;
  EXPECT_FALSE(free_play.forced_attacker.has_value());
  EXPECT_FALSE(free_play.freeze);
  own_set_piece(s.t, RefboxCommandKind::Freekick, V2(1.0, 2.0));
  s.taker = 4;
  const RoleInputs set_play = s.at(1.0).in;
  ASSERT_TRUE(set_play.forced_attacker.has_value());
  EXPECT_EQ(*set_play.forced_attacker, 4);
  EXPECT_TRUE(set_play.freeze);
}

// A plan's passer stays attacker main until it has passed; then its receiver is.
TEST(TeamRoles, APlansPasserThenItsReceiverIsAttackerMain) {
  Inputs s;
  s.plan = receive_plan(2, 3, V2(1.0, 6.0));
  RoleInputs in = s.at(1.0).in;
  ASSERT_TRUE(in.forced_attacker.has_value());
  EXPECT_EQ(*in.forced_attacker, 2);
  s.plan.shot = true;
  in = s.at(1.5).in;
  ASSERT_TRUE(in.forced_attacker.has_value());
  EXPECT_EQ(*in.forced_attacker, 3);
}

// The robot with the ball in its handler holds it, except for agents.kick.confirm_time after its
// kick (the ball still seems to be in its mouth for a few frames), and never the locked taker.
TEST(TeamRoles, NoHolderJustAfterAKickNorUnderTheRetouchLock) {
  Inputs s;
  s.t.place(2, V2(0.0, -0.37), Inputs::kHalfPi, true);
  RoleInputs in = s.at(5.0).in;
  ASSERT_TRUE(in.ball_holder.has_value());
  EXPECT_EQ(*in.ball_holder, 2);
  const double confirm = s.t.p.kick.confirm_time;
  s.kicked_at[1] = 5.0 - 0.5 * confirm;
  EXPECT_FALSE(s.at(5.0).in.ball_holder.has_value());
  s.kicked_at[1] = 5.0 - confirm;
  EXPECT_TRUE(s.at(5.0).in.ball_holder.has_value());
  s.kicked_at[1] = kNever;
  s.locked = 2;
  EXPECT_FALSE(s.at(5.0).in.ball_holder.has_value());
}

// An opponents' set piece makes the team defend at once (whatever the dwell); back in play with
// the ball in the opponents' half, the switch holds agents.roles.min_dwell before it turns off.
TEST(TeamRoles, TheDefensiveSwitchTurnsOnAtOnceAndOffAfterTheDwell) {
  Inputs s;
  s.t.game.phase = Phase::Positioning;
  s.t.game.set_piece.kind = RefboxCommandKind::Freekick;
  s.t.game.set_piece.ours = false;
  s.t.game.set_piece.ball = V2(0.0, -2.0);
  const TeamRoleInputs on = s.at(10.0, {false, 9.99});
  EXPECT_TRUE(on.defensive.on);
  EXPECT_EQ(on.defensive.since, 10.0);
  EXPECT_TRUE(on.in.defensive);

  s.t.game.phase = Phase::Play;
  s.t.ball(V2(0.0, 5.0));
  const double dwell = s.t.p.roles.min_dwell;
  const TeamRoleInputs held = s.at(10.0 + 0.5 * dwell, on.defensive);
  EXPECT_TRUE(held.defensive.on);
  EXPECT_EQ(held.defensive.since, 10.0);
  const TeamRoleInputs off = s.at(10.0 + dwell, on.defensive);
  EXPECT_FALSE(off.defensive.on);
  EXPECT_EQ(off.defensive.since, 10.0 + dwell);
  EXPECT_FALSE(off.in.defensive);
}

// The keeper's spot is the own goal centre, the attacker main's the ball; at an own corner
// before START the attacker assist's is the receiver's chosen spot, or without one the corner
// spot: agents.set_play.corner_receiver_x (1 m) to the ball's side, corner_receiver_dist (3 m)
// before the goal line of the 22 m field: (1, 8).
TEST(TeamRoles, RoleSpotsAreTheGoalTheBallAndTheCornerSpot) {
  Inputs s;
  const RoleInputs in = s.at(1.0).in;
  EXPECT_EQ(in.spot[static_cast<int>(Role::Goalkeeper)], V2(0.0, -11.0));
  EXPECT_EQ(in.spot[static_cast<int>(Role::AttackerMain)], V2(0.0, 0.0));

  own_set_piece(s.t, RefboxCommandKind::Corner, V2(6.75, 10.75));
  s.taker = 5;
  const RoleInputs corner = s.at(1.0).in;
  EXPECT_EQ(corner.spot[static_cast<int>(Role::AttackerAssist)], V2(1.0, 8.0));
  own_set_piece(s.t, RefboxCommandKind::Corner, V2(-6.75, 10.75));
  EXPECT_EQ(s.at(1.0).in.spot[static_cast<int>(Role::AttackerAssist)], V2(-1.0, 8.0));
  s.receiver.spot = V2(2.5, 7.0);
  s.receiver.spot_set = true;
  EXPECT_EQ(s.at(1.0).in.spot[static_cast<int>(Role::AttackerAssist)], V2(2.5, 7.0));
}

// With nobody on the ball the first at it becomes attacker main: the time to a ball at rest is
// the distance to where the mouth touches it (front face 0.258 m + ball radius 0.11 m) at the
// top speed, 5 m/s; the locked taker is given the horizon (two field lengths at top speed).
TEST(TeamRoles, TimesToABallAtRest) {
  Inputs s;
  const RoleInputs in = s.at(1.0).in;
  ASSERT_FALSE(in.ball_holder.has_value());
  for (int id = 2; id <= kRobotsPerTeam; ++id) {
    const double d = s.t.scene(id).self.pos.norm();
    EXPECT_NEAR(in.time_to_ball[id - 1], (d - 0.368) / 5.0, 2e-4) << id;
  }
  s.locked = 3;
  EXPECT_DOUBLE_EQ(s.at(1.0).in.time_to_ball[2], 2.0 * 22.0 / 5.0);
}
