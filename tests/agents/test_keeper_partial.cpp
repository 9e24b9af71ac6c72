// The push ranking's keeper partial (agents/keeper_partial.h, docs/design.md §4): the keeper's
// overlap on the pushed ball's path against keepers placed by hand, (3.2) of it, its place in the
// push ranking's sum, and seeded random cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "agents/keeper_partial.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

// A push from (0, 8) straight at the goal line y = 11 at 5 m/s, a keeper of the default reach
// and reaction. The ball's path is sampled every 3 / 32 m: y = 10.625 is a sample (i = 28), so a
// keeper there is measured at its distance from the path exactly.
KeeperAimInput input() {
  KeeperAimInput in;
  in.poi = V2(0.0, 8.0);
  in.ball_speed = 5.0;
  in.t_to_push = 0.4;
  in.keeper = V2(0.0, 10.625);
  in.reach = 0.41;
  in.reaction = 0.2;
  in.keeper_vmax = 5.0;
  in.keeper_amax = 2.5;
  in.goal_line_y = 11.0;
  in.goal_half_width = 1.2;
  return in;
}
const V2 kAim(0.0, 11.0);
const strategy::PartialRankingParams kRank{0.3, 1.0};

}  // namespace

TEST(KeeperPartial, AStandingKeeperOnThePathOverlapsByItsReach) {
  KeeperAimInput in = input();
  in.keeper_amax = 0.0;  // geometry alone: the ball passes through the keeper's centre
  const KeeperPartial k = keeper_partial(in, kAim, kRank);
  EXPECT_NEAR(k.overlap, 0.41, 1e-12);
  EXPECT_NEAR(k.rank, 0.3 * (1.0 - 0.41 / 1.0), 1e-12);  // (3.2)
}

TEST(KeeperPartial, AKeeperOnThePathAddsWhatItRunsBeforeTheBallArrives) {
  const KeeperAimInput in = input();
  // The ball reaches the keeper's point after 2.625 m / 5 m/s = 0.525 s; after 0.2 s of reaction
  // the keeper runs 0.5 * 2.5 * 0.325^2 m (bang-bang, below vmax): that is its worst point.
  const double run = 0.5 * 2.5 * 0.325 * 0.325;
  const KeeperPartial k = keeper_partial(in, kAim, kRank);
  EXPECT_NEAR(k.overlap, 0.41 + run, 1e-12);
  EXPECT_NEAR(k.rank, 0.3 * (1.0 - (0.41 + run)), 1e-12);
}

TEST(KeeperPartial, AFarKeeperCannotReachThePathAndRanksLambdaMax) {
  KeeperAimInput in = input();
  in.poi = V2(1.0, 8.0);
  in.keeper = V2(-1.2, 10.625);  // 2.2 m beside the path x = 1; it runs at most 0.2 m in 0.4 s
  const KeeperPartial k = keeper_partial(in, V2(1.0, 11.0), kRank);
  EXPECT_LT(k.overlap, -(2.2 - 0.41 - 0.2) + 1e-9);
  EXPECT_DOUBLE_EQ(k.rank, 0.3);
}

TEST(KeeperPartial, ABallFasterThanTheKeeperPassesWhereASlowOneIsCaught) {
  KeeperAimInput in = input();
  in.keeper = V2(0.8, 10.625);  // 0.8 m beside the path
  // At 5 m/s: at the keeper's point 0.8 - 0.41 - 0.132 > 0, and on to the line the ball gains.
  const KeeperPartial fast = keeper_partial(in, kAim, kRank);
  EXPECT_LT(fast.overlap, 0.0);
  EXPECT_DOUBLE_EQ(fast.rank, 0.3);
  // At 1 m/s the keeper has 2.4 s after its reaction, 7.1 m of running, at the same point.
  in.ball_speed = 1.0;
  const KeeperPartial slow = keeper_partial(in, kAim, kRank);
  EXPECT_GT(slow.overlap, 1.0);
  EXPECT_DOUBLE_EQ(slow.rank, 0.0);
}

TEST(KeeperPartial, TheZeroPointAndHalfWay) {
  KeeperAimInput in = input();
  in.keeper_amax = 0.0;
  in.keeper = V2(0.21, 10.625);  // 0.21 m beside the path: overlap 0.41 - 0.21 = 0.2 m
  EXPECT_NEAR(keeper_partial(in, kAim, {0.3, 0.4}).rank, 0.15, 1e-12);  // half of zero_at
  EXPECT_NEAR(keeper_partial(in, kAim, {0.3, 0.2}).rank, 0.0, 1e-12);   // at zero_at
  EXPECT_DOUBLE_EQ(keeper_partial(in, kAim, {0.3, 0.1}).rank, 0.0);     // beyond it
}

