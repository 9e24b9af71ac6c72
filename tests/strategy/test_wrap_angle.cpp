// wrap_angle to (-pi, pi]: its fast paths must return exactly what the plain definition
// (std::remainder by 2 pi, -pi mapped to pi) returns, since rankings compare its results.
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "strategy/strategy.h"

namespace mslsim::strategy {
namespace {

double by_definition(double a) {
  double w = std::remainder(a, 2.0 * std::numbers::pi);
  if (w <= -std::numbers::pi) w += 2.0 * std::numbers::pi;
  return w;
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

TEST(WrapAngle, BitIdenticalToTheDefinitionOverRandomAngles) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 200000; ++k) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // portable uniform [0, 1)
    const double a = (2.0 * u - 1.0) * 8.0 * std::numbers::pi;
    ASSERT_EQ(bits(wrap_angle(a)), bits(by_definition(a))) << a;
  }
}

TEST(WrapAngle, EdgesAndHandWorkedValues) {
  constexpr double kPi = std::numbers::pi;
  for (double a : {0.0, kPi, -kPi, 2.0 * kPi, -2.0 * kPi, 2.5 * kPi, -2.5 * kPi, 3.0 * kPi,
                   -3.0 * kPi, std::nextafter(kPi, 10.0), std::nextafter(-kPi, -10.0), 1e5})
    EXPECT_EQ(bits(wrap_angle(a)), bits(by_definition(a))) << a;
  EXPECT_EQ(wrap_angle(-kPi), kPi);  // the interval is (-pi, pi]
  EXPECT_NEAR(wrap_angle(1.5 * kPi), -0.5 * kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-1.5 * kPi), 0.5 * kPi, 1e-12);
}

}  // namespace
}  // namespace mslsim::strategy
