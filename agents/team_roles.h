// What the team's role assignment is given each strategy tick (thesis §2.2.2.1): who is in play
// and where, who holds the ball (not a robot that has just kicked, nor the locked taker), who
// must be attacker main (a set play's taker, a plan's passer until it has passed, then its
// receiver), whether the team defends (defender assist 2 instead of the attacker assist), and
// only those role spots and times to the ball that the assignment will read.
#pragma once

#include <array>

#include "agents/corner_receiver.h"
#include "agents/role_assignment.h"
#include "agents/team_plan.h"
#include "agents/team_view.h"

namespace mslsim::agents {

// Defending in the own half while the opponents have the ball; the switch, like a role, holds
// for agents.roles.min_dwell (a contested ball would swap two roles every few ticks).
struct DefensiveSwitch {
  bool on = false;
  double since = kLongAgo;  // s: when it last changed
};

struct RoleContext {
  double t = 0.0;
  const Scene& view;  // the coordinator's scene
  int taker = 0;
  int locked = 0;  // the taker under its retouch lock
  const TeamPlan& plan;
  const std::array<double, kRobotsPerTeam>& kicked_at;  // s: each robot's last kick command
  const CornerReceiverState& receiver;
  DefensiveSwitch defensive;
};
struct TeamRoleInputs {
  RoleInputs in;
  DefensiveSwitch defensive;
};
TeamRoleInputs team_role_inputs(const TeamView& team, const RoleContext& c,
                                const RoleAssignment& roles);

}  // namespace mslsim::agents
