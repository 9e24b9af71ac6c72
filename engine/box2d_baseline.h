// The benchmark's floor (docs/design.md §6): bare Box2D stepping the same bodies as a World (field
// barrier, four posts and the nets, ten robots, the ball) with no engine logic: each step only
// sets the robots' velocities and steps. Box2D stays hidden behind this class.
#pragma once

#include <memory>

#include "engine/engine.h"

namespace mslsim::engine {

class Box2dBaseline {
 public:
  explicit Box2dBaseline(const EngineParams& params);
  ~Box2dBaseline();
  Box2dBaseline(const Box2dBaseline&) = delete;
  Box2dBaseline& operator=(const Box2dBaseline&) = delete;

  // Robot i (0..9) gets velocity (vx, vy) and rotation omega, then one Box2D step of dt.
  void set_robot_velocity(int i, double vx, double vy, double omega);
  void step();
  // Sum of positions: keeps the work observable to the optimiser.
  double checksum() const;
  // Box2D's own profile of the last step (ms), timed inside libbox2d with b2Timer: 0 while
  // the engine's override is in effect and the wall clock is off.
  double profile_step_ms() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mslsim::engine
