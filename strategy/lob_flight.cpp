// A lobbed ball's flight and bounces, for the lob pass: where it lands, how high it flies over
// a robot, and from where a ball handler can take it.
#include <algorithm>
#include <cmath>

#include "strategy/strategy.h"

namespace mslsim::strategy {

LobFlight lob_flight(double speed, double angle, double catch_height, const LobBelief& belief) {
  LobFlight f;
  const double g = belief.gravity, e = belief.floor_restitution;
  const double vz = speed * std::sin(angle);
  f.horizontal_speed = speed * std::cos(angle);
  const double t1 = 2.0 * vz / g;  // the first flight's duration
  f.first_landing = f.horizontal_speed * t1;
  f.apex = vz * vz / (2.0 * g);
  // Bounce k leaves the floor at e^k vz and rises to (e^k vz)^2 / 2g; each flight lasts e^k t1.
  // The ball is catchable from the first bounce whose apex stays below catch_height.
  double launch = vz, time = 0.0;
  for (int k = 0; launch * launch / (2.0 * g) >= catch_height && k < 64; ++k) {
    time += t1 * std::pow(e, k);
    launch *= e;
    if (e <= 0.0) break;
  }
  f.catchable_time = time;
  f.catchable_from = f.horizontal_speed * time;
  return f;
}

double lob_height_at(double speed, double angle, double x, const LobBelief& belief) {
  const double vh = speed * std::cos(angle);
  if (vh <= 0.0 || x <= 0.0) return 0.0;
  const double t = x / vh;
  return std::max(0.0, speed * std::sin(angle) * t - 0.5 * belief.gravity * t * t);
}

std::optional<double> lob_speed_for_catch(double dist, double angle, double catch_height,
                                          double v_min, double v_max, const LobBelief& belief) {
  const auto reach = [&](double v) {
    return lob_flight(v, angle, catch_height, belief).catchable_from;
  };
  if (v_max < v_min || reach(v_min) > dist) return std::nullopt;
  if (reach(v_max) <= dist) return v_max;
  // catchable_from rises with the speed (the flights lengthen, and a faster lob needs more
  // bounces to come down): bisect for the last speed within dist.
  double lo = v_min, hi = v_max;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (reach(mid) <= dist ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace mslsim::strategy
