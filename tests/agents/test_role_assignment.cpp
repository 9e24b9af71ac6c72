#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "agents/ball_filter.h"
#include "agents/role_assignment.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

// The default parameters with agents.roles.min_dwell = dwell (s); most cases judge the
// matching tick by tick, without a dwell.
RoleParams with_dwell(double dwell) {
  RoleParams p;
  p.min_dwell = dwell;
  return p;
}

RoleInputs situation(test::Noise& n) {
  RoleInputs in;
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    in.active[i] = true;
    in.pos[i] = V2(n.uniform(-6, 6), n.uniform(-10, 10));
  }
  in.pos[0] = V2(0, -10.5);
  in.spot[static_cast<int>(Role::AttackerAssist)] = V2(2, 7);
  in.spot[static_cast<int>(Role::DefenderMain)] = V2(0, -6);
  in.spot[static_cast<int>(Role::DefenderAssist)] = V2(-3, -3);
  in.spot[static_cast<int>(Role::DefenderAssist2)] = V2(3, -3);
  const V2 ball(n.uniform(-6, 6), n.uniform(-10, 10));
  for (int i = 0; i < kRobotsPerTeam; ++i) in.time_to_ball[i] = (in.pos[i] - ball).norm() / 5.0;
  return in;
}

int count(const RoleTable& t, Role r) {
  return static_cast<int>(std::count(t.begin(), t.end(), std::optional<Role>(r)));
}

}  // namespace

TEST(RoleAssignment, ExactlyOneGoalkeeperAndOneAttackerMain) {
  test::Noise n(21);
  RoleAssignment ra(with_dwell(0.0));
  for (int k = 0; k < 1000; ++k) {
    RoleInputs in = situation(n);
    // Some robots out of play now and then (a removed robot).
    for (int i = 0; i < kRobotsPerTeam; ++i) in.active[i] = n.uniform() > 0.15;
    const int active = static_cast<int>(std::count(in.active.begin(), in.active.end(), true));
    const RoleTable& t = ra.assign(in);
    if (active == 0) continue;
    // One keeper: the configured one, or a stand-in when three or more robots remain.
    EXPECT_EQ(count(t, Role::Goalkeeper), (in.active[0] || active >= 3) ? 1 : 0);
    EXPECT_EQ(count(t, Role::AttackerMain), (active >= 2 || !in.active[0]) ? 1 : 0);
    for (Role r :
         {Role::AttackerAssist, Role::DefenderMain, Role::DefenderAssist, Role::DefenderAssist2})
      EXPECT_LE(count(t, r), 1);
    for (int i = 0; i < kRobotsPerTeam; ++i) EXPECT_EQ(t[i].has_value(), in.active[i]);
    if (in.active[0]) {
      EXPECT_EQ(t[0], Role::Goalkeeper);  // the configured keeper
    }
  }
}

TEST(RoleAssignment, TheBallHolderIsAttackerMain) {
  test::Noise n(2);
  RoleAssignment ra(with_dwell(0.0));
  RoleInputs in = situation(n);
  in.ball_holder = 4;
  in.time_to_ball[4 - 1] = 9.0;  // even if another is nominally closer
  EXPECT_EQ(ra.assign(in)[3], Role::AttackerMain);
}

TEST(RoleAssignment, NoFlickerUnderSmallPerturbations) {
  test::Noise n(4);
  RoleAssignment ra(with_dwell(0.0));
  RoleInputs base = situation(n);
  // Two field players almost equally far from the ball, with the two defenders' spots equidistant.
  base.time_to_ball = {3.0, 1.00, 1.05, 2.0, 2.5};
  const RoleTable first = ra.assign(base);
  int changes = 0;
  RoleTable last = first;
  for (int k = 0; k < 1000; ++k) {
    RoleInputs in = base;
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      in.pos[i] += V2(n.normal(), n.normal()) * 0.05;  // 5 cm of localisation noise
      in.time_to_ball[i] += 0.05 * n.normal();
    }
    const RoleTable& t = ra.assign(in);
    if (t != last) ++changes;
    last = t;
  }
  EXPECT_EQ(changes, 0);
  EXPECT_EQ(last, first);
}

