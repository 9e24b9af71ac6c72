// The team (thesis §2.2.2): five worldmodels, one role assignment, and the parts that decide,
// ordered here once per strategy tick: the game phase (agents/game_phase.h), the roles
// (team_roles.h), the set-play poses with the corner receiver's spot (set_plays.h,
// corner_receiver.h), each robot's part (restart_taker.h, team_plan.h, attacker_main.h,
// role_behaviours.h), the rules kept over all five (rule_keeping.h), and the motion.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "agents/agents.h"
#include "agents/attacker_main.h"
#include "agents/ball_actions.h"
#include "agents/corner_receiver.h"
#include "agents/deliberation.h"
#include "agents/game_phase.h"
#include "agents/housing.h"
#include "agents/restart_taker.h"
#include "agents/role_behaviours.h"
#include "agents/rule_keeping.h"
#include "agents/team_plan.h"
#include "agents/team_controller.h"
#include "agents/team_roles.h"
#include "agents/team_view.h"
#include "messages/seed_mix.h"

namespace mslsim::agents {

struct TeamAgent::Impl {
  Team team;
  AgentParams p;
  FieldGeometry field;
  TeamFrame frame;
  std::mt19937_64 rng;  // team communication's packet loss

  // Each robot's own view: its worldmodel, when it was last seen, its scene of this tick.
  std::array<WorldModel, kRobotsPerTeam> wm;
  std::array<double, kRobotsPerTeam> last_obs{};
  std::array<bool, kRobotsPerTeam> active{};
  std::array<Scene, kRobotsPerTeam> scene;
  RoleAssignment roles;
  std::array<SkillSelector, kRobotsPerTeam> selector;
  // What the team shows and sends.
  std::array<RobotStatus, kRobotsPerTeam> status{};
  std::array<DriveCommand, kRobotsPerTeam> cmd{};
  std::vector<DecisionEvent> events;
  std::vector<PushPlanEvent> push_plans;
  // The layers' clocks (agents.rates.*).
  double next_share = 0.0, next_strategy = 0.0, next_eval = 0.0;
  double last_strategy = -1.0;  // the previous strategy tick's time (none yet: -1)
  bool started = false;
  bool evaluate_now = false;
  DeliberationGate gate;  // when the deliberative layer runs (agents/deliberation.h)

  // The parts' states.
  GamePhase game;
  RestartTakerState taker;
  TeamPlan plan;
  CornerPlay corner;
  CornerChooser corner_chooser;  // auto's corner play of one's own (set_corner_chooser), if any
  CornerHook corner_hook;        // the same on the decision as made here
  CornerDecisionRecord corner_record(const CornerDecision& d) const;  // global frame
  std::shared_ptr<TeamController> controller;  // a team's control of one's own, if any
  AttackerMainState attacker;
  std::array<KeeperSave, kRobotsPerTeam> keeper{};
  std::array<BallHandlingClock, kRobotsPerTeam> ball_clock{};
  RetouchLock lock;
  DefensiveSwitch defensive;
  std::array<double, kRobotsPerTeam> kicked_at{kLongAgo, kLongAgo, kLongAgo, kLongAgo,
                                               kLongAgo};  // s: last kick command
  AssistSpot assist;
  std::array<strategy::RobotPose, kRobotsPerTeam> set_pose{};  // this tick's set-play poses
  std::array<RobotIntent, kRobotsPerTeam> intent{};
  std::vector<strategy::Circle> zone_obstacles;  // scratch: obstacles plus the set-piece zone
  const TeamView view{p, field, scene, wm, active, roles.roles(), set_pose, game, assist};

  Impl(Team t, const AgentParams& params, const FieldGeometry& f, std::uint64_t seed)
      : team(t),
        p(params),
        field(f),
        frame(t),
        rng(seed ^ team_key(t)),
        roles(params.roles),
        gate(params.rates.deliberation) {
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      wm[i] = WorldModel(t, i + 1, params.worldmodel, params.model, params.robot);
      selector[i] = SkillSelector(params.skill_selector);
      last_obs[i] = -std::numeric_limits<double>::infinity();
      scene[i].opponents.reserve(2 * kRobotsPerTeam);
      scene[i].obstacles.reserve(kMaxOpponentTracks + kRobotsPerTeam);
      scene[i].obstacle_vel.reserve(kMaxOpponentTracks + kRobotsPerTeam);
    }
    assist.reserve(2 * kRobotsPerTeam);
    events.reserve(4 * kRobotsPerTeam);
    push_plans.reserve(kRobotsPerTeam);
    zone_obstacles.reserve(2 * kRobotsPerTeam + 1);
  }

