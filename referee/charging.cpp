// Charging (docs/design.md §3b fouls; FIFA Law 12 "charges / pushes an opponent"): two robots of
// different teams collide closing faster than the threshold; the robot that drove into the
// other (the larger approach speed just before the contact) is the offender.
#include <cmath>

#include "referee/rules.h"

namespace mslsim::referee {

std::optional<RobotRef> charging_offender(const engine::Event& contact,
                                          std::span<const engine::RobotState> now,
                                          std::span<const engine::RobotState> before,
                                          double closing_speed_threshold, Vec2* where) {
  if (contact.kind != engine::EventKind::RobotContact) return std::nullopt;
  if (contact.team == contact.other_team) return std::nullopt;  // team-mates: no foul
  if (contact.closing_speed <= closing_speed_threshold) return std::nullopt;
  const auto* a = find_robot(now, contact.team, contact.id);
  const auto* b = find_robot(now, contact.other_team, contact.other_id);
  if (a == nullptr || b == nullptr) return std::nullopt;
  if (where != nullptr) *where = {0.5 * (a->x + b->x), 0.5 * (a->y + b->y)};
  const auto* a0 = find_robot(before, a->team, a->id);
  const auto* b0 = find_robot(before, b->team, b->id);
  if (a0 == nullptr) a0 = a;
  if (b0 == nullptr) b0 = b;
  const double dx = b->x - a->x, dy = b->y - a->y;
  const double d = std::hypot(dx, dy);
  if (d == 0.0) return RobotRef{a->team, a->id};
  const double a_towards = (a0->vx * dx + a0->vy * dy) / d;
  const double b_towards = -(b0->vx * dx + b0->vy * dy) / d;
  return b_towards > a_towards ? RobotRef{b->team, b->id} : RobotRef{a->team, a->id};
}

}  // namespace mslsim::referee
