// What the team believes, for inspection (agents.h TeamBelief, the global frame): each robot in
// play with its motion goal, and the ball and opponents of the most certain worldmodel.
#pragma once

#include <array>

#include "agents/agents.h"
#include "agents/team_frame.h"
#include "agents/world_model.h"

namespace mslsim::agents {

TeamBelief team_belief(const std::array<WorldModel, kRobotsPerTeam>& wm,
                       const std::array<bool, kRobotsPerTeam>& active,
                       const std::array<RobotStatus, kRobotsPerTeam>& status,
                       const TeamFrame& frame);

}  // namespace mslsim::agents