  double uniform() { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

  void emit(DecisionEvent::Kind kind, double t, int id, std::string_view from, std::string_view to,
            const SkillChoice* choice) {
    events.push_back({.kind = kind,
                      .t = t,
                      .id = id,
                      .from = from,
                      .to = to,
                      .has_rankings = choice != nullptr,
                      .rankings = choice ? choice->rankings : SkillValues{},
                      .weighted = choice ? choice->weighted : SkillValues{}});
  }

  // ---- refbox ----------------------------------------------------------------------------
  void on_refbox(const RefboxCommand& c) {
    const PhaseStep step = apply_refbox(game, c, team, frame);
    switch (step.change) {
      case PhaseChange::Stopped:
      case PhaseChange::Halted: plan = {}; break;
      case PhaseChange::Started:
        // START puts a ball knocked during positioning back on its spot: what the robots saw
        // of it before is stale (and would look like "moved 0.5 m" to the passive team).
        for (auto& w : wm) w.ball_placed(c.t, game.set_piece.ball);
        break;
      case PhaseChange::Resumed: break;
      case PhaseChange::SetPieceGiven:
        // Each part resets itself (agents/restart_taker.h, corner_receiver.h, attacker_main.h).
        taker = reset_on_set_piece(taker);
        plan = {};
        corner = reset_on_set_piece(corner, step.next.our_corner(), c.t);
        attacker = reset_on_set_piece(attacker);
        for (auto& s : selector) s.reset();
        break;
    }
    game = step.next;
  }

  // A kick of the plan's passer counts (one mechanism for restart and normal-play kicks): the
  // plan is shot, the team's filters hear of it.
  void on_kick(const SentKick& k, double now) {
    plan = plan_shot(plan, k);
    for (auto& w : wm) {
      w.clear_intercepted();
      if (k.restart_filters)
        w.ball_kicked(k.t, now);  // the ball the filters held still is moving now
    }
  }

  // ---- one strategy tick ----------------------------------------------------------------
  // The reactive layer alone between strategy ticks and, on_events, at those without new
  // information; else a deliberation (docs/design.md §1, agents/deliberation.h).
  std::array<DriveCommand, kRobotsPerTeam> tick(double t) {
    events.clear();
    push_plans.clear();
    if (started && (t + 1e-12 < next_strategy || !gate.due(t))) {
      motion_tick(t);
      return cmd;
    }
    const PlanMark before = mark();
    deliberate(t);
    double next_timer = next_share;
    std::uint8_t kicking = 0;
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      if (active[i]) next_timer = std::min(next_timer, last_obs[i] + p.worldmodel.robot_timeout);
      if (kicked_at[i] == t) kicking = static_cast<std::uint8_t>(kicking | (1u << i));
    }
    gate.deliberated({.plan_changed = mark() != before,
                      .decided = !events.empty(),
                      .pushed = !push_plans.empty(),
                      .kicking = kicking},
                     next_timer);
    return cmd;
  }

  PlanMark mark() const { return plan_mark(plan, game, taker.id, lock.id, corner.decision.made()); }

  std::array<DriveCommand, kRobotsPerTeam> deliberate(double t) {
    started = true;
    next_strategy = t + 1.0 / p.rates.strategy_hz;
    // How long this tick's commands hold: the spacing of the strategy ticks so far (the match
    // tick caps agents.rates.strategy_hz).
    const double command_period =
        std::max(1.0 / p.rates.strategy_hz, last_strategy >= 0.0 ? t - last_strategy : 0.0);
    last_strategy = t;

    // Team communication at the worldmodel rate, through a lossy channel.
    if (t >= next_share) {
      next_share = t + 1.0 / p.rates.worldmodel_hz;
      share_packets(wm, active, t, [&] { return uniform() < p.worldmodel.packet_loss; });
    }
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      active[i] = t - last_obs[i] <= p.worldmodel.robot_timeout;
      if (!active[i]) continue;
      wm[i].update(t);
      build_scene(scene[i], wm[i], t, p, field);
      scene[i].command_period = command_period;
    }
    int coordinator = 0;
    for (int i = kRobotsPerTeam; i >= 1; --i)
      if (active[i - 1]) coordinator = i;
    if (coordinator == 0) {
      for (int i = 0; i < kRobotsPerTeam; ++i) set_inactive(t, i);
      return cmd;
    }
    const Scene& coordinator_view = scene[coordinator - 1];

