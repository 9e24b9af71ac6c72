// Wilson intervals and the exact McNemar test against hand-worked values and brute force.
#include <cmath>
#include <numbers>

#include <random>

#include <gtest/gtest.h>

#include "matches/statistics.h"

namespace mslsim {
namespace {

TEST(Wilson, HandWorkedEightOfTen) {
  // p = 0.8, n = 10, z = 1.96: centre (0.8 + 0.19208) / 1.38415 = 0.71679,
  // half = 1.96 / 1.38415 * sqrt(0.016 + 0.0096040) = 0.22659 -> [0.4902, 0.9433].
  const Interval ci = wilson_interval(8, 10);
  EXPECT_NEAR(ci.lo, 0.4902, 1e-4);
  EXPECT_NEAR(ci.hi, 0.9433, 1e-4);
}

TEST(Wilson, EdgesStayInsideTheUnitInterval) {
  const Interval none = wilson_interval(0, 20);
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.1611, 1e-4);  // z^2 / (n + z^2) = 3.8415 / 23.8415
  const Interval all = wilson_interval(20, 20);
  EXPECT_NEAR(all.lo, 1.0 - 0.1611, 1e-4);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  const Interval empty = wilson_interval(0, 0);
  EXPECT_DOUBLE_EQ(empty.lo, 0.0);
  EXPECT_DOUBLE_EQ(empty.hi, 1.0);
}

TEST(Wilson, ContainsTheEstimateAndNarrowsWithN) {
  for (int n = 1; n <= 400; n += 7) {
    for (int k = 0; k <= n; k += std::max(1, n / 9)) {
      const Interval ci = wilson_interval(k, n);
      const double p = static_cast<double>(k) / n;
      EXPECT_LE(ci.lo, p + 1e-12);
      EXPECT_GE(ci.hi, p - 1e-12);
      const Interval wider = wilson_interval(k, n);
      const Interval narrower = wilson_interval(4 * k, 4 * n);
      EXPECT_LT(narrower.hi - narrower.lo, wider.hi - wider.lo + 1e-12);
    }
  }
}

TEST(McNemar, HandWorkedOneAgainstNine) {
  // n = 10, k = 1: 2 (C(10,0) + C(10,1)) / 2^10 = 22 / 1024.
  EXPECT_NEAR(mcnemar_exact_p(1, 9), 22.0 / 1024.0, 1e-12);
  EXPECT_NEAR(mcnemar_exact_p(9, 1), 22.0 / 1024.0, 1e-12);
}

TEST(McNemar, BalancedAndEmptyGiveOne) {
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(5, 5), 1.0);
  EXPECT_NEAR(mcnemar_exact_p(0, 1), 1.0, 1e-12);  // 2 * 1/2
}

TEST(McNemar, AgreesWithDirectBinomialSums) {
  for (int b = 0; b <= 30; ++b) {
    for (int c = 0; c <= 30; ++c) {
      const int n = b + c, k = std::min(b, c);
      double tail = 0.0, binom = 1.0;  // C(n, 0)
      for (int i = 0; i <= k; ++i) {
        tail += binom;
        binom = binom * (n - i) / (i + 1);
      }
      const double expected = n == 0 ? 1.0 : std::min(1.0, 2.0 * tail / std::pow(2.0, n));
      EXPECT_NEAR(mcnemar_exact_p(b, c), expected, 1e-10 * std::max(1.0, expected))
          << b << "," << c;
    }
  }
}

TEST(McNemar, LargeCountsDoNotUnderflow) {
  const double p = mcnemar_exact_p(4000, 5000);
  EXPECT_GT(p, 0.0);
  EXPECT_LT(p, 1e-20);
  EXPECT_NEAR(mcnemar_exact_p(10000, 10000), 1.0, 1e-12);
}

// Newcombe's interval: its defining property, coverage. Paired outcomes drawn from known joint
// probabilities: the 95% interval holds the true difference in about 95% of the samples.
TEST(PairedDifference, CoversTheTrueDifferenceAtItsLevel) {
  std::mt19937_64 rng(20261218);
  struct Case {
    double both, a_only, b_only;
    int n;
  };
  for (const Case c :
       {Case{0.10, 0.08, 0.03, 300}, Case{0.05, 0.10, 0.10, 500}, Case{0.30, 0.02, 0.06, 200}}) {
    const double truth = c.a_only - c.b_only;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int covered = 0;
    const int samples = 2000;
    for (int s = 0; s < samples; ++s) {
      std::int64_t cells[4] = {0, 0, 0, 0};
      for (int i = 0; i < c.n; ++i) {
        const double x = u(rng);
        ++cells[x < c.both                         ? 0
                : x < c.both + c.a_only            ? 1
                : x < c.both + c.a_only + c.b_only ? 2
                                                   : 3];
      }
      const Interval ci = paired_difference_interval(cells[0], cells[1], cells[2], cells[3]);
      covered += ci.lo <= truth && truth <= ci.hi;
    }
    const double coverage = static_cast<double>(covered) / samples;
    EXPECT_GT(coverage, 0.925) << truth;
    EXPECT_LT(coverage, 0.975) << truth;
  }
}

