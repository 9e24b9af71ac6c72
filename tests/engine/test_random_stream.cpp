// The engine's random streams (engine/random_stream.h): normal draws with the moments of N(0, 1)
// and no correlation between consecutive draws.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/random_stream.h"

namespace mslsim::engine::testing {
namespace {

// The normal draws (the polar method, both of each pair): moments of N(0, 1) and no correlation
// between consecutive draws (the two of a pair, and a pair's second with the next's first),
// to within a few standard errors of 200,000 draws (standard errors: 1/sqrt(n) for the mean
// and the correlations, sqrt(2/n) for the variance, sqrt(24/n) for the kurtosis).
TEST(RandomStream, NormalsHaveTheStandardMomentsAndConsecutiveOnesAreIndependent) {
  RandomStream rng(2026);
  constexpr int n = 200000;
  double s1 = 0, s2 = 0, s4 = 0, lag_even = 0, lag_odd = 0, prev = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    s1 += x;
    s2 += x * x;
    s4 += x * x * x * x;
    if (i > 0) (i % 2 ? lag_odd : lag_even) += prev * x;  // odd i: within a pair
    prev = x;
  }
  const double se = 1.0 / std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(s1 / n, 0.0, 5 * se);
  EXPECT_NEAR(s2 / n, 1.0, 5 * std::sqrt(2.0) * se);
  EXPECT_NEAR(s4 / n, 3.0, 5 * std::sqrt(96.0) * se);  // var(x^4) = 105 - 9 = 96
  EXPECT_NEAR(lag_odd / (n / 2), 0.0, 5 * std::sqrt(2.0) * se);
  EXPECT_NEAR(lag_even / (n / 2), 0.0, 5 * std::sqrt(2.0) * se);
  // Within a pair the squares are independent too: E[x^2 y^2] = 1.
  RandomStream pairs(7);
  double s22 = 0;
  for (int i = 0; i < n / 2; ++i) {
    const double x = pairs.normal(), y = pairs.normal();
    s22 += x * x * y * y;
  }
  EXPECT_NEAR(s22 / (n / 2), 1.0, 5 * std::sqrt(8.0 * 2.0) * se);  // var(x^2 y^2) = 9 - 1 = 8
}

}  // namespace
}  // namespace mslsim::engine::testing
