// The truth heading is std::remainder(angle, 2 pi) of Box2D's unbounded body angle; the fast
// path must return the very same double (the state hash and every log depend on it).
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "engine/vec2_math.h"

namespace mslsim::engine {
namespace {

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

TEST(HeadingWrap, BitIdenticalToRemainderOverRandomAngles) {
  std::mt19937_64 rng(6);
  constexpr double kPi = std::numbers::pi;
  for (int k = 0; k < 200000; ++k) {
    // Raw 64-bit draws (std distributions are not portable): angles up to +-8 pi.
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    const double a = (2.0 * u - 1.0) * 8.0 * kPi;
    ASSERT_EQ(bits(remainder_two_pi(a)), bits(std::remainder(a, 2.0 * kPi))) << a;
    // A float body angle widened to double, as the engine reads it.
    const double f = static_cast<double>(static_cast<float>(a));
    ASSERT_EQ(bits(remainder_two_pi(f)), bits(std::remainder(f, 2.0 * kPi))) << f;
  }
}

TEST(HeadingWrap, EdgesOfTheFastPaths) {
  constexpr double kPi = std::numbers::pi;
  for (double a : {0.0, -0.0, kPi, -kPi, 2.0 * kPi, -2.0 * kPi, 2.5 * kPi, -2.5 * kPi, 3.0 * kPi,
                   -3.0 * kPi, 1e6, -1e6, std::nextafter(kPi, 10.0), std::nextafter(-kPi, -10.0),
                   std::nextafter(2.5 * kPi, 0.0), std::nextafter(-2.5 * kPi, 0.0)}) {
    EXPECT_EQ(bits(remainder_two_pi(a)), bits(std::remainder(a, 2.0 * kPi))) << a;
  }
  // The heading of a robot that turned one and a half times, by hand: 3 pi -> +-pi.
  EXPECT_NEAR(std::abs(remainder_two_pi(3.0 * kPi)), kPi, 1e-12);
  EXPECT_NEAR(remainder_two_pi(2.0 * kPi + 0.25), 0.25, 1e-12);
}

}  // namespace
}  // namespace mslsim::engine
