// The only place that turns the `referee.*` keys of matches/config/referee.json into
// referee::RefereeParams: one binding per key (matches/config/param_binding.h); the fields'
// in-class defaults are the schema's (tests/referee/test_referee_params.cpp).
#include "matches/config/referee_params.h"

#include "matches/config/config_rules.h"

#include <string>
#include <vector>

namespace mslsim {

// Named, not anonymous: the three binding tables each have their own P and helpers, and a unity
// build may compile them as one unit.
namespace referee_keys {

using P = referee::RefereeParams;

RefereeParamBinding number(std::string_view key, double& (*field)(P&)) {
  return {.key = key, .number = field};
}
RefereeParamBinding integer(std::string_view key, int& (*field)(P&)) {
  return {.key = key, .integer = field};
}
RefereeParamBinding choice(std::string_view key, void (*set)(P&, std::string_view),
                           std::string_view (*get)(const P&)) {
  return {.key = key, .set_text = set, .text = get};
}

}  // namespace referee_keys

std::span<const RefereeParamBinding> referee_param_bindings() {
  using namespace referee_keys;
  static const std::vector<RefereeParamBinding> table = {
      choice(
          "referee.first_kickoff",
          [](P& p, std::string_view v) { p.first_kickoff = v == "away" ? Team::Away : Team::Home; },
          [](const P& p) -> std::string_view {
            return p.first_kickoff == Team::Away ? "away" : "home";
          }),
      number("referee.half_duration", [](P& p) -> double& { return p.half_duration; }),
      number("referee.half_time_break", [](P& p) -> double& { return p.half_time_break; }),
      number("referee.stop_duration", [](P& p) -> double& { return p.stop_duration; }),
      number("referee.positioning_min_time",
             [](P& p) -> double& { return p.positioning_min_time; }),
      number("referee.positioning_time", [](P& p) -> double& { return p.positioning_time; }),
      number("referee.placement_tolerance", [](P& p) -> double& { return p.placement_tolerance; }),
      number("referee.placed_speed", [](P& p) -> double& { return p.placed_speed; }),
      number("referee.placed_hold", [](P& p) -> double& { return p.placed_hold; }),
      number("referee.opponent_distance", [](P& p) -> double& { return p.opponent_distance; }),
      number("referee.teammate_distance", [](P& p) -> double& { return p.teammate_distance; }),
      number("referee.dropped_ball_distance",
             [](P& p) -> double& { return p.dropped_ball_distance; }),
      number("referee.in_play_distance", [](P& p) -> double& { return p.in_play_distance; }),
      number("referee.kick_limit", [](P& p) -> double& { return p.kick_limit; }),
      number("referee.stuck_time", [](P& p) -> double& { return p.stuck_time; }),
      number("referee.stuck_distance", [](P& p) -> double& { return p.stuck_distance; }),
      number("referee.ball_handling.max_intrusion_fraction",
             [](P& p) -> double& { return p.max_intrusion_fraction; }),
      number("referee.ball_handling.max_dribble_distance",
             [](P& p) -> double& { return p.max_dribble_distance; }),
      number("referee.ball_handling.max_backward_dribble",
             [](P& p) -> double& { return p.max_backward_dribble; }),
      number("referee.ball_handling.max_hold_still_time",
             [](P& p) -> double& { return p.max_hold_still_time; }),
      number("referee.ball_handling.still_speed", [](P& p) -> double& { return p.still_speed; }),
      number("referee.ball_handling.still_omega", [](P& p) -> double& { return p.still_omega; }),
      number("referee.charging.closing_speed",
             [](P& p) -> double& { return p.charging_closing_speed; }),
      number("referee.area_violation_time", [](P& p) -> double& { return p.area_violation_time; }),
      number("referee.restart_spot_x", [](P& p) -> double& { return p.restart_spot_x; }),
      number("referee.corner_ball_inset", [](P& p) -> double& { return p.corner_ball_inset; }),
      integer("referee.goalkeeper_id", [](P& p) -> int& { return p.goalkeeper_id; }),
  };
  return table;
}

referee::RefereeParams referee_params(const Config& c) {
  referee::RefereeParams p;
  apply_bindings(referee_param_bindings(), c, p);
  check_config_rules(
      c, "",
      /*world_only=*/true);  // positioning_min_time <= positioning_time (the schema's "rules")
  return p;
}

}  // namespace mslsim
