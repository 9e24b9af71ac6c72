// The lob's flight: the textbook range and apex, and the bounces against a step-by-step
// simulation (a second method: gravity integrated in small steps, each bounce found by its
// floor crossing), over many random kicks.
#include <gtest/gtest.h>

#include <cmath>

#include "random.h"
#include "strategy/strategy.h"

namespace mslsim::strategy {
namespace {

struct Simulated {
  double catchable_from = 0.0;  // floor distance of the first bounce lower than the catch height
  double first_landing = 0.0;
  double height_at = 0.0;  // z at the probe distance, first flight
};

Simulated simulate(double v, double angle, double catch_height, double probe, const LobBelief& b) {
  const double dt = 2e-6;
  double x = 0.0, z = 0.0, vz = v * std::sin(angle);
  const double vh = v * std::cos(angle);
  Simulated out;
  bool catchable = false;
  for (int flight = 0; flight == 0 || !catchable; ++flight) {
    if (!catchable && vz * vz / (2.0 * b.gravity) < catch_height) {
      catchable = true;  // this flight and all after it stay lower than the catch height
      out.catchable_from = x;
    }
    // One flight: until the ball is back on the floor.
    bool probed = false;
    do {
      x += vh * dt;
      vz -= b.gravity * dt;
      z += vz * dt;
      if (flight == 0 && !probed && x >= probe) {
        out.height_at = std::max(0.0, z);
        probed = true;
      }
    } while (z > 0.0);
    if (flight == 0) out.first_landing = x;
    z = 0.0;
    vz = -vz * b.floor_restitution;
  }
  return out;
}

TEST(LobFlight, RangeAndApexAreTheTextbookOnes) {
  const LobBelief b;
  const LobFlight f = lob_flight(7.0, 0.8, 0.11, b);
  EXPECT_NEAR(f.first_landing, 49.0 * std::sin(1.6) / 9.81, 1e-12);
  EXPECT_NEAR(f.apex, 49.0 * std::pow(std::sin(0.8), 2) / (2 * 9.81), 1e-12);
  EXPECT_NEAR(f.horizontal_speed, 7.0 * std::cos(0.8), 1e-12);
  // vz = 5.02 m/s; launches 5.02, 3.26, 2.12, 1.38 (apex 0.097 < 0.11): three flights, whose
  // durations are t1 (1 + 0.65 + 0.65^2).
  const double t1 = 2 * 7.0 * std::sin(0.8) / 9.81;
  EXPECT_NEAR(f.catchable_time, t1 * (1 + 0.65 + 0.65 * 0.65), 1e-12);
  EXPECT_NEAR(f.catchable_from, f.horizontal_speed * f.catchable_time, 1e-12);
}

TEST(LobFlight, AgreesWithAStepByStepFlightForRandomKicks) {
  test::Rng rng(11);
  for (int k = 0; k < 60; ++k) {
    LobBelief b;
    b.floor_restitution = rng.uniform(0.4, 0.8);
    const double v = rng.uniform(3.0, 9.5), a = rng.uniform(0.3, 0.84), h = 0.11;
    const LobFlight f = lob_flight(v, a, h, b);
    const double probe = rng.uniform(0.05, 0.95) * f.first_landing;
    const Simulated sim = simulate(v, a, h, probe, b);
    // The steps' error grows with the distance flown (about 1e-5 relative).
    EXPECT_NEAR(f.first_landing, sim.first_landing, 1e-4 + 1e-5 * f.first_landing) << k;
    EXPECT_NEAR(f.catchable_from, sim.catchable_from, 1e-4 + 1e-5 * f.catchable_from) << k;
    EXPECT_NEAR(lob_height_at(v, a, probe, b), sim.height_at, 1e-4) << k;
  }
}

TEST(LobFlight, HeightIsZeroBeforeTheKickAndAfterTheLanding) {
  const LobBelief b;
  const LobFlight f = lob_flight(6.0, 0.8, 0.11, b);
  EXPECT_EQ(lob_height_at(6.0, 0.8, -0.5, b), 0.0);
  EXPECT_EQ(lob_height_at(6.0, 0.8, f.first_landing + 0.1, b), 0.0);
  EXPECT_NEAR(lob_height_at(6.0, 0.8, 0.5 * f.first_landing, b), f.apex, 1e-12);
}

TEST(LobFlight, TheSpeedForACatchIsTheFastestWithinTheDistance) {
  const LobBelief b;
  test::Rng rng(5);
  int found = 0;
  for (int k = 0; k < 200; ++k) {
    const double d = rng.uniform(2.0, 20.0), a = rng.uniform(0.4, 0.84);
    const auto v = lob_speed_for_catch(d, a, 0.11, 2.0, 9.5, b);
    if (!v) {
      EXPECT_GT(lob_flight(2.0, a, 0.11, b).catchable_from, d) << k;
      continue;
    }
    ++found;
    EXPECT_LE(lob_flight(*v, a, 0.11, b).catchable_from, d + 1e-9) << k;
    if (*v < 9.5) {
      EXPECT_GT(lob_flight(*v + 1e-6, a, 0.11, b).catchable_from, d) << k;
    }
  }
  EXPECT_GT(found, 150);
  EXPECT_FALSE(lob_speed_for_catch(1.0, 0.8, 0.11, 5.0, 9.5, b));
  EXPECT_EQ(lob_speed_for_catch(100.0, 0.8, 0.11, 2.0, 9.5, b), 9.5);
}

}  // namespace
}  // namespace mslsim::strategy
