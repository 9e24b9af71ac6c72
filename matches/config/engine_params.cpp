#include "matches/config/engine_params.h"

#include "matches/config/config_rules.h"

#include <numbers>
#include <string>

namespace mslsim {

namespace {
double radians(double deg) { return deg * std::numbers::pi / 180.0; }
}  // namespace

engine::EngineParams engine_params(const Config& c) {
  engine::EngineParams p;
  p.dt = c.number("sim.dt");
  const auto field = field_preset(c.text("field.preset"));
  if (!field) throw InputError("field.preset: unknown preset '" + c.text("field.preset") + "'");
  p.field = *field;

  auto& b = p.ball;
  b.radius = c.number("ball.radius");
  b.mass = c.number("ball.mass");
  b.bdf = c.number("ball.bdf");
  b.model = c.text("ball.model") == "slip_roll" ? engine::BallModel::SlipThenRoll
                                                : engine::BallModel::ConstantDeceleration;
  b.slide_to_roll_ratio = c.number("ball.slide_to_roll_ratio");
  b.slip_deceleration = c.number("ball.slip_deceleration");
  b.floor_restitution = c.number("ball.floor_restitution");
  b.gravity = c.number("ball.gravity");
  b.wall_restitution = c.number("ball.wall_restitution");

  auto& r = p.robot;
  r.mass = c.number("robot.mass");
  r.height = c.number("robot.height");
  r.max_speed = c.number("robot.max_speed");
  r.max_accel = c.number("robot.max_accel");
  r.max_brake = c.number("robot.max_brake");
  r.max_omega = c.number("robot.max_omega");
  r.max_alpha = c.number("robot.max_alpha");
  r.with_ball_forward = c.number("robot.with_ball_forward");
  r.with_ball_sideways = c.number("robot.with_ball_sideways");
  r.with_ball_omega = c.number("robot.with_ball_omega");
  r.with_ball_accel = c.number("robot.with_ball_accel");
  r.max_kick_speed = c.number("robot.max_kick_speed");
  r.kick_speed_noise = c.number("robot.kick_speed_noise");
  r.kick_angle_noise = c.number("robot.kick_angle_noise");
  r.max_lob_speed = c.number("robot.max_lob_speed");
  r.min_lob_angle = radians(c.number("robot.min_lob_angle"));
  r.max_lob_angle = radians(c.number("robot.max_lob_angle"));
  r.capture_speed_certain = c.number("robot.capture_speed_certain");
  r.capture_speed_max = c.number("robot.capture_speed_max");
  r.capture_range = c.number("robot.capture_range");
  r.capture_half_angle = radians(c.number("robot.capture_half_angle"));
  r.handler_hold_release_tolerance = c.number("robot.handler_hold_release_tolerance");
  r.handler_depth = c.number("robot.handler_depth");
  r.contact_friction = c.number("robot.contact_friction");
  r.contact_restitution = c.number("robot.contact_restitution");
  check_config_rules(c, "", true);  // the lob angles and capture speeds (the schema's "rules")

  auto& i = p.impact;
  i.e_n = c.number("impact.e_n");
  i.e_t = c.number("impact.e_t");
  i.noise = c.number("impact.noise");
  i.push_speed = c.number("impact.push_speed");

  auto& s = p.sensors;
  s.noise = c.number("sensors.noise");
  s.rate_hz = c.number("sensors.rate_hz");
  s.latency = c.number("sensors.latency");
  s.range = c.number("sensors.range");
  s.ball_sigma_a = c.number("sensors.ball_sigma_a");
  s.ball_sigma_b = c.number("sensors.ball_sigma_b");
  s.ball_sigma_c = c.number("sensors.ball_sigma_c");
  s.robot_sigma = c.number("sensors.robot_sigma");
  s.self_sigma = c.number("sensors.self_sigma");
  s.self_theta_sigma = c.number("sensors.self_theta_sigma");
  return p;
}

}  // namespace mslsim
