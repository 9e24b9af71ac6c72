// The referee with a real engine::World: the pure core decides, and the set-piece placements it
// asks for are carried out in the world. Kept apart so that the rule tests need no engine.
#include "engine/engine.h"
#include "referee/referee.h"

namespace mslsim::referee {

void Referee::apply_placements(engine::World& world) const {
  for (const auto& e : out_) {
    if (e.kind == RefereeEventKind::Refbox && e.places_ball) {
      world.place_ball(e.command.ball.x, e.command.ball.y);
    }
  }
}

std::span<const RefereeEvent> Referee::begin_match(engine::World& world) {
  begin_match(world.state());
  apply_placements(world);
  return out_;
}

std::span<const RefereeEvent> Referee::begin_set_piece(engine::World& world, RefboxCommandKind kind,
                                                       std::optional<Team> team, Vec2 ball) {
  begin_set_piece(world.state(), kind, team, ball);
  apply_placements(world);
  return out_;
}

std::span<const RefereeEvent> Referee::update(engine::World& world) {
  update(world.state(), world.events());
  apply_placements(world);
  return out_;
}

}  // namespace mslsim::referee