TEST(RoleAssignment, AClearlyFasterChallengerTakesOver) {
  test::Noise n(8);
  RoleAssignment ra(with_dwell(0.0));
  RoleInputs in = situation(n);
  in.time_to_ball = {3.0, 1.0, 2.0, 2.0, 2.0};
  EXPECT_EQ(ra.assign(in)[1], Role::AttackerMain);
  in.time_to_ball = {3.0, 1.0, 0.8, 2.0, 2.0};  // 0.2 s sooner: within the 0.3 s hysteresis
  EXPECT_EQ(ra.assign(in)[1], Role::AttackerMain);
  in.time_to_ball = {3.0, 1.0, 0.5, 2.0, 2.0};  // 0.5 s sooner: takes over
  EXPECT_EQ(ra.assign(in)[2], Role::AttackerMain);
  EXPECT_NE(ra.roles()[1], Role::AttackerMain);
}

// agents.roles.min_dwell: a role won by the time to the ball is kept that long even against a
// clearly faster challenger; the ball holder takes over at once.
TEST(RoleAssignment, ARoleWonIsKeptForTheDwellTime) {
  test::Noise n(8);
  RoleAssignment ra(with_dwell(0.5));
  RoleInputs in = situation(n);
  in.t = 10.0;
  in.time_to_ball = {3.0, 1.0, 2.0, 2.0, 2.0};
  EXPECT_EQ(ra.assign(in)[1], Role::AttackerMain);
  in.t = 10.2;
  in.time_to_ball = {3.0, 1.0, 0.2, 2.0, 2.0};  // 0.8 s sooner, but 2 won 0.2 s ago
  EXPECT_EQ(ra.assign(in)[1], Role::AttackerMain);
  in.t = 10.5;  // dwell over: the challenger takes over
  EXPECT_EQ(ra.assign(in)[2], Role::AttackerMain);
  EXPECT_NE(ra.roles()[1], Role::AttackerMain);
  in.t = 10.6;  // 0.1 s later robot 4 has the ball: at once
  in.ball_holder = 4;
  EXPECT_EQ(ra.assign(in)[3], Role::AttackerMain);
}

// The matching too: a robot that took a role keeps it for the dwell time even when another
// assignment becomes cheaper.
TEST(RoleAssignment, TheMatchingKeepsARoleForTheDwellTime) {
  test::Noise n(9);
  RoleAssignment ra(with_dwell(0.5));
  RoleInputs in = situation(n);
  in.time_to_ball = {3.0, 0.1, 2.0, 2.0, 2.0};
  in.t = 0.0;
  const RoleTable first = ra.assign(in);
  // Robots 3 and 4 trade places: the cheapest matching now trades their roles too.
  const std::optional<Role> r3 = first[2], r4 = first[3];
  ASSERT_TRUE(r3 && r4);
  RoleInputs swapped = in;
  swapped.pos[2] = in.spot[static_cast<int>(*r4)];
  swapped.pos[3] = in.spot[static_cast<int>(*r3)];
  swapped.t = 0.3;
  EXPECT_EQ(ra.assign(swapped), first);  // within the dwell
  swapped.t = 0.6;
  const RoleTable& later = ra.assign(swapped);
  EXPECT_EQ(later[2], r4);
  EXPECT_EQ(later[3], r3);
}

TEST(RoleAssignment, DefensiveSituationsUseDefenderAssist2) {
  test::Noise n(6);
  RoleAssignment ra(with_dwell(0.0));
  RoleInputs in = situation(n);
  in.defensive = true;
  const RoleTable& t = ra.assign(in);
  EXPECT_EQ(count(t, Role::DefenderAssist2), 1);
  EXPECT_EQ(count(t, Role::AttackerAssist), 0);
}

