// Fills referee::RefereeParams from the `referee.*` keys of matches/config/referee.json.
#include "matches/config/referee_params.h"

#include "matches/config/config_rules.h"

namespace mslsim {

referee::RefereeParams referee_params(const Config& c) {
  referee::RefereeParams p;
  p.half_duration = c.number("referee.half_duration");
  p.half_time_break = c.number("referee.half_time_break");
  p.first_kickoff = c.text("referee.first_kickoff") == "away" ? Team::Away : Team::Home;
  p.stop_duration = c.number("referee.stop_duration");
  p.positioning_min_time = c.number("referee.positioning_min_time");
  p.positioning_time = c.number("referee.positioning_time");
  check_config_rules(c, "", true);  // positioning_min_time <= positioning_time (the schema's "rules")
  p.placement_tolerance = c.number("referee.placement_tolerance");
  p.placed_speed = c.number("referee.placed_speed");
  p.placed_hold = c.number("referee.placed_hold");
  p.opponent_distance = c.number("referee.opponent_distance");
  p.teammate_distance = c.number("referee.teammate_distance");
  p.dropped_ball_distance = c.number("referee.dropped_ball_distance");
  p.in_play_distance = c.number("referee.in_play_distance");
  p.kick_limit = c.number("referee.kick_limit");
  p.stuck_time = c.number("referee.stuck_time");
  p.stuck_distance = c.number("referee.stuck_distance");
  p.max_intrusion_fraction = c.number("referee.ball_handling.max_intrusion_fraction");
  p.max_dribble_distance = c.number("referee.ball_handling.max_dribble_distance");
  p.max_backward_dribble = c.number("referee.ball_handling.max_backward_dribble");
  p.max_hold_still_time = c.number("referee.ball_handling.max_hold_still_time");
  p.still_speed = c.number("referee.ball_handling.still_speed");
  p.still_omega = c.number("referee.ball_handling.still_omega");
  p.charging_closing_speed = c.number("referee.charging.closing_speed");
  p.area_violation_time = c.number("referee.area_violation_time");
  p.restart_spot_x = c.number("referee.restart_spot_x");
  p.corner_ball_inset = c.number("referee.corner_ball_inset");
  p.goalkeeper_id = c.integer("referee.goalkeeper_id");
  return p;
}

}  // namespace mslsim
