// The only place that turns the engine's configuration keys (matches/config/engine.json) into
// engine::EngineParams: one binding per key (matches/config/param_binding.h); the fields'
// in-class defaults are the schema's (tests/engine/test_engine_params.cpp).
#include "matches/config/engine_params.h"

#include "matches/config/config_rules.h"

#include <numbers>
#include <string>
#include <vector>

namespace mslsim {

// Named, not anonymous: the three binding tables each have their own P and helpers, and a unity
// build may compile them as one unit.
namespace engine_keys {

using P = engine::EngineParams;

double radians(double deg) { return deg * std::numbers::pi / 180.0; }

EngineParamBinding number(std::string_view key, double& (*field)(P&)) {
  return {.key = key, .number = field};
}
// A key in degrees for a field in rad.
EngineParamBinding degrees(std::string_view key, double& (*field)(P&)) {
  return {.key = key, .number = field, .to_field = radians};
}
EngineParamBinding choice(std::string_view key, void (*set)(P&, std::string_view),
                          std::string_view (*get)(const P&)) {
  return {.key = key, .set_text = set, .text = get};
}

}  // namespace engine_keys

std::span<const EngineParamBinding> engine_param_bindings() {
  using namespace engine_keys;
  static const std::vector<EngineParamBinding> table = {
      number("sim.dt", [](P& p) -> double& { return p.dt; }),
      choice(
          "field.preset",
          [](P& p, std::string_view v) {
            const auto field = field_preset(v);
            if (!field) throw InputError("field.preset: unknown preset '" + std::string(v) + "'");
            p.field = *field;
          },
          [](const P& p) -> std::string_view { return p.field.preset; }),
      choice(
          "ball.model",
          [](P& p, std::string_view v) {
            p.ball.model = v == "slip_roll" ? engine::BallModel::SlipThenRoll
                                            : engine::BallModel::ConstantDeceleration;
          },
          [](const P& p) -> std::string_view {
            return p.ball.model == engine::BallModel::SlipThenRoll ? "slip_roll" : "bdf";
          }),
      number("ball.radius", [](P& p) -> double& { return p.ball.radius; }),
      number("ball.mass", [](P& p) -> double& { return p.ball.mass; }),
      number("ball.bdf", [](P& p) -> double& { return p.ball.bdf; }),
      number("ball.slide_to_roll_ratio",
             [](P& p) -> double& { return p.ball.slide_to_roll_ratio; }),
      number("ball.slip_deceleration", [](P& p) -> double& { return p.ball.slip_deceleration; }),
      number("ball.floor_restitution", [](P& p) -> double& { return p.ball.floor_restitution; }),
      number("ball.gravity", [](P& p) -> double& { return p.ball.gravity; }),
      number("ball.wall_restitution", [](P& p) -> double& { return p.ball.wall_restitution; }),
      number("robot.mass", [](P& p) -> double& { return p.robot.mass; }),
      number("robot.height", [](P& p) -> double& { return p.robot.height; }),
      number("robot.max_speed", [](P& p) -> double& { return p.robot.max_speed; }),
      number("robot.max_accel", [](P& p) -> double& { return p.robot.max_accel; }),
      number("robot.max_brake", [](P& p) -> double& { return p.robot.max_brake; }),
      number("robot.max_omega", [](P& p) -> double& { return p.robot.max_omega; }),
      number("robot.max_alpha", [](P& p) -> double& { return p.robot.max_alpha; }),
      number("robot.with_ball_forward", [](P& p) -> double& { return p.robot.with_ball_forward; }),
      number("robot.with_ball_sideways",
             [](P& p) -> double& { return p.robot.with_ball_sideways; }),
      number("robot.with_ball_omega", [](P& p) -> double& { return p.robot.with_ball_omega; }),
      number("robot.with_ball_accel", [](P& p) -> double& { return p.robot.with_ball_accel; }),
      number("robot.max_kick_speed", [](P& p) -> double& { return p.robot.max_kick_speed; }),
      number("robot.kick_speed_noise", [](P& p) -> double& { return p.robot.kick_speed_noise; }),
      number("robot.kick_angle_noise", [](P& p) -> double& { return p.robot.kick_angle_noise; }),
      number("robot.max_lob_speed", [](P& p) -> double& { return p.robot.max_lob_speed; }),
      degrees("robot.min_lob_angle", [](P& p) -> double& { return p.robot.min_lob_angle; }),
      degrees("robot.max_lob_angle", [](P& p) -> double& { return p.robot.max_lob_angle; }),
      number("robot.capture_speed_certain",
             [](P& p) -> double& { return p.robot.capture_speed_certain; }),
      number("robot.capture_speed_max", [](P& p) -> double& { return p.robot.capture_speed_max; }),
      number("robot.capture_range", [](P& p) -> double& { return p.robot.capture_range; }),
      degrees("robot.capture_half_angle",
              [](P& p) -> double& { return p.robot.capture_half_angle; }),
      number("robot.handler_hold_release_tolerance",
             [](P& p) -> double& { return p.robot.handler_hold_release_tolerance; }),
      number("robot.handler_depth", [](P& p) -> double& { return p.robot.handler_depth; }),
      number("robot.contact_friction", [](P& p) -> double& { return p.robot.contact_friction; }),
      number("robot.contact_restitution",
             [](P& p) -> double& { return p.robot.contact_restitution; }),
      number("impact.e_n", [](P& p) -> double& { return p.impact.e_n; }),
      number("impact.e_t", [](P& p) -> double& { return p.impact.e_t; }),
      number("impact.noise", [](P& p) -> double& { return p.impact.noise; }),
      number("impact.push_speed", [](P& p) -> double& { return p.impact.push_speed; }),
      number("sensors.noise", [](P& p) -> double& { return p.sensors.noise; }),
      number("sensors.rate_hz", [](P& p) -> double& { return p.sensors.rate_hz; }),
      number("sensors.latency", [](P& p) -> double& { return p.sensors.latency; }),
      number("sensors.range", [](P& p) -> double& { return p.sensors.range; }),
      number("sensors.ball_sigma_a", [](P& p) -> double& { return p.sensors.ball_sigma_a; }),
      number("sensors.ball_sigma_b", [](P& p) -> double& { return p.sensors.ball_sigma_b; }),
      number("sensors.ball_sigma_c", [](P& p) -> double& { return p.sensors.ball_sigma_c; }),
      number("sensors.robot_sigma", [](P& p) -> double& { return p.sensors.robot_sigma; }),
      number("sensors.self_sigma", [](P& p) -> double& { return p.sensors.self_sigma; }),
      number("sensors.self_theta_sigma",
             [](P& p) -> double& { return p.sensors.self_theta_sigma; }),
  };
  return table;
}

engine::EngineParams engine_params(const Config& c) {
  engine::EngineParams p;
  apply_bindings(engine_param_bindings(), c, p);
  check_config_rules(
      c, "", /*world_only=*/true);  // the lob angles and capture speeds (the schema's "rules")
  return p;
}

}  // namespace mslsim
