#include "agents/run_up.h"

#include <algorithm>
#include <cmath>

namespace mslsim::agents {

double run_up_distance(double speed, double amax) { return speed * speed / (2.0 * amax); }
double run_up_speed(double distance, double amax) {
  return std::sqrt(2.0 * amax * std::max(0.0, distance));
}
double run_up_time(double distance, double amax) {
  return std::sqrt(2.0 * std::max(0.0, distance) / amax);
}

PlannedPass planned_pass(const V2& shooter, const V2& poi, double arrival, double bdf,
                         double kick_min, double kick_max) {
  PlannedPass out;
  const V2 d = poi - shooter;
  const double dist = d.norm();
  if (dist <= 0.0) return out;
  // (3.5), (3.6): v^2 = v0^2 + 2 bdf d.
  const double v0 = std::clamp(std::sqrt(arrival * arrival - 2.0 * bdf * dist), kick_min, kick_max);
  const double v_at = std::sqrt(std::max(0.0, v0 * v0 + 2.0 * bdf * dist));
  out.v1 = d / dist * v_at;
  out.time = bdf < 0.0 ? (v0 - v_at) / -bdf : dist / v0;
  return out;
}

std::optional<RunUp> plan_run_up(const V2& shooter, const V2& poi, const V2& target,
                                 const AgentParams& p) {
  if (!p.push.run_up || p.motion.planner != MotionPlanner::TimeVelocity ||
      p.push.dynamic_push_speed <= 0.0)
    return std::nullopt;
  const strategy::ImpactCoefficients coeffs{p.model.e_n, p.model.e_t};
  const strategy::ImpactModel model = p.model.impact == ImpactBelief::Rigid
                                          ? strategy::ImpactModel::Rigid
                                          : strategy::ImpactModel::Thesis;
  const PlannedPass pass = planned_pass(shooter, poi, p.push.arrival_speed, p.model.bdf,
                                        p.kick.pass_speed_min, p.kick.pass_speed_max);
  const V2 out_dir = target - poi;
  if (pass.time <= 0.0 || out_dir.norm() <= 0.0) return std::nullopt;
  const strategy::PushSolution st = strategy::solve_static_push(pass.v1, out_dir, coeffs);
  const double static_speed =
      st.feasible ? strategy::forward_impact(pass.v1, V2::Zero(), st.phi_s, model, coeffs).norm()
                  : 0.0;
  if (p.push.dynamic_push_speed <= static_speed)
    return std::nullopt;  // no gain over the static push
  const strategy::PushSolution dyn = strategy::solve_dynamic_push(
      pass.v1, out_dir.normalized() * p.push.dynamic_push_speed, model, coeffs);
  if (!dyn.feasible) return std::nullopt;
  const double speed = dyn.vr.norm();
  if (speed <= 0.0 || speed > p.robot.max_speed) return std::nullopt;
  RunUp r;
  r.phi_s = dyn.phi_s;
  r.vr = dyn.vr;
  r.back = run_up_distance(speed, p.robot.max_accel);
  r.time = run_up_time(r.back, p.robot.max_accel);
  if (r.time > pass.time)
    return std::nullopt;  // the run-up would not be done when the ball arrives
  return r;
}

}  // namespace mslsim::agents
