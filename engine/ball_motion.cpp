#include "engine/ball_motion.h"

#include <algorithm>
#include <cmath>

#include "engine/vec2_math.h"

namespace mslsim::engine {

namespace {

// Slip below this is rolling (m/s): far below anything the float Box2D body resolves.
constexpr double kRollingSlip = 1e-9;

// Constant deceleration of magnitude a along the motion, stopping at zero (3.4)-(3.6).
Vec2 decelerate(Vec2 v, double a, double dt) {
  const double speed = norm(v);
  if (speed <= a * dt) return {};
  return ((speed - a * dt) / speed) * v;
}

}  // namespace

bool is_sliding(const PlanarBall& ball) { return norm(ball.v - ball.roll) > kRollingSlip; }

void floor_step(PlanarBall& ball, const BallParams& params, double dt) {
  const double bdf = -params.bdf;  // magnitude, the thesis' BDF < 0
  if (params.model == BallModel::SlipThenRoll) {
    const Vec2 slip = ball.v - ball.roll;
    const double s = norm(slip);
    if (s > kRollingSlip) {
      const double rho = params.slide_to_roll_ratio;
      const double a = params.slip_deceleration;
      // Friction acts on v at a and on the spin at a rho / (1 - rho), so the slip closes at
      // a / (1 - rho); the phase ends after s (1 - rho) / a with |v| = rho s for a ball
      // kicked without spin (v0 - a t = a rho / (1 - rho) t).
      const double t_end = s * (1.0 - rho) / a;
      const double t = std::min(dt, t_end);
      const Vec2 dir = (1.0 / s) * slip;
      ball.v = ball.v - (a * t) * dir;
      ball.roll = ball.roll + (a * rho / (1.0 - rho) * t) * dir;
      if (t_end > dt) return;
      ball.roll = ball.v;  // rolling from here: the rest of the step at the BDF
      ball.v = decelerate(ball.v, bdf, dt - t);
      ball.roll = ball.v;
      return;
    }
  }
  ball.v = decelerate(ball.v, bdf, dt);
  ball.roll = ball.v;
}

void flight_step(VerticalBall& ball, const BallParams& params, double dt) {
  if (!airborne(ball)) {
    ball = {};
    return;
  }
  const double g = params.gravity;
  double remaining = dt;
  while (remaining > 0.0) {
    // Exact ballistic motion; time until the bottom touches the floor.
    const double t_hit =
        (ball.vz + std::sqrt(ball.vz * ball.vz + 2.0 * g * std::max(ball.z, 0.0))) / g;
    if (t_hit > remaining) {
      ball.z += ball.vz * remaining - 0.5 * g * remaining * remaining;
      ball.vz -= g * remaining;
      return;
    }
    const double v_hit = ball.vz - g * t_hit;  // < 0
    remaining -= t_hit;
    ball.z = 0.0;
    ball.vz = -params.floor_restitution * v_hit;
    // A bounce that would not stay up for one step (apex g dt^2 / 8) has ended the flight.
    if (ball.vz < 0.5 * g * dt) {
      ball = {};
      return;
    }
  }
}

}  // namespace mslsim::engine
