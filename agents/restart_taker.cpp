#include "agents/restart_taker.h"

#include <algorithm>
#include <limits>

#include "agents/ball_actions.h"
#include "agents/set_plays.h"

namespace mslsim::agents {

int choose_taker(const V2& ball, const std::array<Scene, kRobotsPerTeam>& scenes,
                 const std::array<bool, kRobotsPerTeam>& active, int goalkeeper_id) {
  int best = 0;
  double d_best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    if (!active[i] || i + 1 == goalkeeper_id) continue;
    const double d = (scenes[i].self.pos - ball).norm();
    if (d < d_best) {
      d_best = d;
      best = i + 1;
    }
  }
  return best;
}

RestartRanks TakerRankings::ranks() const {
  return {push.found ? push.ranking.value : 0.0, pass, push_soft, pass_soft,
          static_cast<int>(push.ranking.failed)};
}

namespace {

// The action the taker's kick serves.
ActionKind kick_action(const TeamPlan& plan) {
  return plan.kind == TeamPlan::Kind::Push ? ActionKind::PassForPush : ActionKind::Pass;
}

// The team-mate the taker plays to: the attacker assist, else the best pass target.
int restart_mate(const TeamView& team, const Scene& s) {
  int mate = 0;
  for (int i = 0; i < kRobotsPerTeam; ++i)
    if (team.active[i] && team.roles[i] == Role::AttackerAssist) mate = i + 1;
  return mate != 0 ? mate : best_pass_target(s, s.self_id);
}

}  // namespace

TakerStep taker_step(const TeamView& team, const TakerInputs& in) {
  const AgentParams& p = team.p;
  const GamePhase& g = team.game;
  const SetPiece& sp = g.set_piece;
  const int id = in.taker.id;
  const Scene& s = team.scene(id);
  const double t = in.t;
  TakerStep out;
  out.intent = intent_of(hold_goal(s), ActionKind::Stop);
  out.plan = in.plan;
  out.taker = in.taker;
  RestartKick& kick = out.taker.kick;
  MotionGoal& goal = out.intent.goal;
  const auto send = [&]() {
    if (goal.kick) kick = send_restart_kick(kick, t, goal, s.self.theta);
  };
  if (!kick.kicked && kick.pending) {
    if (ball_left(s)) {
      kick = confirm_restart_kick(kick);
      out.confirmed = kick.sent();
    } else if (t - kick.t_sent > p.kick.confirm_time) {
      kick.pending = false;  // it did not go (out of reach, not lined up): approach again
    } else {
      // Stand and keep the kicker armed: driving on after a ball a latency late would
      // touch it a second time.
      goal = kick.goal;
      goal.target = s.self.pos;
      goal.velocity_mode = false;
      out.intent.action = kick_action(out.plan);
      return out;
    }
  }
  if (kick.kicked) {
    // Kicked: back off the ball (no second touch) until it is in play.
    goal.handler_on = false;
    out.intent.action = kick_action(out.plan);
    return out;
  }
  if (t - g.t_start < p.set_play.taker_wait) {
    const V2 assist = taker_aim_uses_assist(sp) ? team.assist.get() : V2(V2::Zero());
    const strategy::RobotPose pose = taker_pose(sp.ball, taker_aim(sp, s, assist), p);
    goal.target = pose.pos;
    goal.heading = pose.heading;
    goal.handler_on = false;
    goal = avoid_ball(goal, sp.ball, s.self.pos, p);
    out.intent.action = ActionKind::SetPlayPosition;
    return out;
  }
  if (sp.kind == RefboxCommandKind::Penalty) {
    // A penalty is direct: shoot.
    goal = aim_and_kick(s, goal_view(s, s.ball.valid ? s.ball.pos : sp.ball).aim,
                        p.kick.shoot_speed, 0.0);
    out.intent.action = ActionKind::Shoot;
    send();
    return out;
  }
  // Indirect: pass or push-pass to a team-mate (the corner play for an own corner).
  const bool corner = sp.kind == RefboxCommandKind::Corner;
  const int mate = restart_mate(team, s);
  if (mate == 0) {
    // Nobody to pass to: kick it forward along the touch line.
    goal = aim_and_kick(s, s.opp_goal(), p.kick.pass_speed_min, 0.0);
    out.intent.action = ActionKind::Pass;
    send();
    return out;
  }
  const RobotTrack& m = s.mates[mate - 1];
  const RobotTrack anchor = push_anchor(m, out.plan, g, team.roles, team.set_pose);
  const V2 from = s.ball.valid ? s.ball.pos : sp.ball;
  TakerRankings& r = out.taker.rankings;
  if (in.evaluate || !r.valid || r.mate != mate) {
    r.push = plan_push(s, from, id, anchor, false);
    r.pass = pass_ranking(s, from, m);
    r.push_soft = soft_push_ranking(r.push.ranking);
    r.pass_soft = soft_pass_ranking(s, from, m);
    r.mate = mate;
    r.valid = true;
  }
  const PushPlan& push = r.push;
  RestartKickChoice decision;
  if (!corner) {
    decision = restart_push_or_pass(r.ranks(), in.selector, p.set_play);
  } else {
    // The corner play, decided once: before START, or now. What follows depends on the decision
    // alone (the team agent imposes it on the taker's selector), whatever pinned it.
    const CornerDecision d =
        in.corner_decision.made()
            ? in.corner_decision
            : decide_corner_play(t, false, r.ranks(), in.corner_strategy, in.selector, p.set_play,
                                 in.corner_hook,
                                 corner_features({s, from, m.pos, anchor.pos, mate, r.push,
                                                  r.push_soft, r.pass, r.pass_soft}));
    if (!in.corner_decision.made()) out.corner_decision = d;
    decision = {d.chosen == Skill::Push, false, out.corner_decision ? d.selection : std::nullopt};
  }
  out.decision = decision;
  out.corner = corner;
  out.intent.selected = decision.selected;
  out.intent.choice = decision.choice;
  TeamPlan& plan = out.plan;
  if (decision.push) {
    // The pusher's POI: the push mu-field's, or (forced, nothing ranked) the middle of the range.
    V2 poi = push.poi, target = push.target;
    if (!push.found) {
      target = push_target(s, anchor.pos, mate);
      poi = anchor.pos + (target - anchor.pos).normalized() * planned_poi_distance(p.push);
    }
    const bool hard_ok = !push.found || push.ranking.failed == strategy::PushHardCondition::None;
    // A corner's push play is tried whatever its hard conditions say once decided (as the
    // forced push always was): it is the play the benchmark compares with ball handling.
    const bool committed = corner;
    if (plan.kind != TeamPlan::Kind::Push)
      plan = push_plan(id, mate, from, poi, target, anchor.pos, committed);
    plan.push.planned_poi = poi;
    plan.push.target = target;
    const bool late = t - g.t_start >= p.push.ready_timeout;
    const bool ready = pusher_ready(plan.push, team.scene(mate), from, poi, target) || late;
    const double speed = kick_speed_for((poi - from).norm(), p.push.arrival_speed, s.bdf,
                                        p.kick.pass_speed_min, p.kick.pass_speed_max);
    goal = aim_and_kick(s, poi, speed, 0.0);
    const bool release = in.must_release;
    if (goal.kick && !release && !push_pass_aimed(s, team.wm[id - 1].self_omega(), poi))
      goal.kick = false;
    if (!release && !(ready && (hard_ok || committed || late))) goal.kick = false;
    out.intent.action = ActionKind::PassForPush;
  } else {
    if (plan.kind != TeamPlan::Kind::Receive)
      plan = receive_plan(id, mate, team.scene(mate).self.pos);
    const double d = (m.pos - from).norm();
    goal = aim_and_kick(s, m.pos, pass_kick_speed(s, d), 0.0);
    out.intent.action = ActionKind::Pass;
  }
  send();
  return out;
}

