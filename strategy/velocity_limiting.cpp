// Velocity limiting (4.16) with the target projected behind the POI (§4.4).
#include <cmath>
#include <limits>

#include "strategy/strategy.h"

namespace mslsim::strategy {

VelocityLimit velocity_limiting(const Vec2& robot, const Vec2& poi, double t_ball_to_poi,
                                double projection) {
  VelocityLimit out;
  const Vec2 d = poi - robot;
  const double dist = d.norm();
  if (!(dist > 0.0)) {
    out.target = poi;
    return out;
  }
  const Vec2 u = d / dist;
  out.speed = t_ball_to_poi > 0.0 ? dist / t_ball_to_poi
                                  : std::numeric_limits<double>::infinity();  // (4.16)
  out.velocity = std::isfinite(out.speed) ? Vec2(u * out.speed) : Vec2(u * 0.0);
  out.target = poi + u * projection;
  return out;
}

}  // namespace mslsim::strategy
