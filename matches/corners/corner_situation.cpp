#include "matches/corners/corner_situation.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "messages/field_geometry.h"
#include "messages/seed_mix.h"
#include "referee/rules.h"

namespace mslsim {

namespace {

// splitmix64: the situation stream of episode k, independent of the strategy.
struct SituationRandom {
  std::uint64_t state;
  std::uint64_t next() { return mix64(state += kGoldenGamma); }  // messages/seed_mix.h
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0);
  }
};

constexpr std::uint64_t kSituationStream = 0xC0127E5ull;

Pose jittered(SituationRandom& r, double x, double y, double theta, double jitter) {
  return {x + r.uniform(-jitter, jitter), y + r.uniform(-jitter, jitter), theta};
}

}  // namespace

CornerSituation corner_situation(const Config& config, std::uint64_t seed, int episode) {
  const FieldGeometry field = *field_preset(config.text("field.preset"));
  SituationRandom r{seed * kGoldenGamma ^
                    (static_cast<std::uint64_t>(episode) + 1) * 0xD1B54A32D192ED03ull ^
                    kSituationStream};
  CornerSituation s;
  s.episode = episode;
  s.corner_x_sign = (r.next() & 1) ? 1.0 : -1.0;
  // corner.receiver_dist_min <= _max: a rule of the schema.
  s.receiver_dist = r.uniform(config.number("corner.receiver_dist_min"),
                              config.number("corner.receiver_dist_max"));
  s.receiver_x = r.uniform(0.0, config.number("corner.receiver_x_max"));
  const double j = config.number("corner.start_jitter");
  const double hl = field.half_length(), hw = field.half_width();
  const double sx = s.corner_x_sign;
  const double up = 0.5 * std::numbers::pi, down = -0.5 * std::numbers::pi;
  // Home attacks +y: keeper in its goal, two defenders back, the taker near the corner, the
  // pusher / receiver and one more attacker before the opponent goal.
  s.home_start[0] = jittered(r, 0.0, -hl + 0.6, up, 0.0);
  s.home_start[1] = jittered(r, -2.0, -2.0, up, j);
  s.home_start[2] = jittered(r, 2.0, -2.0, up, j);
  {
    // The taker behind the ball as seen from the receiver spot (the corner play's line), a
    // little off it: the thesis' shooter waits at the ball, not across the field.
    const Vec2 ball = referee::corner_spot(field, config.number("referee.corner_ball_inset"),
                                           Team::Away, {sx * hw, hl});
    const double spot_x = sx * s.receiver_x, spot_y = hl - s.receiver_dist;
    s.ball = ball;
    s.spot = {spot_x, spot_y};
    const double a = std::atan2(ball.y - spot_y, ball.x - spot_x) +
                     r.uniform(-1.0, 1.0) * config.number("corner.taker_start_spread");
    const double d = config.number("corner.taker_start_dist");
    s.home_start[3] = {ball.x + d * std::cos(a), ball.y + d * std::sin(a), a + std::numbers::pi};
  }
  s.home_start[4] = jittered(r, sx * s.receiver_x, hl - s.receiver_dist - 1.0, up, j);
  // Away defends: keeper on its line, four defenders near the penalty area.
  s.away_start[0] = jittered(r, 0.0, hl - 0.6, down, 0.0);
  s.away_start[1] = jittered(r, -1.5, hl - 2.5, down, j);
  s.away_start[2] = jittered(r, 1.5, hl - 2.5, down, j);
  s.away_start[3] = jittered(r, sx * 3.0, hl - 4.0, down, j);
  s.away_start[4] = jittered(r, -sx * 1.0, hl - 5.5, down, j);
  return s;
}

nlohmann::json corner_situation_json(const CornerSituation& s) {
  return {{"side", s.corner_x_sign > 0.0 ? "right" : "left"},
          {"corner_x_sign", s.corner_x_sign},
          {"ball", {s.ball.x, s.ball.y}},
          {"receiver_dist", s.receiver_dist},
          {"receiver_x", s.receiver_x},
          {"spot", {s.spot.x, s.spot.y}}};
}

}  // namespace mslsim
