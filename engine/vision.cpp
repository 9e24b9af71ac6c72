#include "engine/vision.h"

#include <cmath>
#include <utility>
#include <vector>

namespace mslsim::engine {

double ball_sigma(const SensorParams& p, double d) {
  return p.ball_sigma_a * d * d + p.ball_sigma_b * d + p.ball_sigma_c;
}

Observation capture_observation(const WorldState& truth, std::size_t viewer, const SensorParams& p,
                                RandomStream& rng) {
  Observation o;
  capture_observation(truth, viewer, p, rng, o);
  return o;
}

void capture_observation(const WorldState& truth, std::size_t viewer, const SensorParams& p,
                         RandomStream& rng, Observation& o) {
  const RobotState& me = truth.robots[viewer];
  const bool noisy = p.noise > 0.0;
  auto draw = [&](double sigma) { return noisy ? p.noise * sigma * rng.normal() : 0.0; };

  std::vector<ObservedRobot> robots = std::move(o.robots);
  robots.clear();
  o = Observation{};
  o.robots = std::move(robots);
  o.robots.reserve(truth.robots.size() - 1);
  o.t_capture = truth.t;
  o.team = me.team;
  o.id = me.id;
  o.self = {me.x + draw(p.self_sigma), me.y + draw(p.self_sigma),
            me.theta + draw(p.self_theta_sigma)};
  o.self_velocity = {me.vx, me.vy};
  o.self_omega = me.omega;
  o.has_ball = me.has_ball;

  const BallState& b = truth.ball;
  const double dx = b.x - me.x, dy = b.y - me.y;
  const double d = std::sqrt(dx * dx + dy * dy);
  if (d <= p.range) {
    const double sigma = ball_sigma(p, d);
    o.ball_seen = true;
    o.ball = {b.x + draw(sigma), b.y + draw(sigma)};
    o.ball_z = b.z > 0.0 ? std::max(0.0, b.z + draw(sigma)) : 0.0;
  }
  for (std::size_t i = 0; i < truth.robots.size(); ++i) {
    const RobotState& r = truth.robots[i];
    if (i == viewer || !r.active) continue;
    const double rx = r.x - me.x, ry = r.y - me.y;
    if (rx * rx + ry * ry > p.range * p.range) continue;
    ObservedRobot seen;
    seen.team = r.team;
    seen.id = r.id;
    seen.x = r.x + draw(p.robot_sigma);
    seen.y = r.y + draw(p.robot_sigma);
    seen.theta = r.team == me.team ? r.theta : 0.0;  // opponents' heading is not observed
    o.robots.push_back(seen);
  }
}

}  // namespace mslsim::engine
