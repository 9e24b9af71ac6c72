// The team (thesis §2.2.2): its senses (team_sensing.h), one role assignment, and its parts
// (agents/part.h) ordered once per strategy tick over the TeamView: the game phase and the restart
// taker, the roles (team_roles.h), the set-play poses with the corner play's receiver, each
// robot's part (the taker, the plan, the attacker main, the role behaviours, the goalkeeper), the
// rules kept over all five (rule_keeping.h), the motion. The agent never writes into a part.
#include <algorithm>
#include <vector>

#include "agents/agents.h"
#include "agents/attacker_main.h"
#include "agents/ball_actions.h"
#include "agents/corner_play.h"
#include "agents/deliberation.h"
#include "agents/game_phase.h"
#include "agents/restart_taker.h"
#include "agents/role_behaviours.h"
#include "agents/rule_keeping.h"
#include "agents/set_play_intent.h"
#include "agents/team_belief.h"
#include "agents/team_controller.h"
#include "agents/team_motion.h"
#include "agents/team_plan.h"
#include "agents/team_roles.h"
#include "agents/team_sensing.h"
#include "agents/team_view.h"

namespace mslsim::agents {

struct TeamAgent::Impl {
  Team team;
  AgentParams p;
  FieldGeometry field;
  TeamFrame frame;
  // Each robot's own view: its worldmodel, whether it is in play, its scene of this tick.
  TeamSensing sensing;
  std::array<WorldModel, kRobotsPerTeam>& wm = sensing.wm;
  const std::array<bool, kRobotsPerTeam>& active = sensing.active;
  std::array<Scene, kRobotsPerTeam>& scene = sensing.scene;
  RoleAssignment roles;
  std::array<SkillSelector, kRobotsPerTeam> selector;
  std::vector<DecisionEvent> events;
  // The layers' clocks (agents.rates.*).
  double next_strategy = 0.0, next_eval = 0.0;
  double last_strategy = -1.0;  // the previous strategy tick's time (none yet: -1)
  bool started = false;
  DeliberationGate gate{p.rates.deliberation};  // when the deliberative layer runs

  // The team's representations: the game phase, the plan of a pass, the rules' clocks.
  GamePhase game;
  TeamPlan plan;
  std::array<BallHandlingClock, kRobotsPerTeam> ball_clock{};
  DefensiveSwitch defensive;
  std::array<double, kRobotsPerTeam> kicked_at{kLongAgo, kLongAgo, kLongAgo, kLongAgo,
                                               kLongAgo};  // s: last kick command
  AssistSpot assist;
  std::array<strategy::RobotPose, kRobotsPerTeam> set_pose{};  // this tick's set-play poses
  std::array<RobotIntent, kRobotsPerTeam> intent{};
  // The parts (agents/part.h), each owning its state, in the order of a strategy tick.
  RestartTaker taker{p.set_play};
  CornerPlayPart corner{p.set_play, frame, p.skill_selector.corner_model_fit.get()};
  AttackerMain attacker{p.skill_selector};
  Goalkeeper keeper{p.goalkeeper};
  TeamMotion motion{p, field, frame};
  std::shared_ptr<TeamController> controller;  // a team's control of one's own, if any
  const TeamView view{p, field, scene, wm, active, roles.roles(), set_pose, game, assist};

  Impl(Team t, const AgentParams& params, const FieldGeometry& f, std::uint64_t seed)
      : team(t), p(params), field(f), frame(t), sensing(t, p, field, seed), roles(params.roles) {
    for (auto& s : selector) s = SkillSelector(params.skill_selector);
    assist.reserve(2 * kRobotsPerTeam);
    events.reserve(4 * kRobotsPerTeam);
  }

  // ---- refbox: the phase changes, each part hears it and resets itself ----------------------
  void on_refbox(const RefboxCommand& c) {
    const PhaseStep step = apply_refbox(game, c, team, frame);
    const PhaseEvent e{step.change, step.next, c.t};
    // START puts a ball knocked during positioning back on its spot (a stale sight of it would
    // look like "moved 0.5 m" to the passive team).
    if (step.change == PhaseChange::Started) sensing.ball_placed(c.t, game.set_piece.ball);
    if (step.change != PhaseChange::Started && step.change != PhaseChange::Resumed) plan = {};
    taker.reset(e);
    corner.reset(e);
    attacker.reset(e);
    keeper.reset(e);
    if (step.change == PhaseChange::SetPieceGiven)
      for (auto& s : selector) s.reset();
    game = step.next;
  }

