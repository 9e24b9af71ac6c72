// Charging (DESIGN §3b fouls; FIFA Law 12 "charges / pushes an opponent"): two robots of
// different teams collide closing faster than the threshold; the faster mover is the offender.
#include <cmath>

#include "referee/rules.h"

namespace mslsim::referee {

std::optional<RobotRef> charging_offender(const engine::Event& contact,
                                          std::span<const engine::RobotState> robots,
                                          double closing_speed_threshold, Vec2* where) {
  if (contact.kind != engine::EventKind::RobotContact) return std::nullopt;
  if (contact.team == contact.other_team) return std::nullopt;  // team-mates: no foul
  if (contact.closing_speed <= closing_speed_threshold) return std::nullopt;
  const auto* a = find_robot(robots, contact.team, contact.id);
  const auto* b = find_robot(robots, contact.other_team, contact.other_id);
  if (a == nullptr || b == nullptr) return std::nullopt;
  if (where != nullptr) *where = {0.5 * (a->x + b->x), 0.5 * (a->y + b->y)};
  const double va = std::hypot(a->vx, a->vy), vb = std::hypot(b->vx, b->vy);
  return vb > va ? RobotRef{b->team, b->id} : RobotRef{a->team, a->id};
}

}  // namespace mslsim::referee
