// The team: five worldmodels, one role assignment, per-robot behaviours, and the set plays.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "agents/agents.h"
#include "agents/goal_area_rule.h"
#include "agents/housing.h"
#include "agents/motion.h"
#include "agents/penalty_area_rule.h"
#include "agents/push_play.h"
#include "agents/role_assignment.h"
#include "agents/role_behaviours.h"
#include "agents/scene.h"
#include "agents/set_plays.h"
#include "agents/shot_lane.h"
#include "agents/skill_rankings.h"
#include "agents/skill_selector.h"
#include "agents/world_model.h"

namespace mslsim::agents {

std::string_view to_string(ActionKind a) {
  switch (a) {
    case ActionKind::Idle: return "idle";
    case ActionKind::Stop: return "stop";
    case ActionKind::MoveTo: return "move_to";
    case ActionKind::SetPlayPosition: return "move_to_set_play";
    case ActionKind::InterceptBall: return "intercept_ball";
    case ActionKind::Receive: return "receive";
    case ActionKind::Shoot: return "turn_and_shoot";
    case ActionKind::Pass: return "pass";
    case ActionKind::PassForPush: return "push_pass";
    case ActionKind::Lob: return "lob_shot";
    case ActionKind::LobPass: return "lob_pass";
    case ActionKind::Dribble: return "dribble";
    case ActionKind::PreOrient: return "pre_orient";
    case ActionKind::PushStatic: return "push_static";
    case ActionKind::PushDynamic: return "push_dynamic";
    case ActionKind::KeeperCover: return "keeper_cover";
    case ActionKind::KeeperSave: return "keeper_save";
    case ActionKind::DefendBlock: return "defend_block";
    case ActionKind::DefendMark: return "defend_mark";
    case ActionKind::AssistPosition: return "assist_move_to";
  }
  return "?";
}

std::string_view role_name(const RobotStatus& s) { return s.role ? to_string(*s.role) : std::string_view{}; }

namespace {

double heading_to(const V2& from, const V2& to) { return std::atan2(to.y() - from.y(), to.x() - from.x()); }

enum class Phase : std::uint8_t {
  Play,         // ball in play (normal game)
  Stopped,      // STOP, GOAL, before a half: stand still
  Positioning,  // a set piece was given: move to the set-play poses
  Restart,      // START given, ball not yet in play
  Halted,       // half time, end of game
};

// A planned pass between two team-mates (shared through team communication).
struct TeamPlan {
  enum class Kind : std::uint8_t { None, Push, Receive } kind = Kind::None;
  int passer = 0;
  int receiver = 0;
  bool shot = false;
  double t_shot = 0.0;
  PushTask push;
  V2 spot = V2::Zero();  // the receiver's waiting spot
  // A lob pass: where along it the bounces have become low; the receiver waits until then.
  std::optional<V2> lob_catch;
};

// Kick speed so that a ball rolling with `bdf` still has `arrival` after `dist` (3.5), (3.6).
// Soft rankings that decide a restart when neither skill really ranks stay below this ...
constexpr double kFallbackScale = 1e-3;
// ... and a pass, the restart that is always possible, never ranks below this.
constexpr double kRestartPassFloor = kFallbackScale * 1e-3;

double kick_speed_for(double dist, double arrival, double bdf, double lo, double hi) {
  return std::clamp(std::sqrt(arrival * arrival - 2.0 * bdf * dist), lo, hi);
}

}  // namespace

struct TeamAgent::Impl {
  Team team;
  AgentParams p;
  FieldGeometry field;
  TeamFrame frame;
  std::mt19937_64 rng;

  std::array<WorldModel, kRobotsPerTeam> wm;
  std::array<double, kRobotsPerTeam> last_obs{};
  std::array<bool, kRobotsPerTeam> active{};
  std::array<Scene, kRobotsPerTeam> scene;
  RoleAssignment roles;
  std::array<SkillSelector, kRobotsPerTeam> selector;
  std::array<RobotStatus, kRobotsPerTeam> status{};
  std::array<DriveCommand, kRobotsPerTeam> cmd{};
  std::vector<DecisionEvent> events;

  double next_share = 0.0, next_strategy = 0.0, next_eval = 0.0;
  bool started = false;

  Phase phase = Phase::Play;
  SetPiece set_piece;
  double t_start = 0.0;
  int taker = 0;
  bool taker_kicked = false;  // the restart kick was seen leaving
  bool kick_pending = false;  // commanded, not seen leaving yet (vision is a latency late)
  double kick_sent = 0.0;
  MotionGoal kick_goal;       // the commanded kick, repeated while pending
  double kick_theta = 0.0;    // the taker's heading when it sent the kick (the pass's direction)
  int locked = 0;  // the restart taker, kept off the ball (double touch)
  bool defensive = false;          // defender assist 2 instead of the attacker assist
  double defensive_since = kLongAgo;  // s: when `defensive` last changed
  double locked_until = 0.0;

  TeamPlan plan;
  CornerStrategy corner_strategy = CornerStrategy::Auto;
  std::optional<Skill> corner_choice;
  bool corner_play = false;   // the current plan comes from an active corner
  int force_shoot = 0;        // a corner receiver that must turn and shoot (handle)

  // Cached evaluations (at agents.rates.evaluation_hz). The attacker assist's spot is evaluated
  // on the view of the evaluation tick, but only once something reads it (assist_now()).
  V2 assist = V2::Zero();
  Scene assist_view;
  bool assist_fresh = true;
  SkillValues cached_rankings{};
  int cached_for = 0;
  int best_pass_mate = 0, best_push_mate = 0;
  PushPlan cached_push;
  LobPass cached_lob;  // found: the flat lanes are blocked and the pass to best_pass_mate is lobbed

  std::array<strategy::RobotPose, kRobotsPerTeam> set_pose{};  // this tick's set-play poses
  V2 corner_spot_now = V2::Zero();  // the corner receiver's chosen spot
  V2 live_ball = V2::Zero();        // the placed ball where the team sees it before it is in play
  PushPlan taker_push;              // the restart taker's rankings, cached at evaluation_hz
  double taker_pass = 0.0;
  double taker_push_soft = 0.0, taker_pass_soft = 0.0;  // without hard conditions / lanes
  int taker_eval_mate = 0;
  bool taker_eval_valid = false;
  Scene role_view;                  // scratch: the coordinator's view with the ball made valid
  bool corner_spot_set = false;
  bool corner_spot_for_push = true;  // auto: the receiver stands where the push would rank
  bool evaluate_now = false;
  std::array<bool, kRobotsPerTeam> had_ball{};
  std::array<V2, kRobotsPerTeam> catch_pos{};  // the ball (at the mouth) where it was caught
  std::array<double, kRobotsPerTeam> still_since{};  // s: when the robot last moved or had no ball
  // s: when the receive / save test last held (agents.roles.action_hold), and the save's goal then.
  std::array<double, kRobotsPerTeam> receive_held{kLongAgo, kLongAgo, kLongAgo, kLongAgo, kLongAgo};
  std::array<double, kRobotsPerTeam> save_held{kLongAgo, kLongAgo, kLongAgo, kLongAgo, kLongAgo};
  std::array<MotionGoal, kRobotsPerTeam> save_goal{};
  std::array<double, kRobotsPerTeam> kicked_at{kLongAgo, kLongAgo, kLongAgo, kLongAgo, kLongAgo};  // s: last kick command
  std::vector<strategy::Circle> zone_obstacles;  // scratch: obstacles plus the set-piece zone

  // One robot's goal for this tick, between choosing it and driving it (the penalty-area rule
  // looks at all five first).
  struct Intent {
    MotionGoal goal;
    ActionKind action = ActionKind::Idle;
    SkillChoice made;
    bool has_choice = false;
    bool stop = false;  // standing still: a zero command
  };
  std::array<Intent, kRobotsPerTeam> intent{};

  Impl(Team t, const AgentParams& params, const FieldGeometry& f, std::uint64_t seed)
      : team(t), p(params), field(f), frame(t), rng(seed ^ (t == Team::Home ? 0x9E3779B97F4A7C15ULL : 0xC2B2AE3D27D4EB4FULL)),
        roles(params.roles) {
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      wm[i] = WorldModel(t, i + 1, params.worldmodel, params.model, params.robot);
      selector[i] = SkillSelector(params.skill_selector);
      last_obs[i] = -std::numeric_limits<double>::infinity();
      scene[i].opponents.reserve(2 * kRobotsPerTeam);
      scene[i].obstacles.reserve(kMaxOpponentTracks + kRobotsPerTeam);
      scene[i].obstacle_vel.reserve(kMaxOpponentTracks + kRobotsPerTeam);
    }
    assist_view.opponents.reserve(2 * kRobotsPerTeam);
    assist_view.obstacles.reserve(2 * kRobotsPerTeam);
    events.reserve(4 * kRobotsPerTeam);
    zone_obstacles.reserve(2 * kRobotsPerTeam + 1);
  }