    update_phase(t, coordinator_view);
    const bool evaluate = t >= next_eval;
    if (evaluate) {
      next_eval = t + 1.0 / p.rates.evaluation_hz;
      assist.refresh(coordinator_view);
    }
    assign_roles(t, coordinator_view);
    evaluate_now = evaluate;
    if (game.set_play()) plan_set_play_poses(t);

    for (int i = 0; i < kRobotsPerTeam; ++i)
      if (active[i]) act(t, i + 1, evaluate);
    const AreaMoves moves = keep_penalty_area(intent, view, taker.id);
    for (int i = 0; i < kRobotsPerTeam; ++i)
      if (moves[i]) intent[i] = walk_to(intent[i], *moves[i]);
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      if (!active[i]) {
        set_inactive(t, i);
        continue;
      }
      drive_robot(t, i + 1);
    }
    return cmd;
  }

  void update_phase(double t, const Scene& coordinator_view) {
    const SetPiece& sp = game.set_piece;
    if (game.phase == Phase::Positioning && taker.id == 0 && sp.ours)
      taker.id = choose_taker(sp.ball, scene, active, p.roles.goalkeeper_id);
    if (game.phase == Phase::Restart) {
      const RestartWatch w =
          watch_restart(game, most_certain_own_ball(scene, active), t, p.set_play);
      game.live_ball = w.live_ball;
      if (w.in_play) {
        game.phase = Phase::Play;
        if (taker.kick.pending) {  // in play: the kick went
          taker.kick = confirm_restart_kick(taker.kick);
          on_kick(taker.kick.sent(), t);
        }
        if (sp.ours && taker.id != 0) lock = lock_taker(taker.id, t, p.set_play);
      }
    }
    if (lock.id != 0) {
      const std::optional<int> holder = wm[lock.id - 1].teammate_with_ball();
      const bool other_has = coordinator_view.ball.valid && holder && *holder != lock.id;
      lock = release_lock(lock, t, other_has, wm[lock.id - 1].intercepted_by_opponent());
    }
  }

  void assign_roles(double t, const Scene& coordinator_view) {
    const TeamRoleInputs in = team_role_inputs(
        view, {t, coordinator_view, taker.id, lock.id, plan, kicked_at, corner.receiver, defensive},
        roles);
    defensive = in.defensive;
    const RoleTable before = roles.roles();
    const RoleTable& now = roles.assign(in.in);
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      if (before[i] == now[i]) continue;
      emit(DecisionEvent::Kind::Role, t, i + 1, before[i] ? to_string(*before[i]) : "",
           now[i] ? to_string(*now[i]) : "", nullptr);
      if (now[i] != Role::AttackerMain) selector[i].reset();
    }
  }

  // Every robot's set-play pose for this tick (agents/set_plays.h); the corner receiver takes
  // its own spot (agents/corner_receiver.h) before they are separated, once a setup decision of
  // the corner play is due, after it (agents/corner_decision.h).
  void plan_set_play_poses(double t) {
    SetPiece live = game.set_piece;
    live.ball = game.live_ball;
    const int tk = taker.id;
    TeamSetPlay poses = team_set_play_poses(live, roles.roles(), active, tk, scene, assist);
    for (int k = 0; k < poses.n; ++k) {
      const int i = poses.order[k];
      if (!game.our_corner() || roles.roles()[i] != Role::AttackerAssist) continue;
      const Scene* taker_view = tk == 0 ? nullptr : active[tk - 1] ? &scene[tk - 1] : &scene[i];
      if (p.set_play.corner_decide == CornerDecide::Setup && game.phase == Phase::Positioning &&
          !corner.decision.made() && tk != 0 && active[tk - 1] &&
          t - corner.t_given >= p.set_play.corner_decide_delay)
        decide_at_setup(t, scene[i], scene[tk - 1], poses.poses[i].pos);
      corner.receiver = corner_receiver_spot(
          corner.receiver,
          {scene[i], game.set_piece, poses.poses[i].pos,
           corner_positioning(p.set_play.corner_decide, corner.decision),
           evaluate_now && game.phase == Phase::Positioning, taker_view, taker.id, game.live_ball});
      poses.poses[i].pos = corner.receiver.spot;
    }
    const auto separated = separate_set_play_poses(poses, roles.roles(), tk, live, p, field);
    for (int k = 0; k < poses.n; ++k) set_pose[poses.order[k]] = separated[poses.order[k]];
  }

  // The corner play decided before START, from the rankings each play would have from its own
  // spot as the taker sees them.
  void decide_at_setup(double t, const Scene& receiver, const Scene& taker_view,
                       const V2& nominal) {
    const SetupRanks r =
        corner_setup_ranks(receiver, taker_view, taker.id, game.set_piece, nominal, game.live_ball);
    corner.decision =
        decide_corner_play(t, true, r.ranks, corner.strategy, selector[taker.id - 1], p.set_play);
    corner.decision.spot_push = r.spot_push;
    corner.decision.spot_pass = r.spot_pass;
    corner.decision.features =
        corner_features({taker_view, game.live_ball, r.spot_pass, r.spot_push, receiver.self_id,
                         r.push, r.ranks.push_soft, r.ranks.pass, r.ranks.pass_soft});
    // A chooser of one's own sees the decision with its spots and features.
    if (corner.strategy == CornerStrategy::Auto && corner_hook)
      corner.decision.chosen =
          corner_hook(corner.decision) == Skill::Push ? Skill::Push : Skill::Pass;
    selector[taker.id - 1].force(corner.decision.chosen);
  }

  // ---- per robot --------------------------------------------------------------------------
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
      in = id == taker.id ? taker_intent(t, evaluate)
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

  // At the set-play pose: before START (and for the passive team until the ball is in play)
  // with the handler off and the taker going round the ball to its place; after START of an
  // own set piece, the taker's team-mates hold their spots. A corner pusher pre-orients.
  RobotIntent at_set_play_pose(int id, Role role, bool positioning) const {
    const Scene& s = scene[id - 1];
    RobotIntent in =
        intent_of(hold_goal(s),
                  role == Role::Goalkeeper ? ActionKind::KeeperCover : ActionKind::SetPlayPosition);
    in.goal.target = set_pose[id - 1].pos;
    in.goal.heading = set_pose[id - 1].heading;
    if (positioning) {
      in.goal.handler_on = false;
      if (id == taker.id)
        in.goal = approach_placed_ball(in.goal, game.set_piece.ball, s.self.pos, p);
    }
    if (const auto g =
            corner_preorient(s, in.goal, game.set_piece, role,
                             corner_positioning(p.set_play.corner_decide, corner.decision),
                             corner.receiver.for_push)) {
      in.goal = *g;
      in.action = ActionKind::PreOrient;
    }
    return in;
  }

  RobotIntent taker_intent(double t, bool evaluate) {
    const int id = taker.id;
    const TakerStep st = taker_step(
        view, {t, plan, taker, evaluate, corner.strategy, corner.decision, selector[id - 1],
               must_release(ball_clock[id - 1], t, p.kick), &corner_hook});
    plan = st.plan;
    taker = st.taker;
    if (st.confirmed) on_kick(*st.confirmed, t);
    if (st.corner_decision) {
      corner.decision = *st.corner_decision;
      selector[id - 1].force(corner.decision.chosen);
    }
    if (st.decision) corner.active = st.corner;
    return st.intent;
  }

  RobotIntent plan_intent(int id) {
    const PlanStep st =
        plan_step(plan, scene[id - 1], wm[id - 1].intercepted_by_opponent(), assist);
    plan = st.plan;
    if (st.received && shoots_after_reception(corner.active, corner.decision))
      attacker.must_shoot = id;
    return st.intent;
  }

  RobotIntent attacker_intent(double t, int id, bool evaluate) {
    AttackerStep st = attacker_main_step(view,
                                         {t, id, plan, selector[id - 1], status[id - 1].action,
                                          evaluate, ball_clock[id - 1], lock.id},
                                         std::move(attacker));
    plan = st.plan;
    attacker = std::move(st.state);
    if (st.kick) on_kick(*st.kick, t);
    return st.intent;
  }

  // The role behaviours in normal play.
  RobotIntent role_intent(double t, int id, Role role, bool evaluate) {
    const Scene& s = scene[id - 1];
    if (role == Role::AttackerMain) return attacker_intent(t, id, evaluate);
    if (role != Role::Goalkeeper) {
      const BehaviourStep b = field_role_step(role, s, assist);
      return intent_of(b.goal, b.action);
    }
    const KeeperStep k = keeper_step(s, keeper[id - 1], status[id - 1].action, t);
    keeper[id - 1] = k.save;
    return intent_of(k.step.goal, k.step.action);
  }

  // ---- motion ------------------------------------------------------------------------------
  // Between strategy ticks (agents.rates.strategy_hz below the match tick): the motion layer
  // alone, at every tick, drives each robot's held goal from its own pose brought to now
  // (thesis §2.2.1: motion runs faster than the decisions it executes).
  void motion_tick(double t) {
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      if (!status[i].active || intent[i].stop) continue;
      wm[i].advance_self(t);
      scene[i].self = {wm[i].self_pos(), wm[i].self_vel(), wm[i].self_theta(), wm[i].has_ball()};
      cmd[i] = motion_command(i + 1);
    }
  }

  void drive_robot(double t, int id) {
    const RobotIntent& in = intent[id - 1];
    if (is_push_action(in.action) && !is_push_action(status[id - 1].action) && in.push_plan)
      push_plans.push_back(push_plan_event(t, id, in.action, *in.push_plan));
    if (in.stop) {
      finish(t, id, in.action, nullptr, DriveCommand{});
      return;
    }
    finish(t, id, in.action, in.choice ? &*in.choice : nullptr, motion_command(id));
  }

  // The motion layer for robot id: its intent's goal to a drive command, and the status target.
  DriveCommand motion_command(int id) {
    const int i = id - 1;
    const RobotIntent& in = intent[i];
    const Scene& s = scene[i];
    MotionGoal goal = in.goal;
    goal.target = goal_area_target(goal, field, p.motion);
    // While positioning, the zone round the placed ball is an obstacle too (the taker's aside).
    std::span<const strategy::Circle> obstacles = s.obstacles;
    if (positions_for_set_piece(in.action, game.phase)) {
      zone_obstacles.assign(s.obstacles.begin(), s.obstacles.end());
      if (id != taker.id)
        zone_obstacles.push_back(
            set_piece_zone(game.live_ball, keep_distance(game.set_piece, p.set_play), p));
      obstacles = zone_obstacles;
    }
    const DriveCommand c = drive(goal, s.self, obstacles, p.motion, p.robot, field, s.obstacle_vel);
    status[i].target =
        frame.to_global(goal.velocity_mode ? V2(s.self.pos + goal.velocity) : goal.target);
    status[i].target_heading = frame.heading_to_global(goal.heading);
    return c;
  }

  // A push's plan in the global frame (the log's push_plan): phi_s turns with the frame.
  PushPlanEvent push_plan_event(double t, int id, ActionKind action,
                                const PlannedPush& planned) const {
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    double phi = frame.flipped() ? planned.phi_s + std::numbers::pi : planned.phi_s;
    phi = std::fmod(phi, kTwoPi);
    if (phi < 0.0) phi += kTwoPi;
    return {.t = t,
            .id = id,
            .action = action,
            .poi = frame.to_global(planned.poi),
            .phi_s = phi,
            .target = frame.to_global(planned.target),
            .v1 = frame.to_global(planned.v1),
            .vr = frame.to_global(planned.vr),
            .v2 = frame.to_global(planned.v2),
            .t_ball_to_poi = planned.t_ball_to_poi,
            .face = housing_face(planned.surface)};
  }

  void finish(double t, int id, ActionKind action, const SkillChoice* choice,
              const DriveCommand& c) {
    const int i = id - 1;
    if (status[i].action != action || (choice && choice->changed))
      emit(DecisionEvent::Kind::Action, t, id, to_string(status[i].action), to_string(action),
           choice);
    status[i].active = true;
    status[i].role = roles.roles()[i];
    status[i].action = action;
    status[i].skill = selector[i].current();
    cmd[i] = c;
  }

  void set_inactive(double t, int i) {
    if (status[i].role)
      emit(DecisionEvent::Kind::Role, t, i + 1, to_string(*status[i].role), "", nullptr);
    status[i] = {};
    cmd[i] = {};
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
  impl_->wm[obs.id - 1].on_observation(obs);
  impl_->last_obs[obs.id - 1] = std::max(impl_->last_obs[obs.id - 1], obs.t_capture);
}

