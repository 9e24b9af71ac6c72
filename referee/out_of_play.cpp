// Out of play (docs/design.md §3b): the whole ball over a line; the opponents of the last toucher
// restart. Touch line: throw-in where it crossed. Goal line: corner kick in the nearest corner
// arc when a defender touched it last, goal kick from the nearest restart spot of the
// penalty-mark line when an attacker did (FIFA Laws 15-17 with the MSL placements).
#include <algorithm>
#include <cmath>

#include "referee/rules.h"

namespace mslsim::referee {

Restart out_of_play_restart(const FieldGeometry& f, const RefereeParams& p, engine::Line line,
                            Vec2 crossing, std::optional<Team> last_touch_team) {
  if (!last_touch_team) {
    // Nobody touched it since the restart: no team can be given the restart (docs/design.md §3b:
    // a dropped ball when no restart applies), inside the field where it left.
    return dropped_ball_restart(f, p, crossing);
  }
  const Team awarded = other(*last_touch_team);
  if (line == engine::Line::Touch) {
    const double side = crossing.x < 0.0 ? -1.0 : 1.0;
    const double y = std::clamp(crossing.y, -f.half_length(), f.half_length());
    return {RefboxCommandKind::Throwin, awarded, {side * f.half_width(), y}};
  }
  // Goal line: the defending team is the one whose goal line it is.
  const Team defending = crossing.y < 0.0 ? Team::Home : Team::Away;
  if (*last_touch_team == defending) {
    return {RefboxCommandKind::Corner, awarded,
            corner_spot(f, p.corner_ball_inset, defending, crossing)};
  }
  return {RefboxCommandKind::Goalkick, defending,
          nearest_restart_spot(f, p.restart_spot_x, defending, crossing)};
}

}  // namespace mslsim::referee