  double uniform() { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

  const V2& assist_now() {
    if (!assist_fresh) {
      assist = assist_spot(assist_view);
      assist_fresh = true;
    }
    return assist;
  }

  void emit_action(double t, int id, ActionKind from, ActionKind to, const SkillChoice* choice) {
    DecisionEvent e;
    e.kind = DecisionEvent::Kind::Action;
    e.t = t;
    e.id = id;
    e.from = to_string(from);
    e.to = to_string(to);
    if (choice) {
      e.has_rankings = true;
      e.rankings = choice->rankings;
      e.weighted = choice->weighted;
    }
    events.push_back(e);
  }

  // ---- refbox ----------------------------------------------------------------------------
  void on_refbox(const RefboxCommand& c) {
    switch (c.kind) {
      case RefboxCommandKind::Stop:
      case RefboxCommandKind::Goal:
      case RefboxCommandKind::FirstHalf:
      case RefboxCommandKind::SecondHalf:
        phase = Phase::Stopped;
        plan = {};
        break;
      case RefboxCommandKind::HalfTime:
      case RefboxCommandKind::EndGame:
        phase = Phase::Halted;
        plan = {};
        break;
      case RefboxCommandKind::Start:
        // START puts a ball knocked during positioning back on its spot: what the robots saw
        // of it before is stale (and would look like "moved 0.5 m" to the passive team).
        if (phase == Phase::Positioning)
          for (auto& w : wm) w.ball_placed(c.t, set_piece.ball);
        if (phase == Phase::Positioning) {
          phase = set_piece.kind == RefboxCommandKind::DropBall ? Phase::Play : Phase::Restart;
          t_start = c.t;
        } else {
          phase = Phase::Play;
        }
        break;
      default:  // a set piece
        phase = Phase::Positioning;
        set_piece.kind = c.kind;
        set_piece.ours = c.team && *c.team == team;
        set_piece.ball = frame.point(c.ball);
        live_ball = set_piece.ball;
        taker = 0;
        taker_kicked = false;
        kick_pending = false;
        corner_spot_set = false;
        corner_spot_for_push = true;
        taker_eval_valid = false;
        plan = {};
        corner_play = false;
        force_shoot = 0;
        if (set_piece.ours && c.kind == RefboxCommandKind::Corner) corner_choice.reset();
        for (auto& s : selector) s.reset();
        break;
    }
  }

  // ---- one strategy tick ----------------------------------------------------------------
  std::array<DriveCommand, kRobotsPerTeam> tick(double t) {
    events.clear();
    if (started && t + 1e-12 < next_strategy) {
      motion_tick(t);
      return cmd;
    }
    started = true;
    next_strategy = t + 1.0 / p.rates.strategy_hz;

    // Team communication at the worldmodel rate, through a lossy channel.
    if (t >= next_share) {
      next_share = t + 1.0 / p.rates.worldmodel_hz;
      for (int i = 0; i < kRobotsPerTeam; ++i) {
        if (!active[i]) continue;
        const SharedPacket packet = wm[i].make_packet(t);
        for (int j = 0; j < kRobotsPerTeam; ++j)
          if (j != i && uniform() >= p.worldmodel.packet_loss) wm[j].on_packet(packet);
      }
    }
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      active[i] = t - last_obs[i] <= p.worldmodel.robot_timeout;
      if (!active[i]) continue;
      wm[i].update(t);
      build_scene(scene[i], wm[i], t, p, field);
    }
    int coordinator = 0;
    for (int i = kRobotsPerTeam; i >= 1; --i)
      if (active[i - 1]) coordinator = i;
    if (coordinator == 0) {
      for (int i = 0; i < kRobotsPerTeam; ++i) set_inactive(t, i);
      return cmd;
    }
    const Scene& view = scene[coordinator - 1];

    update_phase(t, view);
    const bool evaluate = t >= next_eval;
    if (evaluate) {
      next_eval = t + 1.0 / p.rates.evaluation_hz;
      assist_view = view;  // a copy into kept storage
      assist_fresh = false;
    }
    assign_roles(t, view);
    evaluate_now = evaluate;
    if (phase == Phase::Positioning || phase == Phase::Restart) plan_set_play_poses();

    for (int i = 0; i < kRobotsPerTeam; ++i)
      if (active[i]) act(t, i + 1, evaluate);
    keep_penalty_area_rule();
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      if (!active[i]) {
        set_inactive(t, i);
        continue;
      }
      drive_robot(t, i + 1);
    }
    return cmd;
  }

  // Every robot's set-play pose for this tick, separated so that no two share a spot (the
  // taker and the keeper keep theirs; then by role order).
  void plan_set_play_poses() {
    std::array<int, kRobotsPerTeam> order{};
    int n = 0;
    const auto add = [&](int i) {
      if (std::find(order.begin(), order.begin() + n, i) == order.begin() + n) order[n++] = i;
    };
    if (taker != 0 && active[taker - 1]) add(taker - 1);
    for (int r = 0; r < kRoleCount; ++r)
      for (int i = 0; i < kRobotsPerTeam; ++i)
        if (active[i] && roles.roles()[i] && static_cast<int>(*roles.roles()[i]) == r) add(i);
    std::array<V2, kRobotsPerTeam> targets{};
    std::array<bool, kRobotsPerTeam> movable{};
    SetPiece live = set_piece;
    live.ball = live_ball;
    for (int k = 0; k < n; ++k) {
      const int i = order[k];
      const Role role = *roles.roles()[i];
      set_pose[i] = set_play_pose(role, live, scene[i], set_play_pose_uses_assist(role, live) ? assist_now() : V2(V2::Zero()));
      if (set_piece.ours && set_piece.kind == RefboxCommandKind::Corner && roles.roles()[i] == Role::AttackerAssist) {
        // The corner receiver looks for a free lane (re-judged at the evaluation rate).
        if (!corner_spot_set) corner_spot_now = set_pose[i].pos;
        // ... until START: then it holds still for the pass (a moving pusher cannot push). A
        // spot once chosen is kept while its lanes stay open (the defence reacts to every move).
        const bool judge = !corner_spot_set || (evaluate_now && phase == Phase::Positioning);
        // Its lanes are judged only on the ticks its spot is (a lane margin is costly).
        const bool lanes_closed = judge && (!corner_spot_set || corner_lane_margin(scene[i], set_piece, corner_spot_now) <
                                                                   0.5 * p.set_play.corner_lane_clearance);
        if (judge && corner_strategy == CornerStrategy::Auto && p.set_play.corner_push_forecast) {
          // A corner play that may pass or push stands at the push's spot if the push would rank
          // there, else at the pass's (the push's spot is a poor receiver's spot: in 1000 paired
          // corners, seed 1, the receptions from it scored 51 where the pass's spot scored 74).
          const V2 push_spot = corner_spot_for_push && !lanes_closed
                                   ? corner_spot_now
                                   : best_corner_spot(scene[i], set_piece, set_pose[i].pos, corner_spot_now,
                                                      p.set_play.corner_push_drift_cost);
          const bool was_for_push = corner_spot_for_push;
          corner_spot_for_push = push_would_rank(i, push_spot);
          if (corner_spot_for_push)
            corner_spot_now = push_spot;
          else if (was_for_push || lanes_closed)
            corner_spot_now = best_corner_spot(scene[i], set_piece, set_pose[i].pos, corner_spot_now,
                                               p.set_play.corner_spot_drift_cost);
        } else if (judge && lanes_closed) {
          // A push scores from near the goal; only a corner play that must pass (handle) needs
          // the free lane enough to drift far for it.
          const double drift_cost = corner_strategy == CornerStrategy::Handle ? p.set_play.corner_spot_drift_cost
                                                                              : p.set_play.corner_push_drift_cost;
          corner_spot_now = best_corner_spot(scene[i], set_piece, set_pose[i].pos, corner_spot_now, drift_cost);
        }
        corner_spot_set = true;
        set_pose[i].pos = corner_spot_now;
      }
      targets[k] = set_pose[i].pos;
      movable[k] = i + 1 != taker && roles.roles()[i] != Role::Goalkeeper;
    }
    const V2 bounds(field.half_width() - p.robot.radius, field.half_length() - p.robot.radius);
    separate_targets(std::span(targets.data(), n), std::span<const bool>(movable.data(), n), live_ball,
                     keep_distance(set_piece, p.set_play), 2.0 * p.robot.radius + p.motion.obstacle_clearance, bounds);
    for (int k = 0; k < n; ++k) {
      const int i = order[k];
      if (targets[k] == set_pose[i].pos) continue;
      set_pose[i].pos = targets[k];
      set_pose[i].heading = heading_to(targets[k], live_ball);
    }
  }

  // DESIGN §3b: at most one field robot in the own penalty area (agents/penalty_area_rule.h).
  // Robots that cannot be moved (velocity mode, with the ball) only occupy it. At a STOP the
  // robots inside without the permit walk out: the set piece that follows leaves them too
  // little time (START after agents' positioning, then referee.area_violation_time).
  void keep_penalty_area_rule() {
    std::array<AreaRequest, kRobotsPerTeam> req{};
    std::array<int, kRobotsPerTeam> who{};
    int n = 0;
    const bool set_play = phase == Phase::Positioning || phase == Phase::Restart;
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      if (!active[i] || i + 1 == p.roles.goalkeeper_id) continue;
      const Intent& in = intent[i];
      const std::optional<Role> role = roles.roles()[i];
      AreaRequest& r = req[n];
      r.pos = scene[i].self.pos;
      r.target = in.goal.target;
      // A stand-in goalkeeper is a field robot for the referee, but its post is not negotiable.
      r.movable = (!in.stop || phase == Phase::Stopped) && !in.goal.velocity_mode && !scene[i].self.has_ball &&
                  role != Role::Goalkeeper;
      // The robot going for the ball: the taker at a restart, the attacker main in play.
      r.urgent = set_play ? i + 1 == taker : role == Role::AttackerMain;
      r.rank = role == Role::DefenderMain ? 1 : 0;
      who[n++] = i;
    }
    std::optional<strategy::Circle> keep_out;
    if (set_play) keep_out = strategy::Circle{live_ball, keep_distance(set_piece, p.set_play)};
    const AreaRuling ruling = agents::keep_penalty_area_rule(
        std::span<const AreaRequest>(req.data(), n), guarded_area(field, p.defence.area_margin),
        p.defence.area_settle, keep_out);
    for (int k = 0; k < n; ++k) {
      if (!ruling.moved[k]) continue;
      Intent& in = intent[who[k]];
      in.goal.target = ruling.targets[k];
      if (in.stop) {
        in.stop = false;
        in.action = ActionKind::MoveTo;
      }
    }
  }


  void set_inactive(double t, int i) {
    if (status[i].active || status[i].role) {
      if (status[i].role) {
        DecisionEvent e;
        e.kind = DecisionEvent::Kind::Role;
        e.t = t;
        e.id = i + 1;
        e.from = to_string(*status[i].role);
        e.to = "";
        events.push_back(e);
      }
    }
    status[i] = {};
    cmd[i] = {};
  }

  void update_phase(double t, const Scene& view) {
    if (phase == Phase::Positioning && taker == 0 && set_piece.ours) taker = nearest_field_robot(set_piece.ball);
    if (phase == Phase::Restart) {
      // Moved 0.5 m: judged on the team's most certain own view of the ball, beyond its noise
      // (a far robot's estimate of a still ball wanders by more than the rule's half metre).
      const BallBelief* best = nullptr;
      for (int i = 0; i < kRobotsPerTeam; ++i) {
        const BallBelief& b = scene[i].ball;
        if (active[i] && b.valid && b.own && (!best || b.sigma < best->sigma)) best = &b;
      }
      const bool moved =
          best && (best->pos - set_piece.ball).norm() >= kInPlayDistance + kInPlaySigmas * best->sigma;
      // The passive team keeps its distance from the ball where it is (a taker may nudge it
      // up to the half metre before it is in play), never less than from its spot.
      live_ball = set_piece.ball;
      if (best && !set_piece.ours && (best->pos - set_piece.ball).norm() < kInPlayDistance) live_ball = best->pos;
      if (moved || (!set_piece.ours && t - t_start >= kRestartTimeout)) {
        phase = Phase::Play;
        if (kick_pending) confirm_restart_kick(t);  // in play: the kick went
        if (set_piece.ours && taker != 0) {
          locked = taker;
          locked_until = t + p.set_play.retouch_lock;
        }
      }
    }
    if (locked != 0) {
      const bool other_has = view.ball.valid && wm[locked - 1].teammate_with_ball() &&
                             *wm[locked - 1].teammate_with_ball() != locked;
      if (t >= locked_until || other_has || wm[locked - 1].intercepted_by_opponent()) locked = 0;
    }
  }

  int nearest_field_robot(const V2& where) const {
    int best = 0;
    double d_best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      if (!active[i] || i + 1 == p.roles.goalkeeper_id) continue;
      const double d = (scene[i].self.pos - where).norm();
      if (d < d_best) {
        d_best = d;
        best = i + 1;
      }
    }
    return best;
  }

  void assign_roles(double t, const Scene& view) {
    RoleInputs in;
    in.t = t;
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      in.active[i] = active[i];
      // Own pose from the robot itself; the coordinator would know it through sharing.
      in.pos[i] = active[i] ? scene[i].self.pos : V2::Zero();
    }
    in.ball_holder = view.mates[view.self_id - 1].has_ball ? std::optional<int>(view.self_id)
                                                              : wm[view.self_id - 1].teammate_with_ball();
    if (in.ball_holder && *in.ball_holder == locked) in.ball_holder.reset();
    // A robot that has just kicked still feels the ball in its mouth for a few frames: it is not
    // the holder (else the roles swing between it and the pass's receiver every tick).
    if (in.ball_holder && t - kicked_at[*in.ball_holder - 1] < p.kick.confirm_time) in.ball_holder.reset();
    if ((phase == Phase::Positioning || phase == Phase::Restart) && set_piece.ours && taker != 0)
      in.forced_attacker = taker;
    // The plan's passer stays attacker main until it has passed; the receiver is the next one.
    if (phase == Phase::Play && plan.kind != TeamPlan::Kind::None) {
      if (!plan.shot) in.forced_attacker = plan.passer;
      else if (plan.receiver != 0) in.forced_attacker = plan.receiver;
    }
    in.freeze = phase == Phase::Positioning || phase == Phase::Restart;
    const bool passive = (phase == Phase::Positioning || phase == Phase::Restart) && !set_piece.ours;
    // Defending in the own half while the opponents have the ball; the switch, like a role,
    // holds for agents.roles.min_dwell (a contested ball would swap two roles every few ticks).
    const bool defend_now = passive || (view.ball.valid && view.ball.pos.y() < 0.0 &&
                                        wm[view.self_id - 1].opponent_controls_ball());
    if (defend_now != defensive && (passive || t - defensive_since >= p.roles.min_dwell)) {
      defensive = defend_now;
      defensive_since = t;
    }
    in.defensive = defensive;
    // Only what the assignment will read (the time to the ball and the mu-field cost).
    const RoleAssignment::Needs needs = roles.needs(in);
    const auto needed = [&](Role r) { return needs.spot[static_cast<int>(r)]; };
    const V2 ball = view.ball.valid ? view.ball.pos : V2::Zero();
    if (needed(Role::DefenderMain) || needed(Role::DefenderAssist) || needed(Role::DefenderAssist2)) {
      Scene& g = role_view;  // a copy into kept storage: no allocation per tick
      g = view;
      g.ball.valid = true;
      g.ball.pos = ball;
      if (needed(Role::DefenderMain)) in.spot[static_cast<int>(Role::DefenderMain)] = block_spot(g);
      if (needed(Role::DefenderAssist)) in.spot[static_cast<int>(Role::DefenderAssist)] = mark_spot(g, 0);
      if (needed(Role::DefenderAssist2)) in.spot[static_cast<int>(Role::DefenderAssist2)] = mark_spot(g, 1);
    }
    if (needed(Role::AttackerAssist))
      in.spot[static_cast<int>(Role::AttackerAssist)] =
          (phase != Phase::Play && set_piece.ours && set_piece.kind == RefboxCommandKind::Corner)
              ? (corner_spot_set ? corner_spot_now : corner_spot(set_piece, p.set_play, field))
              : assist_now();
    in.spot[static_cast<int>(Role::AttackerMain)] = ball;
    in.spot[static_cast<int>(Role::Goalkeeper)] = view.own_goal();

    if (needs.time_to_ball) {
      for (int i = 0; i < kRobotsPerTeam; ++i) {
        if (!active[i]) continue;  // never read
        const double horizon = 2.0 * field.length / p.robot.max_speed;
        in.time_to_ball[i] =
            view.ball.valid
                ? time_to_ball(in.pos[i], p.robot.max_speed, view.ball.pos, view.ball.vel, view.bdf,
                               horizon, p.robot.front_offset + p.robot.ball_radius)
                : (in.pos[i] - V2::Zero()).norm() / p.robot.max_speed;
        if (i + 1 == locked) in.time_to_ball[i] = horizon;
      }
    }
    const RoleTable before = roles.roles();
    const RoleTable& now = roles.assign(in);
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      if (before[i] == now[i]) continue;
      DecisionEvent e;
      e.kind = DecisionEvent::Kind::Role;
      e.t = t;
      e.id = i + 1;
      e.from = before[i] ? to_string(*before[i]) : "";
      e.to = now[i] ? to_string(*now[i]) : "";
      events.push_back(e);
      if (now[i] != Role::AttackerMain) selector[i].reset();
    }
  }

  // ---- per robot --------------------------------------------------------------------------
  void act(double t, int id, bool evaluate) {
    const int i = id - 1;
    const Scene& s = scene[i];
    const std::optional<Role> role = roles.roles()[i];
    MotionGoal goal;
    goal.target = s.self.pos;
    goal.heading = s.self.theta;
    ActionKind action = ActionKind::Stop;
    const SkillChoice* choice = nullptr;
    SkillChoice made;

    // Dribble bookkeeping: where the ball was caught.
    if (s.self.has_ball && !had_ball[i]) catch_pos[i] = mouth_at(s.self.pos, s.self.theta);
    had_ball[i] = s.self.has_ball;
    // Holding the ball at standstill is a foul after 1 s (DESIGN §3b): the clock, by its own view.
    const bool moving = s.self.vel.norm() >= p.kick.hold_still_speed ||
                        std::abs(wm[i].self_omega()) >= p.kick.hold_still_omega;
    if (!s.self.has_ball || moving) still_since[i] = t;

    if (!role) {
      action = ActionKind::Idle;
    } else if (phase == Phase::Stopped || phase == Phase::Halted) {
      action = ActionKind::Stop;
      goal.handler_on = false;
      // Standing still: a zero command.
      intent[i] = {goal, action, made, false, true};
      return;
    } else if (phase == Phase::Positioning || (phase == Phase::Restart && !set_piece.ours)) {
      const strategy::RobotPose pose = set_pose[i];
      action = ActionKind::SetPlayPosition;
      goal.target = pose.pos;
      goal.heading = pose.heading;
      goal.handler_on = false;
      if (id == taker) approach_placed_ball(goal, set_piece.ball, s.self.pos);
      if (*role == Role::Goalkeeper) action = ActionKind::KeeperCover;
      if (plan_pusher_preorient(id, goal)) action = ActionKind::PreOrient;
    } else if (phase == Phase::Restart && set_piece.ours) {
      restart_taker_or_wait(t, id, *role, goal, action, made, choice);
    } else if (plan.kind != TeamPlan::Kind::None && (id == plan.receiver || id == plan.passer)) {
      plan_step(t, id, goal, action, made, choice, evaluate);
    } else {
      role_step(t, id, *role, goal, action, made, choice, evaluate);
    }
    if (phase == Phase::Play && *role != Role::Goalkeeper) keep_out_of_shot_lane(i, action, goal);
    if (goal.kick) kicked_at[i] = t;
    intent[i] = {goal, action, choice ? *choice : SkillChoice{}, choice != nullptr, false};
  }

  // Team-mates on their way somewhere wait at the edge of the ball holder's (or the planned
  // push's) way to the goal rather than walk through it (it may shoot any moment).
  void keep_out_of_shot_lane(int i, ActionKind action, MotionGoal& goal) const {
    if (action != ActionKind::AssistPosition && action != ActionKind::MoveTo && action != ActionKind::DefendBlock &&
        action != ActionKind::DefendMark)
      return;
    const Scene& s = scene[i];
    if (goal.velocity_mode || s.self.has_ball) return;
    // The shot comes from the ball at a team-mate's mouth, or, while a push is planned, from the
    // POI where a team-mate will push it on.
    ShotLane lane;
    const std::optional<int> holder = wm[i].teammate_with_ball();
    if (holder && *holder != i + 1 && s.ball.valid) {
      lane.ball = s.ball.pos;
    } else if (plan.kind == TeamPlan::Kind::Push && plan.receiver != 0 && plan.receiver != i + 1) {
      lane.ball = plan.push.planned_poi;
    } else {
      return;
    }
    const double post = 0.5 * field.goal_width - field.goal_post_radius;
    lane.post_left = {-post, field.half_length()};
    lane.post_right = {post, field.half_length()};
    lane.margin = p.robot.radius + p.robot.ball_radius + p.motion.obstacle_clearance;
    goal.target = clear_of_shot_lane(lane, s.self.pos, goal.target);
  }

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
    const int i = id - 1;
    const Intent& in = intent[i];
    if (in.stop) {
      finish(t, id, in.action, nullptr, DriveCommand{});
      return;
    }
    finish(t, id, in.action, in.has_choice ? &in.made : nullptr, motion_command(id));
  }

  // The motion layer for robot id: its intent's goal to a drive command, and the status target.
  DriveCommand motion_command(int id) {
    const int i = id - 1;
    const Intent& in = intent[i];
    const Scene& s = scene[i];
    const ActionKind action = in.action;
    MotionGoal goal = in.goal;
    // No robot may stay in the opponents' goal area (DESIGN §3b): no target there, whatever chose it.
    if (!goal.velocity_mode) goal.target = outside_opponent_goal_area(field, p.motion.goal_area_margin, goal.target);
    // While positioning, the zone around the placed ball is an obstacle too (no touching it,
    // no crossing the distance circle); the taker alone goes to the ball.
    std::span<const strategy::Circle> obstacles = s.obstacles;
    if (action == ActionKind::SetPlayPosition || action == ActionKind::PreOrient ||
        (action == ActionKind::KeeperCover && phase != Phase::Play)) {
      zone_obstacles.assign(s.obstacles.begin(), s.obstacles.end());
      const double keep = keep_distance(set_piece, p.set_play);
      // The zone lies half the margin inside the ring the targets are on (still outside the rule
      // distance): a target exactly on a zone's edge makes the robot dither around it.
      const double zone = keep - 0.5 * p.set_play.distance_margin;
      if (id != taker) zone_obstacles.push_back({live_ball, zone - p.robot.radius - p.motion.obstacle_clearance});
      obstacles = zone_obstacles;
    }
    const DriveCommand c = drive(goal, s.self, obstacles, p.motion, p.robot, field, s.obstacle_vel);
    status[i].target = frame.to_global(goal.velocity_mode ? V2(s.self.pos + goal.velocity) : goal.target);
    status[i].target_heading = frame.heading_to_global(goal.heading);
    return c;
  }

  void finish(double t, int id, ActionKind action, const SkillChoice* choice, const DriveCommand& c) {
    const int i = id - 1;
    if (status[i].action != action || (choice && choice->changed)) emit_action(t, id, status[i].action, action, choice);
    status[i].active = true;
    status[i].role = roles.roles()[i];
    status[i].action = action;
    status[i].skill = selector[i].current();
    cmd[i] = c;
  }

  // Before START of an own corner: the plan's pusher already pre-orients at its spot.
  bool plan_pusher_preorient(int id, MotionGoal& goal) {
    if (!(set_piece.ours && set_piece.kind == RefboxCommandKind::Corner)) return false;
    if (roles.roles()[id - 1] != Role::AttackerAssist) return false;
    if (corner_strategy == CornerStrategy::Handle || (corner_strategy == CornerStrategy::Auto && !corner_spot_for_push)) return false;
    const Scene& s = scene[id - 1];
    PushTask task;
    task.spot = goal.target;
    task.shooter = set_piece.ball;
    task.target = push_target(s, goal.target);
    const V2 dir = (task.target - goal.target).normalized();
    task.planned_poi = goal.target + dir * planned_poi_distance(p.push);
    const PushStep st = pusher_step(s, task, false);
    // A corner that must be pushed waits in the push pose (3.28) for the planned POI; while the
    // taker may still pass instead, the pusher keeps its spot (a receiver there) and only turns.
    if (corner_strategy == CornerStrategy::Push) goal.target = st.goal.target;
    goal.heading = st.goal.heading;
    return true;
  }

  // Would the taker's push to robot i rank (no hard condition fails, §3.3.1.1) with i standing
  // still at `spot`? The corner receiver's forecast while positioning.
  bool push_would_rank(int i, const V2& spot) const {
    if (taker == 0) return true;  // no taker chosen yet: the push's spot, as without the forecast
    RobotTrack at;
    at.id = i + 1;
    at.valid = true;
    at.pos = spot;
    at.theta = scene[i].self.theta;
    const Scene& view = active[taker - 1] ? scene[taker - 1] : scene[i];  // the taker decides
    return plan_push(view, live_ball, taker, at, false).found;
  }

  // Where the line to the target of a push to `m` starts: the pusher's fixed spot (its corner
  // spot, or the spot of a push already planned), not where the pre-orienting robot stands, so
  // that the POI the shooter aims at stays where the pusher waits for it.
  RobotTrack push_anchor(const RobotTrack& m) const {
    RobotTrack a = m;
    if (plan.kind == TeamPlan::Kind::Push && plan.receiver == m.id) {
      a.pos = plan.push.spot;
    } else if (set_piece.ours && set_piece.kind == RefboxCommandKind::Corner && m.id >= 1 &&
               roles.roles()[m.id - 1] == Role::AttackerAssist && phase != Phase::Play) {
      a.pos = set_pose[m.id - 1].pos;
    }
    return a;
  }

  // Where the held ball is: at the mouth, ahead of the centre.
  V2 mouth_at(const V2& pos, double theta) const {
    return pos + V2(std::cos(theta), std::sin(theta)) * (p.robot.front_offset + p.robot.ball_radius);
  }

  // How far robot i has carried the ball it holds (the rule counts the ball, DESIGN §3b).
  double dribbled(int i) const {
    const Scene& s = scene[i];
    return (mouth_at(s.self.pos, s.self.theta) - catch_pos[i]).norm();
  }

  // Held still with the ball for agents.kick.hold_still_budget: waiting longer is a foul, so
  // a pass goes as soon as it is aimed (the push's extra waits are waived).
  bool must_release(int id, double t) const { return t - still_since[id - 1] >= p.kick.hold_still_budget; }

  // A flat pass over `dist` that arrives at agents.kick.pass_arrival_speed.
  double pass_kick_speed(const Scene& s, double dist) const {
    return kick_speed_for(dist, p.kick.pass_arrival_speed, s.bdf, p.kick.pass_speed_min, p.kick.pass_speed_max);
  }

  // A push pass leaves along the heading the robot has when the kicker fires; a turning robot's
  // pose is a latency old and extrapolated, so the pass waits for a settled, tight aim.
  bool push_pass_aimed(int id, const Scene& s, const V2& poi) const {
    const V2 from = s.self.has_ball || !s.ball.valid ? s.self.pos : s.ball.pos;
    const double err = std::abs(wrap_angle(heading_to(from, poi) - s.self.theta));
    return err <= p.kick.push_aim_tolerance && std::abs(wm[id - 1].self_omega()) <= p.kick.push_aim_omega;
  }

  // The kicker's "is it gone?" test: the ball moving away from the robot.
  bool ball_left(const Scene& s) const {
    if (!s.ball.valid || s.self.has_ball) return false;
    const V2 rel = s.ball.pos - s.self.pos;
    return s.ball.vel.norm() >= p.kick.detect_speed && s.ball.vel.dot(rel) > 0.0;
  }

  // Go around the ball, not through it: a zone as wide as the final approach, and near the
  // ball no faster than the robot may carry it (the drive's acceleration limits make a faster
  // robot swing wide into the ball).
  void avoid_ball(MotionGoal& goal, const V2& ball, const V2& self) const {
    const double approach = p.robot.front_offset + p.robot.ball_radius + p.kick.approach_dist;
    goal.avoid_extra = true;
    goal.extra = {ball, std::max(p.robot.ball_radius, approach - p.robot.radius - p.motion.arrive_tolerance)};
    if ((self - ball).norm() < 2.0 * approach + p.robot.radius) goal.speed_limit = p.robot.with_ball_forward;
  }

  // On the line through the ball along `dir`, behind it, within `across` of the line and no
  // farther back than the approach point: from here the robot goes straight in.
  bool lined_up_behind(const V2& self, const V2& ball, const V2& dir, double across) const {
    const V2 rel = self - ball;
    const double behind = -rel.dot(dir);
    const double off = std::abs(rel.x() * dir.y() - rel.y() * dir.x());
    const double mouth = p.robot.front_offset + p.robot.ball_radius;
    return behind > 0.0 && off < across && behind <= mouth + p.kick.approach_dist + p.motion.arrive_tolerance;
  }

  // The taker's way to its place at the placed ball (goal.target, behind it): round the ball to
  // the approach point first, then straight in. Its place lies inside the zone avoid_ball keeps
  // clear, where no way round is planned: coming from the wrong side it walked into the ball.
  void approach_placed_ball(MotionGoal& goal, const V2& ball, const V2& self) const {
    const V2 back = goal.target - ball;
    if (back.norm() <= 0.0) return;
    const V2 dir = -back / back.norm();  // the way the ball will be played
    const double mouth = p.robot.front_offset + p.robot.ball_radius;
    if (lined_up_behind(self, ball, dir, p.robot.ball_radius + p.motion.arrive_tolerance)) {
      goal.speed_limit = p.robot.with_ball_forward;
      return;
    }
    goal.target = ball - dir * (mouth + p.kick.approach_dist);
    avoid_ball(goal, ball, self);
  }

  // Aim the ball at `aim` and kick at `speed` (lob angle 0 = flat) when the heading is right.
  // With the ball in the handler the robot turns in place; without, it drives to the ball.
  void aim_and_kick(const Scene& s, const V2& aim, double speed, double lob, MotionGoal& goal) {
    const V2 ball = s.ball.valid ? s.ball.pos : s.self.pos;
    const double want = heading_to(s.self.has_ball ? s.self.pos : ball, aim);
    goal.heading = want;
    goal.handler_on = true;
    bool lined_up = s.self.has_ball;
    if (s.self.has_ball) {
      goal.target = s.self.pos;
    } else {
      // Behind the placed or free ball, mouth on it: first to a point behind it (around the
      // ball, not through it), then straight in along the aim.
      const V2 dir(std::cos(want), std::sin(want));
      const double mouth = p.robot.front_offset + p.robot.ball_radius;
      lined_up = lined_up_behind(s.self.pos, ball, dir, p.robot.ball_radius);
      if (lined_up) {
        // Into the ball by the reach: stopping within the arrival tolerance must still leave
        // the ball inside the kicker's (and handler's) zone.
        goal.target = ball - dir * (mouth - p.kick.reach);
        goal.avoid_obstacles = false;
      } else {
        goal.target = ball - dir * (mouth + p.kick.approach_dist);
        avoid_ball(goal, ball, s.self.pos);
      }
      // The final approach, carefully.
      if (lined_up) goal.speed_limit = p.robot.with_ball_forward;
    }
    const double err = std::abs(wrap_angle(want - s.self.theta));
    const V2 mouth = s.self.pos + V2(std::cos(s.self.theta), std::sin(s.self.theta)) * p.robot.front_offset;
    const bool at_ball = s.self.has_ball ||
                         (s.ball.valid && (s.ball.pos - mouth).norm() <= p.robot.ball_radius + p.kick.reach);
    if (err <= p.kick.aim_tolerance && at_ball && lined_up) {
      goal.kick = true;
      goal.kick_speed = std::min(speed, p.robot.max_kick_speed);
      goal.kick_lob_angle = lob;
    }
  }

  // ---- the restart taker ------------------------------------------------------------------
  void restart_taker_or_wait(double t, int id, Role role, MotionGoal& goal, ActionKind& action,
                             SkillChoice& made, const SkillChoice*& choice) {
    const Scene& s = scene[id - 1];
    if (id != taker) {
      // Team-mates hold their set-play spots (a corner pusher keeps pre-orienting).
      if (plan.kind != TeamPlan::Kind::None && id == plan.receiver) {
        plan_step(t, id, goal, action, made, choice, false);
        return;
      }
      const strategy::RobotPose pose = set_pose[id - 1];
      goal.target = pose.pos;
      goal.heading = pose.heading;
      action = role == Role::Goalkeeper ? ActionKind::KeeperCover : ActionKind::SetPlayPosition;
      if (plan_pusher_preorient(id, goal)) action = ActionKind::PreOrient;
      return;
    }
    if (!taker_kicked && kick_pending) {
      if (ball_left(s)) {
        confirm_restart_kick(t);
      } else if (t - kick_sent > p.kick.confirm_time) {
        kick_pending = false;  // it did not go (out of reach, not lined up): approach again
      } else {
        // Stand and keep the kicker armed: driving on after a ball a latency late would
        // touch it a second time.
        goal = kick_goal;
        goal.target = s.self.pos;
        goal.velocity_mode = false;
        action = plan.kind == TeamPlan::Kind::Push ? ActionKind::PassForPush : ActionKind::Pass;
        return;
      }
    }
    if (taker_kicked) {
      // Kicked: back off the ball (no second touch) until it is in play.
      goal.target = s.self.pos;
      goal.heading = s.self.theta;
      goal.handler_on = false;
      action = plan.kind == TeamPlan::Kind::Push ? ActionKind::PassForPush : ActionKind::Pass;
      return;
    }
    if (t - t_start < p.set_play.taker_wait) {
      const strategy::RobotPose pose = taker_pose(set_piece.ball, taker_aim(set_piece, s, taker_aim_uses_assist(set_piece) ? assist_now() : V2(V2::Zero())), p);
      goal.target = pose.pos;
      goal.heading = pose.heading;
      goal.handler_on = false;
      avoid_ball(goal, set_piece.ball, s.self.pos);
      action = ActionKind::SetPlayPosition;
      return;
    }
    if (set_piece.kind == RefboxCommandKind::Penalty) {
      // A penalty is direct: shoot.
      aim_and_kick(s, goal_view(s, s.ball.valid ? s.ball.pos : set_piece.ball).aim, p.kick.shoot_speed, 0.0, goal);
      action = ActionKind::Shoot;
      if (goal.kick) send_restart_kick(t, goal);
      return;
    }
    // Indirect: pass or push-pass to a team-mate (the corner play for an own corner).
    const bool corner = set_piece.kind == RefboxCommandKind::Corner;
    int mate = 0;
    for (int i = 0; i < kRobotsPerTeam; ++i)
      if (active[i] && roles.roles()[i] == Role::AttackerAssist) mate = i + 1;
    if (mate == 0) mate = best_pass_target(s, id);
    if (mate == 0) {
      // Nobody to pass to: kick it forward along the touch line.
      aim_and_kick(s, s.opp_goal(), p.kick.pass_speed_min, 0.0, goal);
      action = ActionKind::Pass;
      if (goal.kick) send_restart_kick(t, goal);
      return;
    }
    const RobotTrack& m = s.mates[mate - 1];
    const RobotTrack anchor = push_anchor(m);
    const V2 from = s.ball.valid ? s.ball.pos : set_piece.ball;
    // The rankings at the evaluation rate, like the attacker main's (12 push rankings a tick
    // were a fifth of a corner episode's cost).
    if (evaluate_now || !taker_eval_valid || taker_eval_mate != mate) {
      taker_push = plan_push(s, from, id, anchor, false);
      taker_pass = pass_ranking(s, from, m);
      taker_push_soft = soft_push_ranking(taker_push.ranking);
      taker_pass_soft = soft_pass_ranking(s, from, m);
      taker_eval_mate = mate;
      taker_eval_valid = true;
    }
    const PushPlan& push = taker_push;
    SkillValues r{};
    r[static_cast<int>(Skill::Push)] = push.found ? push.ranking.value : 0.0;
    r[static_cast<int>(Skill::Pass)] = taker_pass;
    bool use_push = false;
    if (corner && corner_strategy == CornerStrategy::Push) {
      use_push = true;
    } else if (corner && corner_strategy == CornerStrategy::Handle) {
      use_push = false;
    } else {
      // A restart must be taken: when neither ranks (a hard condition of the push fails, the
      // pass lane is blocked), their soft values decide, scaled far below any real ranking, so
      // that the weights still steer the choice.
      if (r[static_cast<int>(Skill::Push)] <= 0.0 && r[static_cast<int>(Skill::Pass)] <= 0.0) {
        r[static_cast<int>(Skill::Push)] = kFallbackScale * taker_push_soft;
        r[static_cast<int>(Skill::Pass)] = kFallbackScale * taker_pass_soft;
      }
      r[static_cast<int>(Skill::Pass)] = std::max(r[static_cast<int>(Skill::Pass)], kRestartPassFloor);
      const auto c = selector[id - 1].select(r);
      use_push = c && c->skill == Skill::Push;
      if (c) {
        made = *c;
        choice = &made;
      }
    }
    if (corner) corner_choice = use_push ? Skill::Push : Skill::Pass;
    corner_play = corner;
    if (use_push) {
      // The pusher's POI: the push mu-field's, or (forced, nothing ranked) the middle of the range.
      V2 poi = push.poi, target = push.target;
      if (!push.found) {
        target = push_target(s, anchor.pos, mate);
        poi = anchor.pos + (target - anchor.pos).normalized() * planned_poi_distance(p.push);
      }
      const bool hard_ok = !push.found || push.ranking.failed == strategy::PushHardCondition::None;
      if (plan.kind != TeamPlan::Kind::Push) start_push_plan(id, mate, from, poi, target, anchor.pos);
      plan.push.planned_poi = poi;
      plan.push.target = target;
      const bool ready = pusher_ready(mate, from, poi, target) ||
                         t - t_start >= p.push.ready_timeout;
      const double speed = kick_speed_for((poi - from).norm(), p.push.arrival_speed, s.bdf,
                                          p.kick.pass_speed_min, p.kick.pass_speed_max);
      aim_and_kick(s, poi, speed, 0.0, goal);
      const bool release = must_release(id, t);
      if (goal.kick && !release && !push_pass_aimed(id, s, poi)) goal.kick = false;
      if (!release && !(ready && (hard_ok || corner_strategy == CornerStrategy::Push || t - t_start >= p.push.ready_timeout)))
        goal.kick = false;
      action = ActionKind::PassForPush;
    } else {
      if (plan.kind != TeamPlan::Kind::Receive) start_receive_plan(id, mate);
      const double d = (m.pos - from).norm();
      aim_and_kick(s, m.pos, pass_kick_speed(s, d), 0.0, goal);
      action = ActionKind::Pass;
    }
    if (goal.kick) send_restart_kick(t, goal);
  }

  void confirm_restart_kick(double t) {
    taker_kicked = true;
    kick_pending = false;
    if (plan.kind != TeamPlan::Kind::None) {
      plan.shot = true;
      plan.t_shot = kick_sent;
      plan.push.shot = true;
      plan.push.t_kick = kick_sent;
      plan.push.kick_speed = kick_goal.kick_speed;
      plan.push.kick_dir = V2(std::cos(kick_theta), std::sin(kick_theta));
    }
    for (auto& w : wm) {
      w.clear_intercepted();
      w.ball_kicked(kick_sent, t);  // the ball the team's filters held still is moving now
    }
  }

  void send_restart_kick(double t, const MotionGoal& goal) {
    kick_pending = true;
    kick_sent = t;
    kick_goal = goal;
    if (taker >= 1) kick_theta = scene[taker - 1].self.theta;
  }

  // §3.2: the pusher stands pre-oriented in the push pose for the planned POI, slow enough.
  bool pusher_ready(int mate, const V2& from, const V2& poi, const V2& target) {
    const Scene& ms = scene[mate - 1];
    const strategy::PushSolution st = strategy::solve_static_push(poi - from, target - poi, {p.model.e_n, p.model.e_t});
    if (!st.feasible) return false;
    PushTask task = plan.push;
    task.shooter = from;
    task.planned_poi = poi;
    task.target = target;
    const SurfacePose sp = preorient_pose(task, ms.self.theta, {p.model.e_n, p.model.e_t}, p.robot.ball_radius);
    return std::abs(wrap_angle(sp.pose.heading - ms.self.theta)) <= p.push.ready_angle &&
           (sp.pose.pos - ms.self.pos).norm() <= p.push.ready_dist &&
           ms.self.vel.norm() <= p.push.max_pusher_speed;
  }

  void start_push_plan(int passer, int receiver, const V2& from, const V2& poi, const V2& target, const V2& spot) {
    plan = {};
    plan.kind = TeamPlan::Kind::Push;
    plan.passer = passer;
    plan.receiver = receiver;
    plan.push.shooter = from;
    plan.push.shooter_id = passer;
    plan.push.planned_poi = poi;
    plan.push.target = target;
    plan.push.spot = spot;
    plan.push.forced = phase != Phase::Play && set_piece.ours && set_piece.kind == RefboxCommandKind::Corner &&
                       corner_strategy == CornerStrategy::Push;
    plan.spot = plan.push.spot;
  }

  void start_receive_plan(int passer, int receiver) {
    plan = {};
    plan.kind = TeamPlan::Kind::Receive;
    plan.passer = passer;
    plan.receiver = receiver;
    plan.spot = scene[receiver - 1].self.pos;
  }

  int best_pass_target(const Scene& s, int self_id) const {
    int best = 0;
    double value = 0.0;
    const V2 from = s.ball.valid ? s.ball.pos : s.self.pos;
    for (const RobotTrack& m : s.mates) {
      if (!m.valid || m.id == self_id || m.id == p.roles.goalkeeper_id) continue;
      const double r = pass_ranking(s, from, m);
      if (r > value) {
        value = r;
        best = m.id;
      }
    }
    return best;
  }

  // ---- a planned pass in normal play ------------------------------------------------------
  void plan_step(double t, int id, MotionGoal& goal, ActionKind& action, SkillChoice& made,
                 const SkillChoice*& choice, bool evaluate) {
    const Scene& s = scene[id - 1];
    if (id == plan.passer && !plan.shot) {
      // The passer executes the pass it chose (role_step chose it; keep it until kicked).
      role_step(t, id, Role::AttackerMain, goal, action, made, choice, evaluate);
      return;
    }
    if (id == plan.passer) {
      // Passed: no second touch; hand over to normal play.
      goal.target = s.self.pos;
      goal.heading = s.self.theta;
      goal.handler_on = false;
      action = ActionKind::MoveTo;
      if (plan.kind == TeamPlan::Kind::None || id != plan.receiver) {
        // Move back towards the assist spot while the plan runs.
        goal.target = assist_now();
        goal.handler_on = true;
        action = ActionKind::AssistPosition;
      }
      return;
    }
    // The receiver.
    if (plan.kind == TeamPlan::Kind::Push) {
      const PushStep st = pusher_step(s, plan.push, wm[id - 1].intercepted_by_opponent());
      goal = st.goal;
      action = st.action;
      if (st.status != PushStatus::Running) {
        plan = {};
        action = ActionKind::MoveTo;
      }
      return;
    }
    const ReceiveStep st = receiver_step(s, plan.spot, plan.shot, wm[id - 1].intercepted_by_opponent(),
                                         plan.lob_catch);
    goal = st.goal;
    action = ActionKind::Receive;
    if (st.done) {
      // Ball handling at a corner is receive, turn and shoot (thesis §1.2): the receiver of the
      // corner pass shoots whether the play was forced (handle) or chosen by the taker (auto).
      if (corner_play && corner_strategy != CornerStrategy::Push) force_shoot = id;
      plan = {};
    } else if (st.missed) {
      plan = {};
    }
  }

  // ---- role behaviours in normal play -----------------------------------------------------
  // A slow ball in the own penalty area that the keeper is nearest to of all robots is the
  // keeper's to take (the field robots may not crowd the area, DESIGN §3b).
  bool keeper_takes_ball(const Scene& s, int id) const {
    if (!s.ball.valid || s.ball.vel.norm() >= p.kick.detect_speed) return false;
    const V2 b = s.ball.pos;
    if (std::abs(b.x()) > 0.5 * field.penalty_area_width || b.y() > -field.half_length() + field.penalty_area_depth)
      return false;
    const double mine = (b - s.self.pos).norm();
    for (const RobotTrack& m : s.mates)
      if (m.valid && m.id != id && (b - m.pos).norm() < mine) return false;
    for (const strategy::Circle& o : s.opponents)
      if ((b - o.centre).norm() < mine) return false;
    return true;
  }

  // A keeper with the ball gets rid of it (holding it still is a foul after 1 s, DESIGN §3b):
  // a flat pass to the best-placed field player, or, with nobody free, a clearance at the
  // opponents' goal.
  void keeper_clear(const Scene& s, int id, MotionGoal& goal, ActionKind& action) {
    const int mate = best_pass_target(s, id);
    if (mate != 0) {
      const V2 to = s.mates[mate - 1].pos;
      const double d = (to - s.self.pos).norm();
      aim_and_kick(s, to, pass_kick_speed(s, d), 0.0, goal);
      action = ActionKind::Pass;
    } else {
      aim_and_kick(s, s.opp_goal(), p.kick.shoot_speed, 0.0, goal);
      action = ActionKind::Shoot;
    }
  }

  void role_step(double t, int id, Role role, MotionGoal& goal, ActionKind& action, SkillChoice& made,
                 const SkillChoice*& choice, bool evaluate) {
    const Scene& s = scene[id - 1];
    switch (role) {
      case Role::Goalkeeper: {
        if (s.self.has_ball) {
          keeper_clear(s, id, goal, action);
          return;
        }
        if (keeper_takes_ball(s, id)) {
          goal = intercept_ball_goal(s);
          action = ActionKind::InterceptBall;
          return;
        }
        const BehaviourStep b = goalkeeper_step(s);
        goal = b.goal;
        action = b.action;
        if (action == ActionKind::KeeperSave) {
          save_held[id - 1] = t;
          save_goal[id - 1] = goal;
        } else if (status[id - 1].action == ActionKind::KeeperSave && t - save_held[id - 1] < p.roles.action_hold) {
          // The shot test flickers at its edges: the save goes on a moment towards where it aimed.
          goal = save_goal[id - 1];
          if (s.ball.valid) goal.heading = heading_to(goal.target, s.ball.pos);
          action = ActionKind::KeeperSave;
        }
        return;
      }
      case Role::DefenderMain: {
        const BehaviourStep b = defender_block_step(s);
        goal = b.goal;
        action = b.action;
        return;
      }
      case Role::DefenderAssist:
      case Role::DefenderAssist2: {
        const BehaviourStep b = defender_mark_step(s, role == Role::DefenderAssist ? 0 : 1);
        goal = b.goal;
        action = b.action;
        return;
      }
      case Role::AttackerAssist:
        goal.target = assist_now();
        goal.heading = heading_to(assist, s.ball.valid ? s.ball.pos : V2::Zero());
        action = ActionKind::AssistPosition;
        return;
      case Role::AttackerMain:
        attacker_main(t, id, goal, action, made, choice, evaluate);
        return;
    }
  }

  void attacker_main(double t, int id, MotionGoal& goal, ActionKind& action, SkillChoice& made,
                     const SkillChoice*& choice, bool evaluate) {
    const int i = id - 1;
    const Scene& s = scene[i];
    if (id == locked) {
      goal.target = assist_now();
      action = ActionKind::AssistPosition;
      return;
    }
    if (!s.self.has_ball) {
      // Lost the ball before passing: the planned pass is off.
      if (plan.kind != TeamPlan::Kind::None && plan.passer == id && !plan.shot) plan = {};
      // A corner receiver that lost the ball (shot or taken) is no longer bound to shoot.
      if (force_shoot == id && s.ball.valid && s.ball.vel.norm() >= p.kick.detect_speed) force_shoot = 0;
      // A ball on its way to us: receive it, or push it on (the receiving pusher).
      const double rec = receive_ranking(s, s.self.pos);
      const bool receivable = rec > 0.0 && s.ball.vel.norm() >= p.kick.detect_speed && !wm[i].opponent_controls_ball();
      if (receivable) receive_held[i] = t;
      // The receive test flickers at its edges (its ranking's terms touch zero): a receive goes
      // on for agents.roles.action_hold after the test last held.
      if (!receivable && status[i].action == ActionKind::Receive && t - receive_held[i] < p.roles.action_hold &&
          s.ball.valid && !wm[i].opponent_controls_ball()) {
        const ReceiveStep st = receiver_step(s, s.self.pos, true, false);
        goal = st.goal;
        action = ActionKind::Receive;
        return;
      }
      if (receivable) {
        SkillValues r{};
        r[static_cast<int>(Skill::Receive)] = rec;
        PushTask task;
        task.shot = true;
        task.shooter = s.ball.pos;
        task.target = push_target(s, s.self.pos);
        {
          strategy::PushSituation ps = push_situation(s, s.ball.pos, 0, {s.self.pos, s.self.theta},
                                                      s.self.vel, id, task.target, true);
          // POI: where the ball passes nearest to the robot.
          const V2 u = s.ball.vel.normalized();
          ps.poi = s.ball.pos + u * (s.self.pos - s.ball.pos).dot(u);
          ps.surfaces = push_surfaces_vector();
          r[static_cast<int>(Skill::Push)] = strategy::push_ranking(ps, push_ranking_params(p, field)).value;
        }
        const auto c = selector[i].select(r);
        if (c) {
          made = *c;
          choice = &made;
          if (c->skill == Skill::Push) {
            plan = {};
            plan.kind = TeamPlan::Kind::Push;
            plan.receiver = id;
            plan.shot = true;
            plan.push = task;
            plan.push.shooter_id = 0;
            const PushStep st = pusher_step(s, plan.push, wm[i].intercepted_by_opponent());
            goal = st.goal;
            action = st.action;
            if (st.status != PushStatus::Running) plan = {};
            return;
          }
        }
        const ReceiveStep st = receiver_step(s, s.self.pos, true, false);
        goal = st.goal;
        action = ActionKind::Receive;
        return;
      }
      goal = intercept_ball_goal(s);
      action = ActionKind::InterceptBall;
      return;
    }

    // With the ball: the skill selector (rankings cached at the evaluation rate).
    if (evaluate || cached_for != id) {
      cached_for = id;
      SkillValues r{};
      r[static_cast<int>(Skill::Shoot)] = shoot_ranking(s, s.self.pos);
      best_pass_mate = best_pass_target(s, id);
      r[static_cast<int>(Skill::Pass)] =
          best_pass_mate ? pass_ranking(s, s.self.pos, s.mates[best_pass_mate - 1]) : 0.0;
      // Every flat lane blocked: a lob over the blockers, to the mate it ranks best for.
      cached_lob = {};
      if (r[static_cast<int>(Skill::Pass)] <= 0.0) {
        for (const RobotTrack& m : s.mates) {
          if (!m.valid || m.id == id || m.id == p.roles.goalkeeper_id) continue;
          const LobPass lob = lob_pass(s, s.self.pos, m);
          if (lob.found && lob.ranking > cached_lob.ranking) {
            cached_lob = lob;
            best_pass_mate = m.id;
          }
        }
        if (cached_lob.found) r[static_cast<int>(Skill::Pass)] = cached_lob.ranking;
      }
      r[static_cast<int>(Skill::Dribble)] = dribble_ranking(s, dribbled(i));
      r[static_cast<int>(Skill::Lob)] = lob_ranking(s, s.self.pos);
      double best_push = 0.0;
      best_push_mate = 0;
      for (const RobotTrack& m : s.mates) {
        if (!m.valid || m.id == id || m.id == p.roles.goalkeeper_id) continue;
        const PushPlan pp = plan_push(s, s.self.pos, id, push_anchor(m), false);
        if (pp.found && pp.ranking.value > best_push) {
          best_push = pp.ranking.value;
          best_push_mate = m.id;
          cached_push = pp;
        }
      }
      r[static_cast<int>(Skill::Push)] = best_push;
      cached_rankings = r;
    }
    SkillValues r = cached_rankings;
    if (force_shoot == id) {
      selector[i].force(Skill::Shoot);
      r = {};
      r[static_cast<int>(Skill::Shoot)] = 1.0;
    }
    const auto c = selector[i].select(r);
    // The rule's dribble distance is the ball's from where it was caught (DESIGN §3b): no
    // carrying it beyond agents.skill_selector.dribble_limit, whatever the skill's target (the
    // ball sits at the mouth, so a turn moves it too).
    const auto dribble_to = [&](const V2& target) {
      const double heading = heading_to(s.self.pos, s.opp_goal());
      const V2 to_mouth = mouth_at(target, heading) - target;
      const V2 from_catch = target + to_mouth - catch_pos[i];
      const double limit = p.skill_selector.dribble_limit;
      return from_catch.norm() <= limit ? target : V2(catch_pos[i] + from_catch.normalized() * limit - to_mouth);
    };
    // Carrying the ball on is no longer an option once it is at the rule's limits (distance, or
    // standing still with it: a blocked or finished dribble); then it is shot anyway.
    const bool may_carry = dribbled(i) < p.skill_selector.dribble_limit && !must_release(id, t);
    if (!c || (c->skill == Skill::Dribble && !may_carry)) {
      // Nothing ranks: carry the ball towards the goal while the rule allows, then shoot anyway.
      if (!c && may_carry) {
        goal.target = dribble_to(s.self.pos + (s.opp_goal() - s.self.pos).normalized());
        goal.heading = heading_to(s.self.pos, s.opp_goal());
        action = ActionKind::Dribble;
      } else {
        aim_and_kick(s, goal_view(s, s.self.pos).aim, p.kick.shoot_speed, 0.0, goal);
        action = ActionKind::Shoot;
      }
      if (c) {  // the decision stays logged with its rankings
        made = *c;
        choice = &made;
      }
      return;
    }
    made = *c;
    choice = &made;
    switch (c->skill) {
      case Skill::Shoot:
        aim_and_kick(s, goal_view(s, s.self.pos).aim, p.kick.shoot_speed, 0.0, goal);
        action = ActionKind::Shoot;
        break;
      case Skill::Lob:
        aim_and_kick(s, s.opp_goal(), p.kick.lob_speed, p.kick.lob_angle, goal);
        action = ActionKind::Lob;
        break;
      case Skill::Dribble:
        goal.target = dribble_to(s.self.pos + (s.opp_goal() - s.self.pos).normalized() * p.skill_selector.dribble_free_dist);
        goal.heading = heading_to(s.self.pos, s.opp_goal());
        action = ActionKind::Dribble;
        break;
      case Skill::Pass:
      case Skill::Receive: {
        const int mate = best_pass_mate;
        if (mate == 0) break;
        const RobotTrack& m = s.mates[mate - 1];
        if (plan.kind != TeamPlan::Kind::Receive || plan.receiver != mate) start_receive_plan(id, mate);
        if (cached_lob.found) {
          // The receiver takes it where its bounces are low: from the catch point on.
          const V2 u = (m.pos - s.self.pos).normalized();
          plan.lob_catch = s.self.pos + u * cached_lob.catchable_from;
          aim_and_kick(s, m.pos, cached_lob.speed, cached_lob.angle, goal);
          action = ActionKind::LobPass;
          break;
        }
        plan.lob_catch.reset();
        const double d = (m.pos - s.self.pos).norm();
        aim_and_kick(s, m.pos, pass_kick_speed(s, d), 0.0, goal);
        action = ActionKind::Pass;
        break;
      }
      case Skill::Push: {
        const int mate = best_push_mate;
        if (mate == 0) break;
        if (plan.kind != TeamPlan::Kind::Push || plan.receiver != mate)
          start_push_plan(id, mate, s.self.pos, cached_push.poi, cached_push.target, push_anchor(s.mates[mate - 1]).pos);
        plan.push.planned_poi = cached_push.poi;
        plan.push.target = cached_push.target;
        const double speed = kick_speed_for((cached_push.poi - s.self.pos).norm(), p.push.arrival_speed, s.bdf,
                                            p.kick.pass_speed_min, p.kick.pass_speed_max);
        aim_and_kick(s, cached_push.poi, speed, 0.0, goal);
        if (!must_release(id, t)) {
          if (goal.kick && !push_pass_aimed(id, s, cached_push.poi)) goal.kick = false;
          if (!pusher_ready(mate, s.self.pos, cached_push.poi, cached_push.target)) goal.kick = false;
        }
        action = ActionKind::PassForPush;
        break;
      }
    }
    if (goal.kick && (c->skill == Skill::Pass || c->skill == Skill::Push)) {
      plan.shot = true;
      plan.t_shot = t;
      plan.push.shot = true;
      plan.push.shooter = s.self.pos;
      plan.push.t_kick = t;
      plan.push.kick_speed = goal.kick_speed;
      plan.push.kick_dir = V2(std::cos(s.self.theta), std::sin(s.self.theta));
      for (auto& w : wm) {
        w.clear_intercepted();
        if (c->skill == Skill::Push) w.ball_kicked(t, t);
      }
    }
    if (goal.kick && force_shoot == id) force_shoot = 0;
  }
};

