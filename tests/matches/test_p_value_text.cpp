// How p-values print (matches/p_value_text.h): four decimals, and "< 0.0001" below 0.0001 so
// that a tiny p never reads 0.0000 (the report page prints the same, tools/web/common.js).
#include <cmath>

#include <gtest/gtest.h>

#include "matches/p_value_text.h"
#include "matches/statistics.h"

namespace mslsim {
namespace {

TEST(PValueText, FourDecimalsAndAFloor) {
  EXPECT_EQ(p_value_text(1.0), "1.0000");
  EXPECT_EQ(p_value_text(0.8388), "0.8388");
  EXPECT_EQ(p_value_text(0.0001), "0.0001");
  EXPECT_EQ(p_value_text(0.00009999), "< 0.0001");
  EXPECT_EQ(p_value_text(2.2e-5), "< 0.0001");
  EXPECT_EQ(p_value_text(0.0), "< 0.0001");
  EXPECT_EQ(p_value_phrase(0.05), "= 0.0500");
  EXPECT_EQ(p_value_phrase(1e-9), "< 0.0001");
}

// A lopsided paired table (0 against 20 discordant pairs): p = 2 * 0.5^20 = 1.9e-6, which four
// decimals alone would print as 0.0000.
TEST(PValueText, ATinyMcNemarPNeverReadsZero) {
  const double p = mcnemar_exact_p(0, 20);
  EXPECT_NEAR(p, 2.0 * std::pow(0.5, 20), 1e-12);
  EXPECT_EQ(p_value_text(p), "< 0.0001");
}

}  // namespace
}  // namespace mslsim
