// A team's control of one's own (docs/design.md §5d: a C++ plugin team). A TeamAgent given one
// (TeamAgent::set_controller) hands it what its built-in stack would get, the referee's commands
// and each robot's observations, and drives the robots with its commands instead.
#pragma once

#include <array>

#include "messages/messages.h"

namespace mslsim::agents {

class TeamController {
 public:
  virtual ~TeamController() = default;
  virtual void on_refbox(const RefboxCommand& command) = 0;
  virtual void on_observation(const Observation& obs) = 0;
  // The commands of robots 1..5 (index id - 1) at simulated time t, every match tick.
  virtual std::array<DriveCommand, kRobotsPerTeam> tick(double t) = 0;
};

}  // namespace mslsim::agents
