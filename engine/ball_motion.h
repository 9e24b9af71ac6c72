// The ball's own motion between contacts (internal): rolling with the thesis' constant
// deceleration (3.4)-(3.6), the slip-then-roll model of its reference [7], and lob flight.
#pragma once

#include "engine/engine.h"

namespace mslsim::engine {

// Horizontal motion on the floor. `roll` is the velocity the ball's spin alone would give it
// (omega x r at the contact): rolling without slipping means v == roll.
struct PlanarBall {
  Vec2 v;
  Vec2 roll;
};

// Advance the floor motion by dt. BDF model: |v| falls by |bdf| dt (3.6) and roll follows v.
// Slip-then-roll: while v != roll, friction slows the slip at slip_deceleration on v and spins
// the ball up so that the slip phase ends with |v| = ratio x the slip at its start (a solid
// sphere ends at 5/7, a hollow one at 3/5); then BDF rolling.
void floor_step(PlanarBall& ball, const BallParams& params, double dt);

bool is_sliding(const PlanarBall& ball);

// Vertical flight with gravity and floor bounces of restitution floor_restitution. z is the
// height of the ball's bottom. A bounce too weak to rise for a step ends the flight.
struct VerticalBall {
  double z = 0.0;
  double vz = 0.0;
};
void flight_step(VerticalBall& ball, const BallParams& params, double dt);

inline bool airborne(const VerticalBall& b) { return b.z > 0.0 || b.vz > 0.0; }

}  // namespace mslsim::engine