// Swapping the two plays negates the difference: the interval is mirrored.
TEST(PairedDifference, SwappingThePlaysMirrorsTheInterval) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> cell(0, 60);
  for (int k = 0; k < 1000; ++k) {
    const int both = cell(rng), a = cell(rng), b = cell(rng), neither = cell(rng);
    const Interval ab = paired_difference_interval(both, a, b, neither);
    const Interval ba = paired_difference_interval(both, b, a, neither);
    EXPECT_NEAR(ab.lo, -ba.hi, 1e-12);
    EXPECT_NEAR(ab.hi, -ba.lo, 1e-12);
    const double d = (static_cast<double>(a) - b) / (both + a + b + neither + 1e-300);
    if (both + a + b + neither > 0) {
      EXPECT_LE(ab.lo, d + 1e-12);
      EXPECT_GE(ab.hi, d - 1e-12);
    }
  }
}

// No discordant pair: the difference is 0 and the interval straddles it; an empty table says
// nothing.
TEST(PairedDifference, EdgeCases) {
  const Interval none = paired_difference_interval(10, 0, 0, 30);
  EXPECT_LT(none.lo, 0.0);
  EXPECT_GT(none.hi, 0.0);
  const Interval empty = paired_difference_interval(0, 0, 0, 0);
  EXPECT_EQ(empty.lo, -1.0);
  EXPECT_EQ(empty.hi, 1.0);
  // a always, b never, n = 50: both Wilson intervals have the half-width e = 1 - 50 / (50 + z^2)
  // on their open side and no correlation (a margin is empty), so the lower limit is
  // 1 - sqrt(2) e = 0.899099 (z = 1.959964).
  const Interval all = paired_difference_interval(0, 50, 0, 0);
  const double z2 = 1.959963984540054 * 1.959963984540054, e = 1.0 - 50.0 / (50.0 + z2);
  EXPECT_NEAR(all.lo, 1.0 - std::sqrt(2.0) * e, 1e-12);
  EXPECT_NEAR(all.lo, 0.899099, 1e-6);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
}

TEST(Summaries, MeanAndMedian) {
  EXPECT_DOUBLE_EQ(mean({}), 0.0);
  EXPECT_DOUBLE_EQ(mean({1, 2, 6}), 3.0);
  EXPECT_DOUBLE_EQ(median({5, 1, 3}), 3.0);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
}

TEST(StudentT, QuantilesAreTheTabulatedOnes) {
  // t_{0.975, df} from the standard tables (to 9 digits); df = 1 is tan(0.475 pi) exactly.
  EXPECT_NEAR(student_t_975(1), std::tan(0.475 * std::numbers::pi), 1e-9);
  EXPECT_NEAR(student_t_975(2), 4.302652730, 1e-8);
  EXPECT_NEAR(student_t_975(5), 2.570581836, 1e-8);
  EXPECT_NEAR(student_t_975(10), 2.228138852, 1e-8);
  EXPECT_NEAR(student_t_975(30), 2.042272456, 1e-8);
  EXPECT_NEAR(student_t_975(1e7), 1.959963985, 1e-6);  // the normal quantile in the limit
  // df = 2 in closed form: F(t) = 1/2 + t / (2 sqrt(2 + t^2)) = 0.975 gives t = sqrt(2 q^2 / (1 -
  // q^2)), q = 0.95.
  EXPECT_NEAR(student_t_975(2), std::sqrt(2.0 * 0.95 * 0.95 / (1.0 - 0.95 * 0.95)), 1e-10);
}

TEST(StudentT, MeanIntervalHandWorked) {
  // 1, 2, 3, 6: mean 3, s^2 = (4 + 1 + 0 + 9) / 3 = 14 / 3, se = sqrt(14 / 12), t(3) = 3.182446305.
  const MeanInterval m = mean_t_interval({1, 2, 3, 6});
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  ASSERT_TRUE(m.ci);
  EXPECT_NEAR(m.ci->lo, 3.0 - 3.182446305 * std::sqrt(14.0 / 12.0), 1e-8);
  EXPECT_NEAR(m.ci->hi, 3.0 + 3.182446305 * std::sqrt(14.0 / 12.0), 1e-8);
  EXPECT_FALSE(mean_t_interval({4}).ci);
  EXPECT_FALSE(mean_t_interval({}).ci);
}

}  // namespace
}  // namespace mslsim
