#include "matches/corners/corner_setup.h"

#include "referee/rules.h"

namespace mslsim {

Vec2 set_up_corner(MatchLoop& loop, const CornerSituation& sit, agents::CornerStrategy strategy,
                   int defenders) {
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    loop.world().place_robot(Team::Home, i + 1, sit.home_start[i]);
    loop.world().place_robot(Team::Away, i + 1, sit.away_start[i]);
  }
  // The away keeper is robot 1; its field robots 2 .. 1 + defenders stay.
  for (int id = 2 + defenders; id <= kRobotsPerTeam; ++id)
    loop.world().set_robot_active(Team::Away, id, false);
  loop.team(Team::Home).set_corner_strategy(strategy);
  const FieldGeometry& field = loop.world().field();
  const Vec2 ball =
      referee::corner_spot(field, loop.referee().params().corner_ball_inset, Team::Away,
                           {sit.corner_x_sign * field.half_width(), field.half_length()});
  loop.begin_set_piece(RefboxCommandKind::Corner, Team::Home, ball);
  return ball;
}

}  // namespace mslsim
