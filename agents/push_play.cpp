#include "agents/push_play.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "agents/ball_actions.h"
#include "agents/first_time_shot.h"
#include "agents/housing.h"
#include "agents/keeper_aim.h"
#include "agents/run_up.h"
#include "agents/skill_rankings.h"

namespace mslsim::agents {

namespace {

// Resolution of the scans for where a rolling ball can be met; strategy::ball_intercept refines
// the crossing by bisection, so this only has to be finer than the robot's reaction.
constexpr double kInterceptScanStep = 0.02;  // s

// Push surfaces whose lengths differ by less than this are equally wide (the housing's
// mirrored faces differ by rounding only).
constexpr double kSameWidth = 1e-3;  // m

strategy::ImpactModel impact_model(const AgentParams& p) {
  return p.model.impact == ImpactBelief::Rigid ? strategy::ImpactModel::Rigid
                                               : strategy::ImpactModel::Thesis;
}

// Shortest time from rest to rest over `dist` at `vmax` and `amax` (the trapezoidal profile).
double rest_to_rest_time(double dist, double vmax, double amax) {
  if (dist <= vmax * vmax / amax) return 2.0 * std::sqrt(dist / amax);
  return dist / vmax + vmax / amax;
}

}  // namespace

SurfacePose surface_pose(int surface, const V2& poi, double phi_s, const RobotBelief& robot) {
  SurfacePose sp;
  sp.surface = surface;
  sp.pose =
      strategy::pose_for_push(poi, phi_s, push_surfaces(robot).faces[surface], robot.ball_radius);
  return sp;
}

namespace {
// The robot's heading when surface i pushes with rotation phi_s, from the normal's angle
// atan2(cos phi_s, sin phi_s) worked out once: strategy::pose_for_push's heading, the same
// operations, so the same value. The choices below need the headings of all surfaces and the
// whole pose of the chosen one only.
struct SurfaceHeadings {
  SurfaceHeadings(double phi_s, const RobotBelief& robot)
      : normal(std::atan2(std::cos(phi_s), std::sin(phi_s))),
        surfaces(push_surfaces(robot).faces) {}
  double operator()(int i) const { return strategy::wrap_angle(normal - surfaces[i].normal_angle); }
  double normal;
  std::array<strategy::PushSurface, kPushSurfaceCount> surfaces;
};
}  // namespace

SurfacePose best_surface(const V2& poi, double phi_s, double heading, const RobotBelief& robot) {
  const SurfaceHeadings heading_of(phi_s, robot);
  int best = -1;
  double least = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kPushSurfaceCount; ++i) {
    const double turn = std::abs(wrap_angle(heading_of(i) - heading));
    if (turn < least) {
      least = turn;
      best = i;
    }
  }
  return best < 0 ? SurfacePose{} : surface_pose(best, poi, phi_s, robot);
}

SurfacePose widest_surface(const V2& poi, double phi_s, double heading, const RobotBelief& robot) {
  const SurfaceHeadings heading_of(phi_s, robot);
  const PushSurfaces& faces = push_surfaces(robot);
  int best = -1;
  double widest = -1.0, least = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kPushSurfaceCount; ++i) {
    const double half = faces.half_length[i];
    if (!(half > widest - kSameWidth)) continue;  // narrower: never chosen, whatever its turn
    const double turn = std::abs(wrap_angle(heading_of(i) - heading));
    if (half > widest + kSameWidth || turn < least) {
      widest = std::max(widest, half);
      least = turn;
      best = i;
    }
  }
  return best < 0 ? SurfacePose{} : surface_pose(best, poi, phi_s, robot);
}

SurfacePose preorient_pose(PushTask& task, double heading, const AgentParams& p) {
  const RobotBelief& robot = p.robot;
  if (const std::optional<RunUp> run =
          plan_run_up(task.shooter, task.planned_poi, task.target, p)) {
    if (task.surface < 0)
      task.surface = widest_surface(task.planned_poi, run->phi_s, heading, robot).surface;
    SurfacePose sp = surface_pose(task.surface, task.planned_poi, run->phi_s, robot);
    sp.pose.pos -= run->vr.normalized() * run->back;
    return sp;
  }
  const strategy::PushSolution st = strategy::solve_static_push(
      task.planned_poi - task.shooter, task.target - task.planned_poi, {p.model.e_n, p.model.e_t});
  const double phi = st.feasible ? st.phi_s : 0.0;
  if (task.surface < 0)
    task.surface = widest_surface(task.planned_poi, phi, heading, robot).surface;
  return surface_pose(task.surface, task.planned_poi, phi, robot);
}

