// The team as its parts read it during one strategy tick (B-Human's representations): the five
// robots' scenes and worldmodels, who is in play, the roles, this tick's set-play poses, the
// game phase and the attacker assist's spot. Every part reads it as const and hands its own
// output back as a value; the team agent (agents/team_agent.cpp) owns what it refers to.
#pragma once

#include <array>
#include <optional>

#include "agents/game_phase.h"
#include "agents/role_assignment.h"
#include "agents/role_behaviours.h"
#include "agents/scene.h"
#include "agents/world_model.h"

namespace mslsim::agents {

struct TeamView {
  const AgentParams& p;
  const FieldGeometry& field;
  const std::array<Scene, kRobotsPerTeam>& scenes;
  const std::array<WorldModel, kRobotsPerTeam>& wm;
  const std::array<bool, kRobotsPerTeam>& active;
  const RoleTable& roles;
  const std::array<strategy::RobotPose, kRobotsPerTeam>& set_pose;  // this tick's set-play poses
  const GamePhase& game;
  const AssistSpot& assist;

  const Scene& scene(int id) const { return scenes[id - 1]; }
  std::optional<Role> role(int id) const { return roles[id - 1]; }
};

}  // namespace mslsim::agents