TEST(TimeToBall, StillBallIsDistanceOverSpeed) {
  EXPECT_NEAR(time_to_ball(V2(0, 0), 2.0, V2(4.5, 0), V2(0, 0), -0.6, 10.0, 0.5), 2.0, 1e-3);
  // A ball rolling straight at the robot at 2 m/s from 6.5 m: reach 0.5 -> gap 6 m closes at
  // 2 m/s (robot) + ball speed; solve 6 = 2t + 2t - 0.3t^2 -> t = (4 - sqrt(16 - 7.2)) / 0.6.
  const double expect = (4.0 - std::sqrt(16.0 - 7.2)) / 0.6;
  EXPECT_NEAR(time_to_ball(V2(0, 0), 2.0, V2(6.5, 0), V2(-2, 0), -0.6, 10.0, 0.5), expect, 1e-3);
}

namespace {

// The definition, stated directly: the first sign change of |roll_ball(t) - robot| - reach -
// speed t on a 32-step scan of the horizon, refined by bisection to 1e-4 s.
double time_to_ball_by_definition(const V2& robot, double speed, const V2& ball, const V2& vel,
                                  double bdf, double horizon, double reach) {
  auto gap = [&](double t) {
    return (roll_ball({ball, vel}, bdf, t).pos - robot).norm() - reach - speed * t;
  };
  if (gap(0.0) <= 0.0) return 0.0;
  double lo = 0.0;
  for (int i = 1; i <= 32; ++i) {
    double hi = horizon * i / 32;
    if (gap(hi) <= 0.0) {
      for (int k = 0; k < 30; ++k) {
        const double mid = 0.5 * (lo + hi);
        (gap(mid) <= 0.0 ? hi : lo) = mid;
        if (hi - lo < 1e-4) break;
      }
      return hi;
    }
    lo = hi;
  }
  return horizon;
}

}  // namespace

// The role assignment compares these times with a hysteresis, so the fast evaluation must give
// the very same double as the definition, not merely a close one.
TEST(TimeToBall, BitIdenticalToTheDefinitionOverRandomSituations) {
  test::Noise n(20261213);
  int met = 0, never = 0;
  for (int k = 0; k < 20000; ++k) {
    const V2 robot(n.uniform(-7, 7), n.uniform(-11, 11));
    const V2 ball(n.uniform(-7, 7), n.uniform(-11, 11));
    const double s = k % 7 == 0 ? 0.0 : n.uniform(0.0, 10.0);
    const double a = n.uniform(-3.14159, 3.14159);
    const V2 vel(s * std::cos(a), s * std::sin(a));
    const double bdf = n.uniform(-1.5, -0.05);
    const double speed = n.uniform(0.5, 3.0);
    const double horizon = n.uniform(1.0, 20.0);
    const double reach = n.uniform(0.2, 0.5);
    const double want = time_to_ball_by_definition(robot, speed, ball, vel, bdf, horizon, reach);
    const double got = time_to_ball(robot, speed, ball, vel, bdf, horizon, reach);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want))
        << "case " << k << ": " << got << " vs " << want;
    met += want < horizon ? 1 : 0;
    never += want == horizon ? 1 : 0;
  }
  EXPECT_GT(met, 1000);  // both branches exercised
  EXPECT_GT(never, 10);
}

// Right at the boundary the squared shortcut must defer to the exact expression: a robot
// exactly reach + speed t from a still ball meets it at t (not a step later or earlier).
TEST(TimeToBall, MeetingExactlyAtAScanPointIsFound) {
  // Still ball 2.5 m away, reach 0.5, speed 1: meets at t = 2 exactly, a scan point of horizon 32.
  EXPECT_EQ(time_to_ball(V2(0, 0), 1.0, V2(2.5, 0), V2(0, 0), -0.6, 32.0, 0.5), 2.0);
  EXPECT_EQ(time_to_ball(V2(0, 0), 1.0, V2(0.5, 0), V2(0, 0), -0.6, 32.0, 0.5), 0.0);
}

