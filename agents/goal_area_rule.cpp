#include "agents/goal_area_rule.h"

#include "agents/penalty_area_rule.h"

namespace mslsim::agents {

V2 outside_opponent_goal_area(const FieldGeometry& f, double margin, const V2& target) {
  // The own-area geometry of the penalty-area rule, mirrored onto the opponents' goal.
  GuardedArea a;
  a.goal_line_y = -f.half_length();
  a.front_y = a.goal_line_y + f.goal_area_depth + margin;
  a.half_width = 0.5 * f.goal_area_width + margin;
  const V2 mirrored(target.x(), -target.y());
  if (!inside(a, mirrored)) return target;
  const V2 out = nearest_outside(a, mirrored);
  return {out.x(), -out.y()};
}

}  // namespace mslsim::agents
