// Parameters for the agents' unit tests, written out by hand (the tests do not depend on the
// configuration mechanism); the values are those of matches/config/agents.json.
#pragma once

#include "agents/params.h"

namespace mslsim::agents::test {

inline WorldModelParams worldmodel_params() {
  WorldModelParams p;
  p.ball_sigma_a = 0.01;
  p.ball_sigma_b = -0.01;
  p.ball_sigma_c = 0.039;
  p.ball_accel_sigma = 0.5;
  p.ball_init_speed_sigma = 10.0;
  p.ball_gate_sigmas = 5.0;
  p.ball_lost_timeout = 0.5;
  p.robot_smoothing = 0.3;
  p.robot_timeout = 1.0;
  p.packet_loss = 0.05;
  p.intercept_radius = 0.45;
  p.intercept_rel_speed = 1.0;
  p.bdf_estimate_use = false;
  p.bdf_estimate_window = 1.0;
  p.bdf_estimate_min_speed = 0.3;
  p.bdf_estimate_clearance = 0.6;
  return p;
}

inline ModelParams model_params() {
  ModelParams m;
  m.bdf = -0.6;
  m.e_n = 0.71;
  m.e_t = 0.8;
  m.impact = ImpactBelief::Thesis;
  return m;
}

inline RobotBelief robot_belief() {
  RobotBelief r;
  r.max_speed = 5.0;
  r.max_accel = 2.5;
  r.max_omega = 6.0;
  r.max_alpha = 5.0;
  r.with_ball_forward = 1.5;
  r.with_ball_sideways = 0.5;
  r.with_ball_omega = 2.5;
  r.radius = 0.3;
  r.front_offset = 0.258;
  r.ball_radius = 0.11;
  r.max_kick_speed = 10.0;
  return r;
}

inline RoleParams role_params() {
  RoleParams r;
  r.goalkeeper_id = 1;
  r.attacker_hysteresis = 0.3;
  r.keep_bonus = 0.5;
  return r;
}

inline SkillSelectorParams skill_selector_params() {
  SkillSelectorParams s;
  s.weights = {1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  s.hysteresis = 0.1;
  return s;
}

}  // namespace mslsim::agents::test