std::array<DriveCommand, kRobotsPerTeam> TeamAgent::tick(double t) {
  if (impl_->controller) return impl_->controller->tick(t);
  return impl_->tick(t);
}

RobotStatus TeamAgent::status(int id) const {
  if (id < 1 || id > kRobotsPerTeam) return {};
  return impl_->status[id - 1];
}

std::span<const DecisionEvent> TeamAgent::decisions() const { return impl_->events; }
std::span<const PushPlanEvent> TeamAgent::push_plans() const { return impl_->push_plans; }

void TeamAgent::set_corner_strategy(CornerStrategy s) { impl_->corner.strategy = s; }
std::optional<Skill> TeamAgent::corner_choice() const {
  const CornerDecision& d = impl_->corner.decision;
  return d.made() ? std::optional<Skill>(d.chosen) : std::nullopt;
}

void TeamAgent::set_controller(std::shared_ptr<TeamController> controller) {
  impl_->controller = std::move(controller);
}

void TeamAgent::set_corner_chooser(CornerChooser chooser) {
  Impl& m = *impl_;
  m.corner_chooser = std::move(chooser);
  m.corner_hook = nullptr;
  if (m.corner_chooser)  // Impl stays where it is for the agent's life (it moves by its pointer)
    m.corner_hook = [&m](const CornerDecision& d) { return m.corner_chooser(m.corner_record(d)); };
}