  // A kick of the plan's passer counts (one mechanism for restart and normal-play kicks): the
  // plan is shot, the team's filters hear of it.
  void on_kick(const SentKick& k, double now) {
    plan = plan_shot(plan, k);
    sensing.ball_kicked(k.t, now, k.restart_filters);
  }

  // ---- one strategy tick ----------------------------------------------------------------
  // The reactive layer alone between strategy ticks and, on_events, at those without new
  // information; else a deliberation (docs/design.md §1, agents/deliberation.h).
  std::array<DriveCommand, kRobotsPerTeam> tick(double t) {
    events.clear();
    motion.begin_tick();
    if (started && (t + 1e-12 < next_strategy || !gate.due(t))) {
      // A shot the reactive layer fired is a kick the deliberations see, as theirs.
      const std::uint8_t fired = motion.hold(t, wm, scene, intent, game, taker.id());
      for (int i = 0; i < kRobotsPerTeam; ++i)
        if ((fired >> i) & 1u) {
          kicked_at[i] = t;
          attacker.on_shot_fired(i + 1);
        }
      if (fired != 0) gate.news();
      return motion.commands();
    }
    const PlanMark before = mark();
    deliberate(t);
    gate.deliberated({.plan_changed = mark() != before,
                      .decided = !events.empty(),
                      .pushed = !motion.push_plans().empty(),
                      .kicking = kicking_mask(kicked_at, t)},
                     next_clock(t));
    return motion.commands();
  }

  // When a clock of the team is next due (s): its packets, a vision timeout, the evaluations,
  // the restart's and the corner's timers (agents/deliberation.h).
  double next_clock(double t) const {
    double next = std::min(next_eval, next_team_clock(sensing.next_share(), sensing.last_obs,
                                                      active, p.worldmodel.robot_timeout));
    if (game.phase == Phase::Restart)
      next = std::min(next, next_clock_after(t, game.t_start,
                                             {p.set_play.taker_wait, p.push.ready_timeout,
                                              p.set_play.kick_limit}));
    if (game.phase == Phase::Positioning && game.our_corner())
      next = std::min(
          next, next_clock_after(t, corner.state().t_given, {p.set_play.corner_decide_delay}));
    return next;
  }

  PlanMark mark() const {
    return plan_mark(plan, game, taker.id(), taker.locked(), corner.state().decision.made());
  }

  std::array<DriveCommand, kRobotsPerTeam> deliberate(double t) {
    started = true;
    next_strategy = t + 1.0 / p.rates.strategy_hz;
    // How long this tick's commands hold: the spacing of the strategy ticks so far (the match
    // tick caps agents.rates.strategy_hz).
    const double command_period =
        std::max(1.0 / p.rates.strategy_hz, last_strategy >= 0.0 ? t - last_strategy : 0.0);
    last_strategy = t;

    const int coordinator = sensing.update(t, command_period);
    if (coordinator == 0) {
      for (int i = 0; i < kRobotsPerTeam; ++i) motion.retire(t, i, events);
      return motion.commands();
    }
    const Scene& coordinator_view = scene[coordinator - 1];

    update_phase(t, coordinator_view);
    const bool evaluate = t >= next_eval;
    if (evaluate) {
      next_eval = t + 1.0 / p.rates.evaluation_hz;
      assist.refresh(coordinator_view);
    }
    assign_roles(t, coordinator_view);
    if (game.set_play()) plan_set_play_poses(t, evaluate);

    for (int i = 0; i < kRobotsPerTeam; ++i)
      if (active[i]) act(t, i + 1, evaluate);
    const AreaMoves moves = keep_penalty_area(intent, view, taker.id());
    for (int i = 0; i < kRobotsPerTeam; ++i)
      if (moves[i]) intent[i] = walk_to(intent[i], *moves[i]);
    motion.drive_team(t, intent, scene, active, game, taker.id(), roles.roles(), selector, events);
    return motion.commands();
  }

  // The restart's ball in play (agents/game_phase.h), the taker chosen, its kick and its lock.
  void update_phase(double t, const Scene& coordinator_view) {
    taker.choose(view);
    if (game.phase == Phase::Restart) {
      const RestartWatch w =
          watch_restart(game, most_certain_own_ball(scene, active), t, p.set_play);
      game.live_ball = w.live_ball;
      if (w.in_play) {
        game.phase = Phase::Play;
        if (const std::optional<SentKick> went = taker.on_in_play(t, game.set_piece.ours))
          on_kick(*went, t);
      }
    }
    taker.watch_lock(view, t, coordinator_view);
  }

