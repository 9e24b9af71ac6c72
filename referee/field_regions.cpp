// Where a point lies on the MSL field (docs/design.md §3b: lines belong to the areas they bound).
#include <algorithm>
#include <cmath>

#include "referee/rules.h"

namespace mslsim::referee {

int attack_sign(Team t) { return t == Team::Home ? 1 : -1; }

Team half_owner(Vec2 p) { return p.y <= 0.0 ? Team::Home : Team::Away; }

bool in_own_half(Team t, Vec2 p) { return attack_sign(t) * p.y <= 0.0; }

bool in_field(const FieldGeometry& f, Vec2 p) {
  return std::abs(p.x) <= f.half_width() && std::abs(p.y) <= f.half_length();
}

namespace {
// A box of `depth` x `width` on `defending`'s goal line, centred on the long axis.
bool in_goal_box(const FieldGeometry& f, Team defending, Vec2 p, double depth, double width) {
  const double toward_own_goal = -attack_sign(defending) * p.y;  // half_length at the goal line
  return std::abs(p.x) <= 0.5 * width && toward_own_goal >= f.half_length() - depth &&
         toward_own_goal <= f.half_length();
}
double side_of(Vec2 p) { return p.x < 0.0 ? -1.0 : 1.0; }
}  // namespace

bool in_penalty_area(const FieldGeometry& f, Team defending, Vec2 p) {
  return in_goal_box(f, defending, p, f.penalty_area_depth, f.penalty_area_width);
}

bool in_goal_area(const FieldGeometry& f, Team defending, Vec2 p) {
  return in_goal_box(f, defending, p, f.goal_area_depth, f.goal_area_width);
}

Vec2 clamp_to_field(const FieldGeometry& f, Vec2 p) {
  return {std::clamp(p.x, -f.half_width(), f.half_width()),
          std::clamp(p.y, -f.half_length(), f.half_length())};
}

Vec2 penalty_mark(const FieldGeometry& f, Team defending) {
  return {0.0, -attack_sign(defending) * (f.half_length() - f.penalty_mark)};
}

Vec2 nearest_restart_spot(const FieldGeometry& f, double restart_spot_x, Team defending, Vec2 p) {
  return {side_of(p) * restart_spot_x, penalty_mark(f, defending).y};
}

Vec2 corner_spot(const FieldGeometry& f, double inset, Team defending, Vec2 p) {
  return {side_of(p) * (f.half_width() - inset),
          -attack_sign(defending) * (f.half_length() - inset)};
}

}  // namespace mslsim::referee