// ---- the part ----------------------------------------------------------------------------------

void RestartTaker::reset(const PhaseEvent& e) {
  if (e.change == PhaseChange::SetPieceGiven) s_ = reset_on_set_piece(s_);
}

void RestartTaker::choose(const TeamView& team) {
  if (team.game.phase == Phase::Positioning && s_.id == 0 && team.game.set_piece.ours)
    s_.id = choose_taker(team.game.set_piece.ball, team.scenes, team.active,
                         team.p.roles.goalkeeper_id);
}

std::optional<SentKick> RestartTaker::on_in_play(double t, bool ours) {
  std::optional<SentKick> went;
  if (s_.kick.pending) {  // in play: the kick went
    s_.kick = confirm_restart_kick(s_.kick);
    went = s_.kick.sent();
  }
  if (ours && s_.id != 0) lock_ = lock_taker(s_.id, t, *p_);
  return went;
}

void RestartTaker::watch_lock(const TeamView& team, double t, const Scene& coordinator_view) {
  if (lock_.id == 0) return;
  const WorldModel& wm = team.wm[lock_.id - 1];
  const std::optional<int> holder = wm.teammate_with_ball();
  const bool other_has = coordinator_view.ball.valid && holder && *holder != lock_.id;
  lock_ = release_lock(lock_, t, other_has, wm.intercepted_by_opponent());
}

PartTick<TakerStep> RestartTaker::tick(const TeamView& team, const Inputs& in) {
  PartTick<TakerStep> out;
  out.intent = taker_step(team, {in.t, in.plan, s_, in.evaluate, in.corner_strategy,
                                 in.corner_decision, in.selector, in.must_release, in.corner_hook});
  s_ = out.intent.taker;
  out.diag.robot = s_.id;
  if (out.intent.decision) out.diag.decided = out.intent.decision->push ? "push" : "pass";
  if (out.intent.confirmed) {
    out.status = PartStatus::Passed;
    out.diag.reason = "kick_seen";
  }
  return out;
}

}  // namespace mslsim::agents
