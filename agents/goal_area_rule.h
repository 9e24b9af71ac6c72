// The opponents' goal area on the agents' side (docs/design.md §3b, referee
// FoulRule::GoalAreaIntrusion: no robot may stay in the opponents' goal area): targets inside it,
// grown by a margin, are moved to its nearest edge; a robot inside heads out that way. Team frame:
// the opponents' goal line is at y = +length / 2.
#pragma once

#include "agents/team_frame.h"
#include "messages/field_geometry.h"

namespace mslsim::agents {

// `target`, or the nearest point outside the opponents' goal area grown by `margin` (its front
// and both sides; a point behind the goal line within its width counts as inside).
V2 outside_opponent_goal_area(const FieldGeometry& f, double margin, const V2& target);

}  // namespace mslsim::agents