namespace {

PushStep aborted(PushStep step, std::string_view reason) {
  step.status = PartStatus::Failed;
  step.reason = reason;
  return step;
}

// ---- where: the POI on the planned line
// ----------------------------------------------------------

// Where the ball's path crosses the planned line from the pusher's spot through the planned POI to
// the target (§3.3.1.1), when the ball gets there and how fast: the line stays where it was
// planned (drawn from the moving robot's centre, the POI would move whenever the robot does).
// Why there is none (§3.3.2.1 condition 2 and a ball that stops), else "".
struct MeetPoint {
  std::string_view none;
  V2 poi = V2::Zero();
  double t_ball = 0.0;  // s: the ball to the POI
  V2 v1 = V2::Zero();   // the ball's velocity there
};
MeetPoint meet_point(const Scene& s, const PushTask& task) {
  const AgentParams& p = *s.params;
  const double speed = s.ball.vel.norm();
  const V2 to_target = task.target - task.planned_poi;
  if (speed <= 0.0 || to_target.norm() <= 0.0) return {.none = "ball_stopped"};
  const V2 u = s.ball.vel / speed;
  const V2 w = to_target.normalized();
  const double denom = u.x() * w.y() - u.y() * w.x();
  const V2 rel = task.planned_poi - s.ball.pos;
  // ball + a u = planned_poi + b w  ->  a = cross(rel, w) / cross(u, w)
  const double a = denom != 0.0 ? (rel.x() * w.y() - rel.y() * w.x()) / denom : -1.0;
  const double b = denom != 0.0 ? (rel.x() * u.y() - rel.y() * u.x()) / denom : 0.0;
  // Condition 2: no crossing ahead of the ball (it moved past the POI), or one behind the
  // pusher's spot, or it stops before.
  const double spot_along = (task.spot - task.planned_poi).dot(w);
  if (a <= 0.0 || b < spot_along - p.robot.radius) return {.none = "ball_past_poi"};
  MeetPoint m;
  m.poi = s.ball.pos + u * a;
  const strategy::BallTravel travel =
      strategy::ball_time_to_distance(s.ball_motion(), a, s.ball_belief());
  if (!travel.reached) return {.none = "ball_stops_before_poi"};
  m.t_ball = travel.time;
  m.v1 = strategy::predict_ball(s.ball_motion(), m.t_ball, s.ball_belief()).vel;
  return m;
}

// Where the pushed ball goes: the planned target, or (agents.push.keeper_aim) the point past the
// keeper as the pusher now sees it, for the speed the static push would give the ball.
V2 push_aim(const Scene& s, const V2& target, const MeetPoint& m, PushAim& aim) {
  const AgentParams& p = *s.params;
  if (p.push.keeper_aim) {
    const strategy::ImpactCoefficients coeffs{p.model.e_n, p.model.e_t};
    const strategy::PushSolution aim_st =
        strategy::solve_static_push(m.v1, (aim.set ? aim.point : target) - m.poi, coeffs);
    const double out_speed =
        aim_st.feasible
            ? strategy::forward_impact(m.v1, V2::Zero(), aim_st.phi_s, impact_model(p), coeffs)
                  .norm()
            : 0.0;
    if (out_speed > 0.0) {
      aim.point = keeper_aim_target(s, m.poi, out_speed, m.t_ball, aim.set ? aim.point : target);
      aim.set = true;
    }
  }
  return aim.set ? aim.point : target;
}

// ---- whether to go on: condition 3 -------------------------------------------------------------

// The hard conditions of §3.3.1.2 that hold during the whole push (a forced push is tried
// whatever they say: the benchmark compares it with the forced reception): the one that fails
// and makes the push abort, else "".
std::string_view failed_condition(const Scene& s, const PushTask& task, const MeetPoint& m) {
  const AgentParams& p = *s.params;
  if (task.forced) return {};
  strategy::PushSituation ps =
      push_situation(s, task.shooter, task.shooter_id, {s.self.pos, s.self.theta}, s.self.vel,
                     s.self_id, task.target, true);
  ps.poi = m.poi;
  ps.surfaces = push_surfaces(p.robot).list;
  const strategy::PushRanking r = strategy::push_ranking(ps, push_ranking_params(p, *s.field));
  // Once shot, a defender moving into a path (the thesis aborts, §3.3.1.2: "crossing ... not
  // implemented") is a reason to stop only if the handler could take the ball instead: a ball
  // too fast for it is lost by an abort, while pushing it on may still score or win a rebound.
  const bool abort_helps = !task.shot || m.v1.norm() < p.skill_selector.receive_speed.zero_at;
  if (r.failed != strategy::PushHardCondition::None && abort_helps)
    return strategy::to_string(r.failed);
  return {};
}

// ---- the last part: through the ball (condition 4) ---------------------------------------------

// Condition 4: once the ball came within the threshold (a ball seen, not one predicted from the
// plan or an old track: that may run ahead of the real one), the push goes through it and is
// finished when the ball is beyond it again and moving away. Nothing before.
std::optional<PushStep> through_ball(const Scene& s, bool& was_close, const PushCommitment& c,
                                     bool ball_seen, PushStep step) {
  const AgentParams& p = *s.params;
  const double threshold = p.robot.radius + 2.0 * p.robot.ball_radius + p.push.finished_margin;
  const double d_ball = (s.ball.pos - s.self.pos).norm();
  if (d_ball < threshold && ball_seen) was_close = true;
  if (!was_close) return std::nullopt;
  step.action = c.static_push ? ActionKind::PushStatic : ActionKind::PushDynamic;
  step.goal.heading = s.self.theta;
  if (c.dynamic_push) {
    // The planner's dynamic push goes through the ball at the velocity it built up: braking
    // into the pose now would take away the vr the push was planned with.
    step.goal.velocity_mode = true;
    step.goal.velocity = s.self.vel;
  } else {
    step.goal.target = s.self.pos;
  }
  // A noisy own pose must not end the push of a ball that is still coming.
  const bool leaving = (s.ball.pos - s.self.pos).dot(s.ball.vel - s.self.vel) > 0.0;
  if (d_ball > threshold && leaving) {
    step.status = PartStatus::Passed;
    step.reason = "pushed";
  }
  return step;
}

// ---- how to meet the ball: static, the planner's dynamic push, velocity limiting ---------------

// The log's record of the push (nothing here decides): the impact model's outgoing ball.
PlannedPush planned(const AgentParams& p, const MeetPoint& m, const V2& aim, double phi_s,
                    const V2& vr, int surface) {
  const strategy::ImpactCoefficients coeffs{p.model.e_n, p.model.e_t};
  return PlannedPush{m.poi,    phi_s,
                     aim,      m.v1,
                     vr,       strategy::forward_impact(m.v1, vr, phi_s, impact_model(p), coeffs),
                     m.t_ball, surface};
}

// The time-and-velocity planner's dynamic push (§6.2): meet the ball at the POI with the robot
// velocity vr that sends it on at dynamic_push_speed, when a trajectory gets there in time. A
// feasible plan replaces the one followed; once begun, the dynamic push stays one (as a static
// push stays static) and follows its last feasible plan in time: re-made from a robot a little
// off it, the rest of a fixed-time plan soon turns infeasible. Nothing when not committed to it.
std::optional<PushStep> planner_push(const Scene& s, PushCommitment& c, const MeetPoint& m,
                                     const V2& aim, PushStep step) {
  const AgentParams& p = *s.params;
  const strategy::ImpactCoefficients coeffs{p.model.e_n, p.model.e_t};
  const strategy::PushSolution dyn = strategy::solve_dynamic_push(
      m.v1, (aim - m.poi).normalized() * p.push.dynamic_push_speed, impact_model(p), coeffs);
  if (dyn.feasible) {
    const SurfacePose dyn_sp = best_surface(m.poi, dyn.phi_s, s.self.theta, p.robot);
    strategy::TrajectoryRequest req;
    req.from.pos = s.self.pos;
    req.from.vel = s.self.vel;
    req.to.pos = dyn_sp.pose.pos;
    req.to.vel = dyn.vr;
    req.time = m.t_ball;
    req.vmax = p.robot.max_speed;
    req.amax = p.robot.max_accel;
    const strategy::Trajectory traj = strategy::plan_trajectory(req);
    if (traj.feasible) {
      c.dynamic_push = true;
      c.dynamic_plan = traj;
      c.dynamic_t0 = s.t;
      c.dynamic_push_plan = planned(p, m, aim, dyn.phi_s, dyn.vr, dyn_sp.surface);
    }
  }
  if (!c.dynamic_push) return std::nullopt;
  const strategy::Trajectory& tr = c.dynamic_plan;
  const double tau = std::min(tr.duration, s.t - c.dynamic_t0);
  // The velocity the plan has when this command ends (it holds until the next strategy
  // tick): commanding it sooner would drive the robot at a fraction of its acceleration.
  const double ahead =
      std::min(tr.duration, tau + std::max(1.0 / p.rates.strategy_hz, s.command_period));
  step.action = ActionKind::PushDynamic;
  step.goal.velocity_mode = true;
  step.goal.velocity = tr.at(ahead).vel + p.motion.position_gain * (tr.at(tau).pos - s.self.pos);
  const PlannedPush& pp = c.dynamic_push_plan;
  step.goal.heading = surface_pose(pp.surface, pp.poi, pp.phi_s, p.robot).pose.heading;
  step.plan = pp;
  return step;
}

// Meeting the ball at the POI with the task's `surface` (chosen now if none is yet) as committed
// (`c`). The surface rotation: static push first; then, for the velocity the robot will have,
// the push angle (the thesis' Alg. 3.1 replaced by the exact search).
PushStep meet_ball(const Scene& s, int& surface, PushCommitment& c, const MeetPoint& m,
                   const V2& aim, PushStep step) {
  const AgentParams& p = *s.params;
  const strategy::ImpactCoefficients coeffs{p.model.e_n, p.model.e_t};
  const V2 v2_dir = aim - m.poi;
  const strategy::PushSolution st = strategy::solve_static_push(m.v1, v2_dir, coeffs);
  double phi = st.feasible ? st.phi_s : 0.0;
  if (surface < 0) surface = best_surface(m.poi, phi, s.self.theta, p.robot).surface;
  SurfacePose sp = surface_pose(surface, m.poi, phi, p.robot);

  // A plan the robot cannot drive would leave it standing with its surface turned for a velocity
  // it does not have: without a feasible trajectory the push is planned as without the planner.
  // (A push committed to standing plans no trajectory: it could not become dynamic.)
  if (p.motion.planner == MotionPlanner::TimeVelocity && p.push.dynamic_push_speed > 0.0 &&
      !c.static_push)
    if (std::optional<PushStep> dyn = planner_push(s, c, m, aim, step)) return *dyn;

  // Static push (§3.2): a pose the robot can reach and stop in before the ball does is waited
  // for standing, pre-oriented for the ball's current path; once chosen, it stays a static push
  // (a robot slowing into the pose would otherwise switch to a dynamic push at the last moment).
  const double dist_static = (sp.pose.pos - s.self.pos).norm();
  if (c.static_push || dist_static <= p.motion.arrive_tolerance ||
      rest_to_rest_time(dist_static, p.robot.max_speed, p.robot.max_accel) <= m.t_ball) {
    c.static_push = true;
    step.action = ActionKind::PushStatic;
    step.goal.target = sp.pose.pos;
    step.goal.heading = sp.pose.heading;
    step.plan = planned(p, m, aim, phi, V2::Zero(), sp.surface);
    return step;
  }

  // Dynamic push, velocity limiting (4.16): reach the POI pose when the ball does, target
  // projected behind.
  strategy::VelocityLimit vl =
      strategy::velocity_limiting(s.self.pos, sp.pose.pos, m.t_ball, p.push.target_behind);
  if (vl.speed > 0.0) {
    strategy::PushAngleRequest req;
    req.v1 = m.v1;
    req.v2 = v2_dir;
    req.vr = vl.velocity;
    req.model = impact_model(p);
    req.coeffs = coeffs;
    req.method = strategy::PushAngleMethod::Search;
    const strategy::PushSolution pa = strategy::solve_push_angle(req);
    if (pa.feasible) {
      phi = pa.phi_s;
      sp = surface_pose(surface, m.poi, phi, p.robot);
      vl = strategy::velocity_limiting(s.self.pos, sp.pose.pos, m.t_ball, p.push.target_behind);
    }
  }
  step.goal.heading = sp.pose.heading;
  step.action = ActionKind::PushDynamic;
  step.goal.velocity_mode = true;
  step.goal.velocity = vl.velocity;
  step.plan = planned(p, m, aim, phi, vl.velocity, sp.surface);
  return step;
}

// The push once the ball's path is known (seen, or planned): §3.3.2.1 conditions 1-4, the POI,
// where the pushed ball goes, and how the ball is met.
PushStep pusher_track(const Scene& s, PushTask& task, bool intercepted, bool ball_seen) {
  PushStep step;
  step.goal.handler_on = false;
  step.goal.avoid_obstacles = false;
  // §3.3.2.1 condition 1: the opponent took the ball.
  if (intercepted) return aborted(step, "intercepted");
  if (!s.ball.valid) return aborted(step, "ball_lost");
  if (std::optional<PushStep> through =
          through_ball(s, task.was_close, task.commit, ball_seen, step))
    return *through;
  const MeetPoint m = meet_point(s, task);
  if (!m.none.empty()) return aborted(step, m.none);
  const V2 aim = push_aim(s, task.target, m, task.aim);
  step.poi = m.poi;
  step.t_ball_to_poi = m.t_ball;
  if (const std::string_view failed = failed_condition(s, task, m); !failed.empty())
    return aborted(step, failed);
  return meet_ball(s, task.surface, task.commit, m, aim, step);
}

// ---- when to go: the pass as the pusher knows it -----------------------------------------------

// The ball the push is tracked on: the one seen; tracked once and then lost before the push (a
// filter restart on a noisy frame, the ball out of sight), the last good track brought to now;
// kicked and not yet tracked, the planned pass (shooter, POI, kick speed and time) along the
// kicker's heading when it fired (a team-mate's own pose, shared) or the plan, so that the
// pusher starts on the predicted ball instead of standing a latency late. Nothing while the pass
// is not yet on its way (the pusher pre-orients).
struct PassBall {
  bool seen = false;
  strategy::BallMotion ball;
};
std::optional<PassBall> pass_ball(const Scene& s, const PushTask& task, PushPassSight& sight) {
  const AgentParams& p = *s.params;
  // The kick is commanded before the ball leaves: until it is seen rolling, keep waiting.
  // Its direction must be known too: a freshly kicked ball's velocity is a few noisy frames old,
  // and the conditions of the push would abort on a wrong one.
  const bool tracked = s.ball.valid && s.ball.vel.norm() >= p.kick.detect_speed &&
                       s.ball.vel_sigma <= p.push.track_vel_sigma;
  if (task.shot && tracked && !task.was_close) {
    sight.moving_seen = true;
    sight.last_track = s.ball_motion();
    sight.t_last_track = s.t;
  }
  if (sight.moving_seen && !tracked && !task.was_close)
    return PassBall{
        false, strategy::predict_ball(sight.last_track, s.t - sight.t_last_track, s.ball_belief())};
  if (task.shot && !sight.moving_seen && sight.kick_speed > 0.0 && s.t >= sight.t_kick) {
    const bool heading = p.push.predict_from_kick_heading && sight.kick_dir.norm() > 0.0;
    const V2 dir = heading ? V2(sight.kick_dir.normalized())
                           : V2((task.planned_poi - task.shooter).normalized());
    strategy::BallMotion kicked;
    kicked.pos = task.shooter;
    kicked.vel = dir * sight.kick_speed;
    return PassBall{false, strategy::predict_ball(kicked, s.t - sight.t_kick, s.ball_belief())};
  }
  if (!task.shot || !sight.moving_seen) return std::nullopt;
  return PassBall{true, {}};
}

}  // namespace