std::optional<CornerDecisionRecord> TeamAgent::corner_decision() const {
  const CornerDecision& d = impl_->corner.decision;
  if (!d.made()) return std::nullopt;
  return impl_->corner_record(d);
}

CornerDecisionRecord TeamAgent::Impl::corner_record(const CornerDecision& d) const {
  const Impl& m = *this;
  CornerDecisionRecord r;
  r.t = d.t;
  r.at_setup = d.at_setup;
  r.chosen = d.chosen;
  r.free_choice = d.free_choice;
  r.push_rank = d.ranks.push;
  r.pass_rank = d.ranks.pass;
  r.push_soft = d.ranks.push_soft;
  r.pass_soft = d.ranks.pass_soft;
  r.failed = d.ranks.failed;
  r.features = d.features;
  if (d.at_setup) {
    r.spot_push = m.frame.to_global(d.spot_push);
    r.spot_pass = m.frame.to_global(d.spot_pass);
  }
  return r;
}

TeamBelief TeamAgent::belief() const {
  const Impl& m = *impl_;
  TeamBelief b;
  const WorldModel* surest = nullptr;
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const WorldModel& wm = m.wm[k];
    if (!m.active[k] || !wm.self_valid()) continue;
    TeamBelief::Robot r;
    r.id = i + 1;
    r.pos = {wm.self_pos().x(), wm.self_pos().y()};
    r.vel = {wm.self_vel().x(), wm.self_vel().y()};
    r.theta = wm.self_theta();
    r.omega = wm.self_omega();
    const V2 target = m.frame.point(m.status[k].target);
    r.target = {target.x(), target.y()};
    r.target_heading = m.frame.heading(m.status[k].target_heading);
    r.action = m.status[k].action;
    r.has_ball = wm.has_ball();
    b.robots.push_back(r);
    if (wm.ball().valid && (!surest || wm.ball().sigma < surest->ball().sigma)) surest = &wm;
  }
  if (surest) {
    const BallBelief& ball = surest->ball();
    b.ball = TeamBelief::Ball{
        {ball.pos.x(), ball.pos.y()}, {ball.vel.x(), ball.vel.y()}, ball.z, ball.sigma, ball.age};
    for (const auto& o : surest->opponents())
      if (o.valid) b.opponents.push_back({{o.pos.x(), o.pos.y()}, {o.vel.x(), o.vel.y()}});
  }
  return b;
}

std::optional<double> TeamAgent::bdf_estimate(int id) const {
  if (id < 1 || id > kRobotsPerTeam) return std::nullopt;
  return impl_->wm[id - 1].bdf_estimate();
}

}  // namespace mslsim::agents
