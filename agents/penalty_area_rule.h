// The own-penalty-area rule on the agents' side (docs/design.md §3b, referee
// FoulRule::PenaltyAreaCrowded): at most one robot besides the goalkeeper may stay inside its own
// penalty area. Given the targets the behaviours chose for the team's field robots in one tick,
// keep at most one of them inside the area grown by a margin and move the others just outside it.
// Team frame: the own goal line is at y = -length / 2.
#pragma once

#include <array>
#include <optional>
#include <span>

#include "agents/team_frame.h"
#include "messages/field_geometry.h"
#include "messages/messages.h"
#include "strategy/strategy.h"

namespace mslsim::agents {

// The own penalty area grown by `margin` on its front and both sides (team frame). It is open
// towards the goal line: a point behind the goal line within its width counts as inside (a
// robot gets there only through the area).
struct GuardedArea {
  double half_width = 0.0;   // |x| below this: inside (the area's half width + margin)
  double front_y = 0.0;      // y below this: inside (the area's front line + margin)
  double goal_line_y = 0.0;  // the own goal line (the side edges end there)
};

GuardedArea guarded_area(const FieldGeometry& f, double margin);
// The same area grown by `extra` more (negative: shrunk).
GuardedArea grown(const GuardedArea& a, double extra);

// Strictly inside: a point on the boundary is outside.
bool inside(const GuardedArea& a, const V2& p);

// The point of the boundary (front edge and the two side edges down to the goal line) nearest
// to `p`, outside the circle `keep_out` when one is given (the ball's zone at a set piece).
// A point already outside is returned unchanged.
V2 nearest_outside(const GuardedArea& a, const V2& p,
                   const std::optional<strategy::Circle>& keep_out = std::nullopt);

// True when the straight segment from -> to passes through the inside of `a`.
bool crosses(const GuardedArea& a, const V2& from, const V2& to);

// One field robot's wish for this tick.
struct AreaRequest {
  V2 pos = V2::Zero();     // where it is (team frame)
  V2 target = V2::Zero();  // where its behaviour wants it
  // False when the target cannot be changed (velocity mode, the robot with the ball): it only
  // occupies the area by its position.
  bool movable = true;
  // The ball chaser: when its target is inside, the permit is its even over a robot already
  // inside (the ball may be in the area, and only the robot going for it may follow it there).
  bool urgent = false;
  int rank = 0;  // after "already inside": higher wins (the defender main over the markers)
};

struct AreaRuling {
  std::array<V2, kRobotsPerTeam> targets{};  // the request's target, or where it was moved
  std::array<bool, kRobotsPerTeam> moved{};
  int permit = -1;  // index of the robot allowed inside, -1: nobody needs it
};

// At most one of `robots` (at most kRobotsPerTeam) gets a target inside `area`. The permit goes,
// in this order, to a robot that cannot be moved and is inside, the urgent robot with a target
// inside, a robot already inside (`area` shrunk by `settle`: a robot parked on the boundary is
// not inside) that wants to stay, then one leaving (the deepest of them), the higher rank, the
// target deepest inside (farthest from the boundary), the lower index. Every other movable robot
// with a target inside gets the boundary point outside `keep_out` nearest to it, or, when the robot
// itself is inside, nearest to the robot (the shortest way out); while a permit is held, an outside
// robot whose straight path would cross the area (shrunk by `settle`) goes first to the front
// corner on its way round. Targets outside are left alone otherwise.
AreaRuling keep_penalty_area_rule(std::span<const AreaRequest> robots, const GuardedArea& area,
                                  double settle,
                                  const std::optional<strategy::Circle>& keep_out = std::nullopt);

}  // namespace mslsim::agents