  void assign_roles(double t, const Scene& coordinator_view) {
    const TeamRoleInputs in =
        team_role_inputs(view,
                         {t, coordinator_view, taker.id(), taker.locked(), plan, kicked_at,
                          corner.state().receiver, defensive},
                         roles);
    defensive = in.defensive;
    const RoleTable before = roles.roles();
    const RoleTable& now = roles.assign(in.in);
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      if (before[i] == now[i]) continue;
      events.push_back(decision_event(DecisionEvent::Kind::Role, t, i + 1,
                                      before[i] ? to_string(*before[i]) : "",
                                      now[i] ? to_string(*now[i]) : "", nullptr));
      if (now[i] != Role::AttackerMain) selector[i].reset();
    }
  }

  // Every robot's set-play pose for this tick (agents/set_plays.h); the corner receiver takes
  // its own spot (agents/corner_play.h) before they are separated, the play decided there when
  // a setup decision is due (the taker's selector then follows it).
  void plan_set_play_poses(double t, bool evaluate) {
    SetPiece live = game.set_piece;
    live.ball = game.live_ball;
    const int tk = taker.id();
    TeamSetPlay poses = team_set_play_poses(live, roles.roles(), active, tk, scene, assist);
    for (int k = 0; k < poses.n; ++k) {
      const int i = poses.order[k];
      if (!game.our_corner() || roles.roles()[i] != Role::AttackerAssist) continue;
      const PartTick<CornerSpot> c = corner.tick(
          view, {t, i + 1, poses.poses[i].pos, tk, evaluate, tk ? &selector[tk - 1] : nullptr});
      if (c.intent.decided) selector[tk - 1].force(corner.state().decision.chosen);
      poses.poses[i].pos = c.intent.spot;
    }
    const auto separated = separate_set_play_poses(poses, roles.roles(), tk, live, p, field);
    for (int k = 0; k < poses.n; ++k) set_pose[poses.order[k]] = separated[poses.order[k]];
  }

  // ---- per robot: which part decides ------------------------------------------------------
  void act(double t, int id, bool evaluate) {
    const int i = id - 1;
    const Scene& s = scene[i];
    const std::optional<Role> role = roles.roles()[i];
    ball_clock[i] = track_ball_handling(ball_clock[i], s.self, wm[i].self_omega(), t, p);
    RobotIntent& in = intent[i];
    if (!role) {
      in = intent_of(hold_goal(s), ActionKind::Idle);
    } else if (game.stopped()) {
      in = intent_of(hold_goal(s), ActionKind::Stop);
      in.goal.handler_on = false;
      in.stop = true;  // standing still: a zero command
      return;
    } else if (game.phase == Phase::Positioning ||
               (game.phase == Phase::Restart && !game.set_piece.ours)) {
      in = at_set_play_pose(id, *role, true);
    } else if (game.phase == Phase::Restart) {
      // The taker, its pass's receiver following the plan, the others at their spots.
      in = id == taker.id() ? taker_intent(t, evaluate)
           : plan.kind != TeamPlan::Kind::None && id == plan.receiver
               ? plan_intent(id)
               : at_set_play_pose(id, *role, false);
    } else if (plan.kind != TeamPlan::Kind::None && (id == plan.receiver || id == plan.passer)) {
      // The passer executes the pass it chose (the attacker main chose it; kept until kicked).
      in = id == plan.passer && !plan.shot ? attacker_intent(t, id, evaluate) : plan_intent(id);
    } else {
      in = role_intent(t, id, *role, evaluate);
    }
    if (game.phase == Phase::Play && role && *role != Role::Goalkeeper)
      in.goal.target = shot_lane_target(in.goal, in.action, s, wm[i].teammate_with_ball(), plan);
    if (in.goal.kick) kicked_at[i] = t;
    if (in.selected) selector[i].commit(in.choice);
  }

  RobotIntent at_set_play_pose(int id, Role role, bool positioning) const {
    return set_play_intent(view, id, role, positioning, taker.id(), corner.positioning(),
                           corner.state().receiver.for_push);
  }

