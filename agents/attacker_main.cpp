#include "agents/attacker_main.h"

#include <limits>

#include "agents/ball_actions.h"
#include "agents/housing.h"
#include "agents/keeper_partial.h"
#include "agents/turn_away.h"

namespace mslsim::agents {

namespace {

constexpr int idx(Skill s) { return static_cast<int>(s); }

// Pass: the best flat pass (its lane free); with every flat lane blocked, a lob over the
// blockers to the team-mate it ranks best for.
struct PassCandidate {
  double score = 0.0;
  int mate = 0;
  LobPass lob;
};
PassCandidate rate_pass(const Scene& s) {
  const int id = s.self_id;
  PassCandidate c;
  c.mate = best_pass_target(s, id);
  c.score = c.mate ? pass_ranking(s, s.self.pos, s.mates[c.mate - 1]) : 0.0;
  if (c.score > 0.0) return c;
  for (const RobotTrack& m : s.mates) {
    if (!m.valid || m.id == id || m.id == s.params->roles.goalkeeper_id) continue;
    const LobPass lob = lob_pass(s, s.self.pos, m);
    if (lob.found && lob.ranking > c.lob.ranking) {
      c.lob = lob;
      c.mate = m.id;
    }
  }
  if (c.lob.found) c.score = c.lob.ranking;
  return c;
}

// Push: the team-mate whose push (its POI on the line from its anchor) ranks best.
struct PushCandidate {
  double score = 0.0;
  int mate = 0;
  PushPlan plan;
};
PushCandidate rate_push(const Scene& s, const std::array<RobotTrack, kRobotsPerTeam>& anchors) {
  const int id = s.self_id;
  PushCandidate c;
  for (const RobotTrack& m : s.mates) {
    if (!m.valid || m.id == id || m.id == s.params->roles.goalkeeper_id) continue;
    const PushPlan pp = plan_push(s, s.self.pos, id, anchors[m.id - 1], false);
    if (pp.found && pp.ranking.value > c.score) {
      c.score = pp.ranking.value;
      c.mate = m.id;
      c.plan = pp;
    }
  }
  return c;
}

// Whether the flat pass to `mate` still has a free lane in this scene (docs/design.md §1: a kick
// decided on cached ratings is checked against the scene it is kicked in).
bool flat_lane_holds(const Scene& s, int mate) {
  const V2 from = s.ball.valid ? s.ball.pos : s.self.pos;
  return mate != 0 && pass_ranking(s, from, s.mates[mate - 1]) > 0.0;
}

}  // namespace

AttackerCandidates rate_candidates(const Scene& s, double dribbled,
                                   const std::array<RobotTrack, kRobotsPerTeam>& anchors) {
  AttackerCandidates c;
  c.rankings[idx(Skill::Shoot)] = shoot_ranking(s, s.self.pos);
  const PassCandidate pass = rate_pass(s);
  c.rankings[idx(Skill::Pass)] = pass.score;
  c.pass_mate = pass.mate;
  c.lob = pass.lob;
  c.rankings[idx(Skill::Dribble)] = dribble_ranking(s, dribbled);
  c.rankings[idx(Skill::Lob)] = lob_ranking(s, s.self.pos);
  const PushCandidate push = rate_push(s, anchors);
  c.rankings[idx(Skill::Push)] = push.score;
  c.push_mate = push.mate;
  c.push = push.plan;
  return c;
}

namespace {

// Without the ball: a ball on its way to the robot is received, or pushed on (the receiving
// pusher) when that ranks better; else it goes for the free ball.
AttackerStep without_ball(const TeamView& team, const AttackerInputs& in, AttackerStep out) {
  const AgentParams& p = team.p;
  const Scene& s = team.scene(in.id);
  const WorldModel& wm = team.wm[in.id - 1];
  const int i = in.id - 1;
  // Lost the ball before passing: the planned pass is off.
  if (out.plan.kind != TeamPlan::Kind::None && out.plan.passer == in.id && !out.plan.shot)
    out.plan = {};
  // A corner receiver that lost the ball (shot or taken) is no longer bound to shoot.
  if (out.state.must_shoot == in.id && s.ball.valid && s.ball.vel.norm() >= p.kick.detect_speed)
    out.state.must_shoot = 0;
  const double rec = receive_ranking(s, s.self.pos);
  const bool receivable =
      rec > 0.0 && s.ball.vel.norm() >= p.kick.detect_speed && !wm.opponent_controls_ball();
  if (receivable) out.state.receive_held[i] = in.t;
  // The receive test flickers at its edges (its ranking's terms touch zero): a receive goes
  // on for agents.roles.action_hold after the test last held.
  if (!receivable && in.previous == ActionKind::Receive &&
      in.t - out.state.receive_held[i] < p.roles.action_hold && s.ball.valid &&
      !wm.opponent_controls_ball()) {
    out.intent.goal = receiver_step(s, s.self.pos, true, false).goal;
    out.intent.action = ActionKind::Receive;
    return out;
  }
  if (!receivable) {
    out.intent.goal = intercept_ball_goal(s);
    out.intent.action = ActionKind::InterceptBall;
    return out;
  }
  SkillValues r{};
  r[idx(Skill::Receive)] = rec;
  PushTask task;
  task.shot = true;
  task.shooter = s.ball.pos;
  task.target = push_target(s, s.self.pos);
  {
    strategy::PushSituation ps = push_situation(s, s.ball.pos, 0, {s.self.pos, s.self.theta},
                                                s.self.vel, in.id, task.target, true);
    // POI: where the ball passes nearest to the robot.
    const V2 u = s.ball.vel.normalized();
    ps.poi = s.ball.pos + u * (s.self.pos - s.ball.pos).dot(u);
    ps.surfaces = push_surfaces(p.robot).list;
    const strategy::PushRankingParams rp = push_ranking_params(p, *s.field);
    if (rp.keeper.lambda_max > 0.0) {  // the keeper partial: the rolling ball pushed there
      const strategy::BallTravel travel = strategy::ball_time_to_distance(
          s.ball_motion(), (ps.poi - s.ball.pos).norm(), s.ball_belief());
      if (travel.reached)
        ps.keeper_overlap = push_keeper_overlap(
            s, ps.poi, task.target,
            strategy::predict_ball(s.ball_motion(), travel.time, s.ball_belief()).vel, travel.time);
      else
        ps.keeper_overlap = std::numeric_limits<double>::infinity();  // no push: nothing to rank
    }
    r[idx(Skill::Push)] = strategy::push_ranking(ps, rp).value;
  }
  const std::optional<SkillChoice> c = in.selector.choose(r);
  out.intent.selected = true;
  out.intent.choice = c;
  if (c && c->skill == Skill::Push) {
    out.plan = {};
    out.plan.kind = TeamPlan::Kind::Push;
    out.plan.receiver = in.id;
    out.plan.shot = true;
    out.plan.push = task;
    out.plan.push.shooter_id = 0;
    const PushStep st = pusher_step(s, out.plan.push, wm.intercepted_by_opponent());
    out.intent.goal = st.goal;
    out.intent.action = st.action;
    out.intent.push_plan = st.plan;
    if (st.status != PartStatus::Running) out.plan = {};
    return out;
  }
  out.intent.goal = receiver_step(s, s.self.pos, true, false).goal;
  out.intent.action = ActionKind::Receive;
  return out;
}

}  // namespace

AttackerStep attacker_main_step(const TeamView& team, const AttackerInputs& in,
                                AttackerMainState state) {
  const AgentParams& p = team.p;
  const Scene& s = team.scene(in.id);
  AttackerStep out;
  out.intent = intent_of(hold_goal(s), ActionKind::Stop);
  out.plan = in.plan;
  out.state = std::move(state);
  MotionGoal& goal = out.intent.goal;
  if (in.id == in.locked) {
    goal.target = team.assist.get();
    out.intent.action = ActionKind::AssistPosition;
    return out;
  }
  if (!s.self.has_ball) {
    out.state.turn_dir = 0;
    return without_ball(team, in, std::move(out));
  }

  // With the ball: the candidates (cached at the evaluation rate), the selector's choice.
  const double carried = dribbled(in.clock, s.self, p.robot);
  AttackerMainState& st = out.state;
  if (in.evaluate || st.cached_for != in.id) {
    st.cached_for = in.id;
    std::array<RobotTrack, kRobotsPerTeam> anchors{};
    for (int k = 0; k < kRobotsPerTeam; ++k)
      anchors[k] = push_anchor(s.mates[k], in.plan, team.game, team.roles, team.set_pose);
    st.cached = rate_candidates(s, carried, anchors);
  }
  const AttackerCandidates& cand = st.cached;
  SkillValues r = cand.rankings;
  std::optional<Skill> current = in.selector.current();
  if (st.must_shoot == in.id) {
    current = Skill::Shoot;  // a corner receiver turns and shoots (agents/corner_receiver.h)
    r = {};
    r[idx(Skill::Shoot)] = 1.0;
  }
  const std::optional<SkillChoice> c = in.selector.choose(r, current);
  out.intent.selected = true;
  out.intent.choice = c;
  // Carrying the ball on is no longer an option once it is at the rule's limits (distance, or
  // standing still with it: a blocked or finished dribble); then it is shot anyway.
  const bool may_carry =
      carried < p.skill_selector.dribble_limit && !must_release(in.clock, in.t, p.kick);
  // Towards the goal by `ahead`, within the rule's dribble distance.
  const auto dribble = [&](const V2& ahead) {
    goal.target = dribble_to(in.clock, s.self.pos + ahead, s.self.pos, s.opp_goal(), p);
    goal.heading = heading_to(s.self.pos, s.opp_goal());
    out.intent.action = ActionKind::Dribble;
  };
  const auto shoot = [&]() {
    const V2 aim = goal_view(s, s.self.pos).aim;
    goal = arm_shot(aim_and_kick(s, aim, p.kick.shoot_speed, 0.0), s, p.kick.shoot_speed, 0.0);
    // The way round away from the nearest opponent, chosen once per holding (agents/turn_away.h).
    if (p.handling.turn_away) {
      if (st.turn_dir == 0) st.turn_dir = turn_direction(s, goal.heading);
      if (st.turn_dir != 0)
        goal.heading =
            turn_heading(s.self.theta, goal.heading, st.turn_dir, p.handling.turn_away_step);
    }
    out.intent.action = ActionKind::Shoot;
  };
  if (!c || (c->skill == Skill::Dribble && !may_carry)) {
    // Nothing ranks: carry the ball towards the goal while the rule allows, then shoot anyway.
    if (!c && may_carry)
      dribble((s.opp_goal() - s.self.pos).normalized());
    else
      shoot();
    return out;
  }
  TeamPlan& plan = out.plan;
  switch (c->skill) {
    case Skill::Shoot: shoot(); break;
    case Skill::Lob:
      goal = arm_shot(aim_and_kick(s, s.opp_goal(), p.kick.lob_speed, p.kick.lob_angle), s,
                      p.kick.lob_speed, p.kick.lob_angle);
      out.intent.action = ActionKind::Lob;
      break;
    case Skill::Dribble:
      dribble((s.opp_goal() - s.self.pos).normalized() * p.skill_selector.dribble_free_dist);
      break;
    case Skill::Pass:
    case Skill::Receive: {
      const int mate = cand.pass_mate;
      if (mate == 0) break;
      const RobotTrack& m = s.mates[mate - 1];
      if (plan.kind != TeamPlan::Kind::Receive || plan.receiver != mate)
        plan = receive_plan(in.id, mate, team.scene(mate).self.pos);
      if (cand.lob.found) {
        // The receiver takes it where its bounces are low: from the catch point on.
        const V2 u = (m.pos - s.self.pos).normalized();
        plan.lob_catch = s.self.pos + u * cand.lob.catchable_from;
        goal = aim_and_kick(s, m.pos, cand.lob.speed, cand.lob.angle);
        out.intent.action = ActionKind::LobPass;
        break;
      }
      plan.lob_catch.reset();
      const double d = (m.pos - s.self.pos).norm();
      goal = aim_and_kick(s, m.pos, pass_kick_speed(s, d), 0.0);
      out.intent.action = ActionKind::Pass;
      break;
    }
    case Skill::Push: {
      const int mate = cand.push_mate;
      if (mate == 0) break;
      const PushPlan& pp = cand.push;
      if (plan.kind != TeamPlan::Kind::Push || plan.receiver != mate) {
        const RobotTrack anchor =
            push_anchor(s.mates[mate - 1], in.plan, team.game, team.roles, team.set_pose);
        plan = push_plan(in.id, mate, s.self.pos, pp.poi, pp.target, anchor.pos, false);
      }
      plan.push.planned_poi = pp.poi;
      plan.push.target = pp.target;
      const double speed = kick_speed_for((pp.poi - s.self.pos).norm(), p.push.arrival_speed, s.bdf,
                                          p.kick.pass_speed_min, p.kick.pass_speed_max);
      goal = aim_and_kick(s, pp.poi, speed, 0.0);
      if (!must_release(in.clock, in.t, p.kick)) {
        if (goal.kick && !push_pass_aimed(s, team.wm[in.id - 1].self_omega(), pp.poi))
          goal.kick = false;
        if (!pusher_ready(plan.push, team.scene(mate), s.self.pos, pp.poi, pp.target))
          goal.kick = false;
      }
      out.intent.action = ActionKind::PassForPush;
      break;
    }
  }
  // A kick cannot be taken back: a flat pass rated on an earlier scene (the cache) whose lane is
  // blocked now (the receiver or a blocker seen elsewhere since) is rated again before it goes.
  // Deciding on events only (docs/design.md §1): there the cache can be a packet behind; at every
  // tick the thesis' stack kicks on its evaluation as it stands (its play unchanged).
  if (team.p.rates.deliberation == Deliberation::OnEvents && goal.kick && !in.evaluate &&
      c->skill == Skill::Pass && !cand.lob.found && !flat_lane_holds(s, cand.pass_mate)) {
    AttackerInputs again = in;
    again.evaluate = true;
    return attacker_main_step(team, again, std::move(out.state));
  }
  if (goal.kick && (c->skill == Skill::Pass || c->skill == Skill::Push))
    out.kick = SentKick{in.t, goal.kick_speed, s.self.theta, s.self.pos, c->skill == Skill::Push};
  if (goal.kick && st.must_shoot == in.id) st.must_shoot = 0;
  return out;
}

void AttackerMain::reset(const PhaseEvent& e) {
  if (e.change == PhaseChange::SetPieceGiven) s_ = reset_on_set_piece(s_);
}

PartTick<AttackerStep> AttackerMain::tick(const TeamView& team, const AttackerInputs& in) {
  PartTick<AttackerStep> out;
  out.intent = attacker_main_step(team, in, std::move(s_));
  s_ = std::move(out.intent.state);
  out.diag.robot = in.id;
  out.diag.decided = to_string(out.intent.intent.action);
  if (out.intent.kick) {
    out.status = PartStatus::Passed;
    out.diag.reason = "kicked";
  }
  return out;
}

}  // namespace mslsim::agents