TEST(KeeperPartial, AStoppedBallIsCaught) {
  KeeperAimInput in = input();
  in.ball_speed = 0.0;
  EXPECT_EQ(keeper_partial(in, kAim, kRank).overlap, std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(keeper_partial(in, kAim, kRank).rank, 0.0);
}

TEST(KeeperPartial, ThePushRankingAddsItOnlyWhenItsMaximumIsAboveZero) {
  strategy::PushSituation s;
  s.shooter = V2(5.5, 8.5);
  s.ball = V2(5.3, 8.4);
  s.pusher.pos = V2(0.0, 6.0);
  s.target = V2(0.0, 9.0);
  s.poi = V2(0.0, 7.0);
  s.goal_line_y = 9.0;
  strategy::PushRankingParams off;  // the thesis' maxima 0.4 + 0.3 + 0.3, the keeper's 0
  const strategy::PushRanking thesis = strategy::push_ranking(s, off);
  ASSERT_EQ(thesis.failed, strategy::PushHardCondition::None);
  s.keeper_overlap = 0.5;
  EXPECT_EQ(strategy::push_ranking(s, off).value, thesis.value);  // bit for bit
  EXPECT_EQ(strategy::push_ranking(s, off).keeper_rank, 0.0);
  strategy::PushRankingParams on = off;
  on.keeper = {0.2, 1.0};
  const strategy::PushRanking r = strategy::push_ranking(s, on);
  EXPECT_NEAR(r.keeper_rank, 0.1, 1e-12);  // 0.2 (1 - 0.5 / 1)
  EXPECT_NEAR(r.value, thesis.value + 0.1, 1e-12);
  s.keeper_overlap = -std::numeric_limits<double>::infinity();  // no keeper seen
  EXPECT_DOUBLE_EQ(strategy::push_ranking(s, on).keeper_rank, 0.2);
}

// Random pushes, keepers and parameters: the rank stays in [0, lambda_max], falls as the keeper
// comes nearer the path (moved across it, away from the path), is 0 at zero_at, and is lambda_max
// for a keeper farther from the whole path than its reach and all it can run in the ball's flight.
TEST(KeeperPartial, RandomCasesAreMonotoneAndBounded) {
  test::Noise rng(20260);
  for (int c = 0; c < 500; ++c) {
    KeeperAimInput in;
    in.poi = V2(rng.uniform(-3.0, 3.0), rng.uniform(5.0, 10.0));
    const V2 aim(rng.uniform(-1.0, 1.0), 11.0);
    in.ball_speed = rng.uniform(0.5, 10.0);
    in.t_to_push = rng.uniform(0.0, 1.0);
    in.reach = rng.uniform(0.2, 0.6);
    in.reaction = rng.uniform(0.0, 0.5);
    in.keeper_vmax = rng.uniform(1.0, 5.0);
    in.keeper_amax = rng.uniform(0.5, 5.0);
    in.goal_line_y = 11.0;
    in.goal_half_width = 100.0;  // no clamp to the goal mouth: the keeper moves freely
    const strategy::PartialRankingParams p{rng.uniform(0.05, 0.5), rng.uniform(0.1, 3.0)};
    const V2 d = (aim - in.poi).normalized();
    const V2 across(-d.y(), d.x());
    const V2 foot = in.poi + (aim - in.poi) * rng.uniform(0.0, 1.0);
    double last_rank = -1.0;
    for (double off = 0.0; off < 6.0; off += 0.25) {
      in.keeper = foot + across * off;
      const KeeperPartial k = keeper_partial(in, aim, p);
      ASSERT_GE(k.rank, 0.0);
      ASSERT_LE(k.rank, p.lambda_max);
      ASSERT_GE(k.rank, last_rank - 1e-12) << "case " << c << " offset " << off;
      last_rank = k.rank;
      if (k.overlap > 0.0) {
        EXPECT_NEAR(keeper_partial(in, aim, {p.lambda_max, k.overlap}).rank, 0.0, 1e-12);
      }
    }
    // Farther from every point of the path than reach + the run over the whole flight.
    const double flight = (aim - in.poi).norm() / in.ball_speed;
    const double most =
        in.reach + reach_from_rest(flight - in.reaction, in.keeper_vmax, in.keeper_amax);
    in.keeper = foot + across * (most + 0.01);  // standing (keeper_vel 0): its distance stays
    EXPECT_DOUBLE_EQ(keeper_partial(in, aim, p).rank, p.lambda_max) << "case " << c;
  }
}
