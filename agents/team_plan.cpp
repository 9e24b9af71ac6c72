#include "agents/team_plan.h"

#include <cmath>

#include "agents/ball_actions.h"
#include "agents/shot_lane.h"

namespace mslsim::agents {

TeamPlan push_plan(int passer, int receiver, const V2& from, const V2& poi, const V2& target,
                   const V2& spot, bool forced) {
  TeamPlan plan;
  plan.kind = TeamPlan::Kind::Push;
  plan.passer = passer;
  plan.receiver = receiver;
  plan.push.shooter = from;
  plan.push.shooter_id = passer;
  plan.push.planned_poi = poi;
  plan.push.target = target;
  plan.push.spot = spot;
  plan.push.forced = forced;
  plan.spot = plan.push.spot;
  return plan;
}

TeamPlan receive_plan(int passer, int receiver, const V2& spot) {
  TeamPlan plan;
  plan.kind = TeamPlan::Kind::Receive;
  plan.passer = passer;
  plan.receiver = receiver;
  plan.spot = spot;
  return plan;
}

TeamPlan plan_shot(TeamPlan plan, const SentKick& kick) {
  if (plan.kind == TeamPlan::Kind::None) return plan;
  plan.shot = true;
  plan.t_shot = kick.t;
  plan.push.shot = true;
  if (kick.from) plan.push.shooter = *kick.from;
  plan.push.sight.t_kick = kick.t;
  plan.push.sight.kick_speed = kick.speed;
  plan.push.sight.kick_dir = V2(std::cos(kick.heading), std::sin(kick.heading));
  return plan;
}

RestartKick send_restart_kick(const RestartKick& k, double t, const MotionGoal& goal,
                              double heading) {
  RestartKick out = k;
  out.pending = true;
  out.t_sent = t;
  out.goal = goal;
  out.heading = heading;
  return out;
}

RestartKick confirm_restart_kick(const RestartKick& k) {
  RestartKick out = k;
  out.kicked = true;
  out.pending = false;
  return out;
}

RobotTrack push_anchor(const RobotTrack& m, const TeamPlan& plan, const GamePhase& game,
                       const RoleTable& roles,
                       const std::array<strategy::RobotPose, kRobotsPerTeam>& set_pose) {
  RobotTrack a = m;
  if (plan.kind == TeamPlan::Kind::Push && plan.receiver == m.id) {
    a.pos = plan.push.spot;
  } else if (game.our_corner() && m.id >= 1 && roles[m.id - 1] == Role::AttackerAssist &&
             game.phase != Phase::Play) {
    a.pos = set_pose[m.id - 1].pos;
  }
  return a;
}

bool pusher_ready(const PushTask& planned, const Scene& pusher, const V2& from, const V2& poi,
                  const V2& target) {
  const AgentParams& p = *pusher.params;
  const strategy::PushSolution st =
      strategy::solve_static_push(poi - from, target - poi, {p.model.e_n, p.model.e_t});
  if (!st.feasible) return false;
  PushTask task = planned;
  task.shooter = from;
  task.planned_poi = poi;
  task.target = target;
  const SurfacePose sp = preorient_pose(task, pusher.self.theta, p);
  return std::abs(wrap_angle(sp.pose.heading - pusher.self.theta)) <= p.push.ready_angle &&
         (sp.pose.pos - pusher.self.pos).norm() <= p.push.ready_dist &&
         pusher.self.vel.norm() <= p.push.max_pusher_speed;
}

PlanStep plan_step(const TeamPlan& plan, const Scene& s, bool intercepted,
                   const AssistSpot& assist) {
  PlanStep out;
  out.plan = plan;
  out.intent.goal = hold_goal(s);
  MotionGoal& goal = out.intent.goal;
  const int id = s.self_id;
  if (id == plan.passer) {
    // Passed: no second touch; hand over to normal play.
    goal.handler_on = false;
    out.intent.action = ActionKind::MoveTo;
    if (plan.kind == TeamPlan::Kind::None || id != plan.receiver) {
      // Move back towards the assist spot while the plan runs.
      goal.target = assist.get();
      goal.handler_on = true;
      out.intent.action = ActionKind::AssistPosition;
    }
    return out;
  }
  // The receiver.
  if (plan.kind == TeamPlan::Kind::Push) {
    const PushStep st = pusher_step(s, out.plan.push, intercepted);
    goal = st.goal;
    out.intent.action = st.action;
    out.intent.push_plan = st.plan;
    if (st.status != PartStatus::Running) {
      out.plan = {};
      out.intent.action = ActionKind::MoveTo;
    }
    return out;
  }
  const ReceiveStep st = receiver_step(s, plan.spot, plan.shot, intercepted, plan.lob_catch);
  goal = st.goal;
  out.intent.action = ActionKind::Receive;
  if (st.done) {
    out.received = true;
    out.plan = {};
  } else if (st.missed) {
    out.plan = {};
  }
  return out;
}

V2 shot_lane_target(const MotionGoal& goal, ActionKind action, const Scene& s,
                    std::optional<int> holder, const TeamPlan& plan) {
  if (action != ActionKind::AssistPosition && action != ActionKind::MoveTo &&
      action != ActionKind::DefendBlock && action != ActionKind::DefendMark)
    return goal.target;
  if (goal.velocity_mode || s.self.has_ball) return goal.target;
  // The shot comes from the ball at a team-mate's mouth, or, while a push is planned, from the
  // POI where a team-mate will push it on.
  const int id = s.self_id;
  ShotLane lane;
  if (holder && *holder != id && s.ball.valid) {
    lane.ball = s.ball.pos;
  } else if (plan.kind == TeamPlan::Kind::Push && plan.receiver != 0 && plan.receiver != id) {
    lane.ball = plan.push.planned_poi;
  } else {
    return goal.target;
  }
  const FieldGeometry& field = *s.field;
  const AgentParams& p = *s.params;
  const double post = 0.5 * field.goal_width - field.goal_post_radius;
  lane.post_left = {-post, field.half_length()};
  lane.post_right = {post, field.half_length()};
  lane.margin = p.robot.radius + p.robot.ball_radius + p.motion.obstacle_clearance;
  return clear_of_shot_lane(lane, s.self.pos, goal.target);
}

}  // namespace mslsim::agents