PushStep pusher_step(const Scene& s, PushTask& task, bool intercepted) {
  const std::optional<PassBall> pass = pass_ball(s, task, task.sight);
  if (!pass) {
    // §3.2 pre-orienting: the static-push orientation for the planned pass, in the pose (3.28)
    // whose surface meets the planned POI, so that a pass on its plan is pushed standing still.
    PushStep step;
    step.goal.handler_on = false;  // a push, not a capture
    const SurfacePose sp = preorient_pose(task, s.self.theta, *s.params);
    step.action = ActionKind::PreOrient;
    step.goal.target = sp.pose.pos;
    step.goal.heading = sp.pose.heading;
    step.goal.avoid_obstacles = true;
    step.poi = task.planned_poi;
    return step;
  }
  if (pass->seen) return pusher_track(s, task, intercepted, true);
  Scene held = s;
  held.ball.valid = true;
  held.ball.pos = pass->ball.pos;
  held.ball.vel = pass->ball.vel;
  return pusher_track(held, task, intercepted, false);
}

ReceiveStep receiver_step(const Scene& s, const V2& spot, bool shot, bool intercepted,
                          std::optional<V2> lob_catch) {
  const AgentParams& p = *s.params;
  ReceiveStep step;
  step.goal.handler_on = true;
  if (s.self.has_ball) {
    step.done = true;
    step.goal.target = s.self.pos;
    step.goal.heading = s.self.theta;
    return step;
  }
  if (!s.ball.valid) {
    step.goal.target = spot;
    step.goal.heading = s.self.theta;
    step.missed = shot;
    return step;
  }
  // Until the kicked ball's velocity is certain, its path is not known (a fresh kick's filtered
  // velocity overshoots for a few frames): the pass was aimed at the spot, so hold it.
  if (!shot || s.ball.vel_sigma > p.kick.track_vel_sigma) {
    step.goal.target = spot;
    step.goal.heading = heading_to(s.self.pos, s.ball.pos);
    return step;
  }
  if (intercepted) {
    step.missed = true;
    return step;
  }
  const double speed = s.ball.vel.norm();
  if (speed < p.kick.detect_speed) {
    // The pass died: go and take it like a free ball.
    step.goal = intercept_ball_goal(s);
    return step;
  }
  const V2 u = s.ball.vel / speed;
  // A lob still bouncing high (before its catch point, seen from the spot): meeting it early
  // would let it bounce off the housing. Wait where its path passes the spot, no nearer.
  if (lob_catch && (s.ball.pos - *lob_catch).dot(spot - *lob_catch) < 0.0) {
    step.goal.target = s.ball.pos + u * std::max(0.0, (spot - s.ball.pos).dot(u));
    step.goal.heading = std::atan2(-u.y(), -u.x());
    step.goal.avoid_obstacles = false;
    return step;
  }
  strategy::RobotReach reach;
  reach.pos = s.self.pos;
  reach.vel = s.self.vel;
  reach.reach_radius = p.robot.front_offset + p.robot.ball_radius;
  reach.vmax = p.robot.max_speed;
  reach.amax = p.robot.max_accel;
  const double horizon = strategy::ball_stop_time(s.ball_motion(), s.ball_belief());
  const strategy::BallIntercept hit = strategy::ball_intercept(s.ball_motion(), s.ball_belief(),
                                                               reach, horizon, kInterceptScanStep);
  const V2 meet =
      hit.found ? hit.point
                : s.ball.pos + u * strategy::ball_stop_distance(s.ball_motion(), s.ball_belief());
  // Mouth towards the ball, centre behind the meeting point along the ball's path.
  step.goal.target = meet + u * (p.robot.front_offset + p.robot.ball_radius);
  step.goal.heading = std::atan2(-u.y(), -u.x());
  step.goal.avoid_obstacles = false;
  // The ball passed the receiver without being caught.
  if ((s.self.pos - s.ball.pos).dot(u) < -p.robot.radius && !hit.found) step.missed = true;
  // A reception that faces the goal: met with the mouth to the aim and kicked on
  // (agents.handling.first_time_shot).
  if (p.handling.first_time_shot && hit.found) {
    const FirstTimeShot ft = first_time_shot(s, hit.point, u);
    if (ft.take) step.goal = ft.goal;
  }
  return step;
}

