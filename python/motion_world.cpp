#include "python/motion_world.h"

#include "matches/config/engine_params.h"

namespace mslsim::python {

MotionWorld::MotionWorld(const Config& config, std::uint64_t seed)
    : world_(engine_params(config), seed) {
  for (const Team team : {Team::Home, Team::Away})
    for (int id = 1; id <= kRobotsPerTeam; ++id)
      if (team != Team::Home || id != 1) world_.set_robot_active(team, id, false);
  world_.place_ball(0.0, 0.0);
}

void MotionWorld::place(double x, double y, double theta) {
  world_.place_robot(Team::Home, 1, {x, y, theta});
}

void MotionWorld::drive(double vx, double vy, double omega, int steps) {
  DriveCommand cmd;
  cmd.vx = vx;
  cmd.vy = vy;
  cmd.omega = omega;
  cmd.handler_on = false;
  for (int i = 0; i < steps; ++i) {
    world_.command(Team::Home, 1, cmd);
    world_.step();
  }
}

std::array<double, 6> MotionWorld::state() const {
  const engine::RobotState& r = world_.robot(Team::Home, 1);
  return {r.x, r.y, r.theta, r.vx, r.vy, r.omega};
}

}  // namespace mslsim::python