// The lazy inputs: whatever assign() does not need (RoleAssignment::needs) may be anything.
// Second method: the same assignment with those inputs scrambled gives the same roles.
TEST(RoleAssignment, InputsItSaysItDoesNotNeedDoNotChangeTheRoles) {
  test::Noise n(77);
  int skipped_time = 0, skipped_spot = 0;
  for (int k = 0; k < 1000; ++k) {
    RoleAssignment a(with_dwell(0.0)), b(with_dwell(0.0));
    // A history: both start from the same roles.
    RoleInputs warm = situation(n);
    a.assign(warm);
    b.assign(warm);
    RoleInputs in = situation(n);
    for (int i = 0; i < kRobotsPerTeam; ++i) in.active[i] = n.uniform() > 0.15;
    if (n.uniform() < 0.3)
      in.ball_holder = 1 + static_cast<int>(n.uniform() * kRobotsPerTeam) % kRobotsPerTeam;
    if (n.uniform() < 0.3)
      in.forced_attacker = 1 + static_cast<int>(n.uniform() * kRobotsPerTeam) % kRobotsPerTeam;
    in.defensive = n.uniform() < 0.5;
    in.freeze = n.uniform() < 0.3;
    const RoleAssignment::Needs needs = a.needs(in);
    RoleInputs scrambled = in;
    if (!needs.time_to_ball) {
      ++skipped_time;
      for (double& t : scrambled.time_to_ball) t = n.uniform(0, 20);
    }
    for (int r = 0; r < kRoleCount; ++r) {
      if (needs.spot[r]) continue;
      ++skipped_spot;
      scrambled.spot[r] = V2(n.uniform(-6, 6), n.uniform(-10, 10));
    }
    EXPECT_EQ(a.assign(in), b.assign(scrambled)) << "case " << k;
  }
  // The cases cover both answers.
  EXPECT_GT(skipped_time, 100);
  EXPECT_GT(skipped_spot, 1000);
}

// Hand-worked: five robots, keeper 1 in play, nobody forced: the first at the ball is needed;
// attacking order, three others to match: attacker assist, defender main, defender assist.
TEST(RoleAssignment, NeedsTheTimeToBallAndTheFirstThreeSpotsInNormalPlay) {
  RoleAssignment ra(with_dwell(0.0));
  RoleInputs in;
  for (int i = 0; i < kRobotsPerTeam; ++i) in.active[i] = true;
  RoleAssignment::Needs needs = ra.needs(in);
  EXPECT_TRUE(needs.time_to_ball);
  EXPECT_TRUE(needs.spot[static_cast<int>(Role::AttackerAssist)]);
  EXPECT_TRUE(needs.spot[static_cast<int>(Role::DefenderMain)]);
  EXPECT_TRUE(needs.spot[static_cast<int>(Role::DefenderAssist)]);
  EXPECT_FALSE(needs.spot[static_cast<int>(Role::DefenderAssist2)]);
  // Defending: the attacker assist is the fourth role, never handed out to three robots.
  in.defensive = true;
  needs = ra.needs(in);
  EXPECT_FALSE(needs.spot[static_cast<int>(Role::AttackerAssist)]);
  EXPECT_TRUE(needs.spot[static_cast<int>(Role::DefenderAssist2)]);
  // A ball holder is attacker main: no time to the ball.
  in.ball_holder = 3;
  EXPECT_FALSE(ra.needs(in).time_to_ball);
  // Frozen with the same robots in play as the roles held: nothing at all.
  ra.assign(in);
  in.freeze = true;
  in.ball_holder.reset();
  needs = ra.needs(in);
  EXPECT_FALSE(needs.time_to_ball);
  for (int r = 0; r < kRoleCount; ++r) EXPECT_FALSE(needs.spot[r]);
}