  RobotIntent taker_intent(double t, bool evaluate) {
    const int id = taker.id();
    const PartTick<TakerStep> st = taker.tick(
        view, {t, plan, evaluate, corner.state().strategy, corner.state().decision,
               selector[id - 1], must_release(ball_clock[id - 1], t, p.kick), corner.hook()});
    plan = st.intent.plan;
    if (st.intent.confirmed) on_kick(*st.intent.confirmed, t);
    if (corner.on_taker(st.intent)) selector[id - 1].force(corner.state().decision.chosen);
    return st.intent.intent;
  }

  RobotIntent plan_intent(int id) {
    const PlanStep st =
        plan_step(plan, scene[id - 1], wm[id - 1].intercepted_by_opponent(), assist);
    plan = st.plan;
    if (st.received && corner.shoots_after_reception()) attacker.on_corner_reception(id);
    return st.intent;
  }

  RobotIntent attacker_intent(double t, int id, bool evaluate) {
    const PartTick<AttackerStep> st =
        attacker.tick(view, {t, id, plan, selector[id - 1], motion.status()[id - 1].action,
                             evaluate, ball_clock[id - 1], taker.locked()});
    plan = st.intent.plan;
    if (st.intent.kick) on_kick(*st.intent.kick, t);
    return st.intent.intent;
  }

  // The role behaviours in normal play.
  RobotIntent role_intent(double t, int id, Role role, bool evaluate) {
    const Scene& s = scene[id - 1];
    if (role == Role::AttackerMain) return attacker_intent(t, id, evaluate);
    const BehaviourStep b = role == Role::Goalkeeper
                                ? keeper.tick(s, motion.status()[id - 1].action, t).intent
                                : field_role_step(role, s, assist);
    return intent_of(b.goal, b.action);
  }
};

TeamAgent::TeamAgent(Team team, const AgentParams& params, const FieldGeometry& field,
                     std::uint64_t seed)
    : impl_(std::make_unique<Impl>(team, params, field, seed)) {}
TeamAgent::~TeamAgent() = default;
TeamAgent::TeamAgent(TeamAgent&&) noexcept = default;
TeamAgent& TeamAgent::operator=(TeamAgent&&) noexcept = default;

Team TeamAgent::team() const { return impl_->team; }

void TeamAgent::on_refbox(const RefboxCommand& command) {
  if (impl_->controller) return impl_->controller->on_refbox(command);
  impl_->gate.news();
  impl_->on_refbox(command);
}

void TeamAgent::on_observation(const Observation& obs) {
  if (obs.team != impl_->team || obs.id < 1 || obs.id > kRobotsPerTeam) return;
  if (impl_->controller) return impl_->controller->on_observation(obs);
  impl_->gate.news();
  impl_->sensing.on_observation(obs);
}

std::array<DriveCommand, kRobotsPerTeam> TeamAgent::tick(double t) {
  if (impl_->controller) return impl_->controller->tick(t);
  return impl_->tick(t);
}

RobotStatus TeamAgent::status(int id) const {
  if (id < 1 || id > kRobotsPerTeam) return {};
  return impl_->motion.status()[id - 1];
}

std::span<const DecisionEvent> TeamAgent::decisions() const { return impl_->events; }
std::span<const PushPlanEvent> TeamAgent::push_plans() const { return impl_->motion.push_plans(); }

void TeamAgent::set_corner_strategy(CornerStrategy s) { impl_->corner.set_strategy(s); }
std::optional<Skill> TeamAgent::corner_choice() const {
  const CornerDecision& d = impl_->corner.state().decision;
  return d.made() ? std::optional<Skill>(d.chosen) : std::nullopt;
}

void TeamAgent::set_controller(std::shared_ptr<TeamController> controller) {
  impl_->controller = std::move(controller);
}
void TeamAgent::set_corner_chooser(CornerChooser chooser) {
  impl_->corner.set_chooser(std::move(chooser));
}
std::optional<CornerDecisionRecord> TeamAgent::corner_decision() const {
  if (!impl_->corner.state().decision.made()) return std::nullopt;
  return impl_->corner.record();
}

TeamBelief TeamAgent::belief() const {
  return team_belief(impl_->wm, impl_->active, impl_->motion.status(), impl_->frame);
}
std::optional<double> TeamAgent::bdf_estimate(int id) const {
  if (id < 1 || id > kRobotsPerTeam) return std::nullopt;
  return impl_->wm[id - 1].bdf_estimate();
}

}  // namespace mslsim::agents
