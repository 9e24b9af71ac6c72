// One robot alone on the field (the engine's truth, docs/design.md §3), driven by the caller's
// robot-frame commands: the binding under mslsim.RobotMotionEnv. The world is the resolved
// configuration's (engine.* keys), its noise the seed's; the other nine robots are off the field.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/engine.h"
#include "matches/config/config.h"

namespace mslsim::python {

class MotionWorld {
 public:
  MotionWorld(const Config& config, std::uint64_t seed);
  void place(double x, double y, double theta);  // home robot 1 at rest
  // (vx, vy, omega) in the robot frame (m/s forward, left; rad/s), held for `steps` engine steps.
  void drive(double vx, double vy, double omega, int steps);
  std::array<double, 6> state() const;  // x, y, theta, vx, vy, omega (global frame)
  double time() const { return world_.time(); }
  double dt() const { return world_.params().dt; }
  const engine::RobotParams& robot() const { return world_.params().robot; }
  const FieldGeometry& field() const { return world_.field(); }

 private:
  engine::World world_;
};

}  // namespace mslsim::python