TeamAgent::TeamAgent(Team team, const AgentParams& params, const FieldGeometry& field, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(team, params, field, seed)) {}
TeamAgent::~TeamAgent() = default;
TeamAgent::TeamAgent(TeamAgent&&) noexcept = default;
TeamAgent& TeamAgent::operator=(TeamAgent&&) noexcept = default;

Team TeamAgent::team() const { return impl_->team; }

void TeamAgent::on_refbox(const RefboxCommand& command) { impl_->on_refbox(command); }

void TeamAgent::on_observation(const Observation& obs) {
  if (obs.team != impl_->team || obs.id < 1 || obs.id > kRobotsPerTeam) return;
  impl_->wm[obs.id - 1].on_observation(obs);
  impl_->last_obs[obs.id - 1] = std::max(impl_->last_obs[obs.id - 1], obs.t_capture);
}

std::array<DriveCommand, kRobotsPerTeam> TeamAgent::tick(double t) { return impl_->tick(t); }

RobotStatus TeamAgent::status(int id) const {
  if (id < 1 || id > kRobotsPerTeam) return {};
  return impl_->status[id - 1];
}

std::span<const DecisionEvent> TeamAgent::decisions() const { return impl_->events; }

void TeamAgent::set_corner_strategy(CornerStrategy s) { impl_->corner_strategy = s; }
std::optional<Skill> TeamAgent::corner_choice() const { return impl_->corner_choice; }

std::optional<double> TeamAgent::bdf_estimate(int id) const {
  if (id < 1 || id > kRobotsPerTeam) return std::nullopt;
  return impl_->wm[id - 1].bdf_estimate();
}

}  // namespace mslsim::agents