MotionGoal intercept_ball_goal(const Scene& s) {
  const AgentParams& p = *s.params;
  MotionGoal g;
  g.handler_on = true;
  const double mouth = p.robot.front_offset + p.robot.ball_radius;
  if (!s.ball.valid) {
    g.target = s.self.pos;
    g.heading = s.self.theta;
    return g;
  }
  V2 ball = s.ball.pos;
  const double speed = s.ball.vel.norm();
  if (speed >= p.kick.detect_speed) {
    strategy::RobotReach reach;
    reach.pos = s.self.pos;
    reach.vel = s.self.vel;
    reach.reach_radius = mouth;
    reach.vmax = p.robot.max_speed;
    reach.amax = p.robot.max_accel;
    const double horizon = strategy::ball_stop_time(s.ball_motion(), s.ball_belief());
    const strategy::BallIntercept hit = strategy::ball_intercept(
        s.ball_motion(), s.ball_belief(), reach, horizon, kInterceptScanStep);
    ball = hit.found ? hit.point
                     : strategy::predict_ball(s.ball_motion(), horizon, s.ball_belief()).pos;
  }
  const V2 to_ball = ball - s.self.pos;
  const double d = to_ball.norm();
  const V2 dir = d > 0.0 ? V2(to_ball / d) : V2(std::cos(s.self.theta), std::sin(s.self.theta));
  g.target = ball - dir * mouth;
  g.heading = std::atan2(dir.y(), dir.x());
  // The ball itself is no obstacle, the robots are.
  g.avoid_obstacles = d > 2.0 * mouth;
  return g;
}

}  // namespace mslsim::agents
