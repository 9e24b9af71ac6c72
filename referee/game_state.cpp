// The referee's game state machine (docs/design.md §3b): halves and half time; STOP, set-piece
// command with the placed ball, positioning, START; ball in play; goals, outs, fouls and a stuck
// game lead back to STOP. The rule decisions themselves are the pure functions of referee/rules.h.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "referee/referee.h"
#include "referee/rules.h"

namespace mslsim::referee {

namespace {
// Simulated time is a sum of fixed steps; comparisons of "time is up" absorb its rounding.
constexpr double kTimeEpsilon = 1e-9;

bool is_set_piece(RefboxCommandKind k) {
  switch (k) {
    case RefboxCommandKind::Kickoff:
    case RefboxCommandKind::Freekick:
    case RefboxCommandKind::Goalkick:
    case RefboxCommandKind::Throwin:
    case RefboxCommandKind::Corner:
    case RefboxCommandKind::Penalty:
    case RefboxCommandKind::DropBall: return true;
    default: return false;
  }
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("referee: " + what);
}

Vec2 ball_of(const engine::WorldState& s) { return {s.ball.x, s.ball.y}; }
double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }
}  // namespace

Referee::Referee(const RefereeParams& params, const FieldGeometry& field, double ball_radius)
    : params_(params), field_(field), ball_radius_(ball_radius) {
  require(params.goalkeeper_id >= 1 && params.goalkeeper_id <= kRobotsPerTeam,
          "goalkeeper_id must be 1.." + std::to_string(kRobotsPerTeam));
  require(params.half_duration > 0.0, "half_duration must be > 0");
  require(params.half_time_break >= 0.0 && params.stop_duration >= 0.0 &&
              params.positioning_min_time >= 0.0 &&
              params.positioning_time >= params.positioning_min_time,
          "set-piece timing must be >= 0 and positioning_time >= positioning_min_time");
  require(params.kick_limit > 0.0 && params.in_play_distance > 0.0 && params.stuck_time > 0.0 &&
              params.stuck_distance > 0.0,
          "kick_limit, in_play_distance, stuck_time and stuck_distance must be > 0");
  require(params.max_intrusion_fraction > 0.0 && params.max_dribble_distance > 0.0 &&
              params.max_backward_dribble > 0.0 && params.max_hold_still_time > 0.0,
          "ball-handling limits must be > 0");
  require(field.length > 0.0 && field.width > 0.0, "field dimensions must be > 0");
  require(ball_radius > 0.0, "ball radius must be > 0");
}

Referee::Referee(const RefereeParams& params, const engine::EngineParams& engine)
    : Referee(params, engine.field, engine.ball.radius) {}

std::optional<Team> Referee::taker_team() const {
  if (!set_piece_) return std::nullopt;
  return set_piece_->team;
}

std::optional<RobotRef> Referee::last_touch() const {
  if (!last_touch_) return std::nullopt;
  return last_touch_->robot;
}

Referee::RobotTrack& Referee::track(Team team, int id) {
  const int i = (team == Team::Home ? 0 : kRobotsPerTeam) + std::clamp(id, 1, kRobotsPerTeam) - 1;
  return tracks_[i];
}

void Referee::clear_output() { out_.clear(); }

void Referee::emit_command(const engine::WorldState& s, RefboxCommandKind kind,
                           std::optional<Team> team, std::optional<Vec2> placed_ball) {
  RefereeEvent e;
  e.kind = RefereeEventKind::Refbox;
  e.t = s.t;
  e.command.kind = kind;
  e.command.team = team;
  e.command.ball = placed_ball.value_or(ball_of(s));
  e.command.t = s.t;
  e.places_ball = placed_ball.has_value();
  e.ball = s.ball;
  if (placed_ball)
    e.ball = engine::BallState{placed_ball->x, placed_ball->y, 0.0, 0.0, 0.0, 0.0, false};
  e.robots = s.robots;
  last_command_ = e.command;
  out_.push_back(std::move(e));
}

void Referee::call_restart(const engine::WorldState& s, const Restart& r) {
  emit_command(s, RefboxCommandKind::Stop, std::nullopt, std::nullopt);
  mode_ = PlayMode::Stopped;
  pending_ = r;
  pending_at_ = s.t + params_.stop_duration;
  set_piece_.reset();
  taken_ = false;
}

void Referee::give_set_piece(const engine::WorldState& s, const Restart& r) {
  emit_command(s, r.kind, r.team, r.ball);
  set_piece_ = last_command_;
  mode_ = PlayMode::SetPiece;
  positioning_start_ = s.t;
  placed_since_.reset();
  spot_ = r.ball;
  restart_team_ = r.team;
  restart_direct_ = r.kind == RefboxCommandKind::Penalty;
  pending_.reset();
  taken_ = false;
}

bool Referee::ball_displaced(const engine::WorldState& s) const {
  return s.ball.in_goal || dist(ball_of(s), spot_) > params_.placement_tolerance;
}

void Referee::give_start(const engine::WorldState& s) {
  // A ball that was moved during positioning goes back to its spot with START.
  const bool displaced = ball_displaced(s);
  emit_command(s, RefboxCommandKind::Start, std::nullopt,
               displaced ? std::optional<Vec2>(spot_) : std::nullopt);
  mode_ = PlayMode::Play;
  start_t_ = s.t;
  start_ball_ = displaced ? spot_ : ball_of(s);
  taken_ = false;
  kicker_.reset();
  kicker_alone_ = true;
  touchers_.clear();
  last_touch_.reset();
  progress_point_ = start_ball_;
  progress_t_ = s.t;
  for (auto& tr : tracks_) tr = RobotTrack{};
  crowded_since_[0].reset();
  crowded_since_[1].reset();
  if (set_piece_ && set_piece_->kind == RefboxCommandKind::DropBall) {
    // A dropped ball is in play at once; no team takes it.
    RefereeEvent e;
    e.kind = RefereeEventKind::SetPieceTaken;
    e.t = s.t;
    e.x = spot_.x;
    e.y = spot_.y;
    out_.push_back(std::move(e));
    taken_ = true;
    set_piece_.reset();
  }
}

std::span<const RefereeEvent> Referee::begin_match(const engine::WorldState& s) {
  clear_output();
  score_ = {};
  half_ = 1;
  half_start_ = s.t;
  match_clock_ = true;
  emit_command(s, RefboxCommandKind::FirstHalf, std::nullopt, std::nullopt);
  give_set_piece(s, kickoff_restart(params_.first_kickoff));
  return out_;
}

std::span<const RefereeEvent> Referee::begin_set_piece(const engine::WorldState& s,
                                                       RefboxCommandKind kind,
                                                       std::optional<Team> team, Vec2 ball) {
  require(is_set_piece(kind),
          "begin_set_piece needs a set-piece command, got " + std::string(to_string(kind)));
  require(team.has_value() == (kind != RefboxCommandKind::DropBall),
          "a set piece names its team (a dropped ball has none)");
  require(in_field(field_, ball), "the set-piece ball must be inside the field");
  clear_output();
  score_ = {};
  half_ = 1;
  half_start_ = s.t;
  match_clock_ = false;  // an episode has no halves
  give_set_piece(s, Restart{kind, team, ball});
  return out_;
}

void Referee::end_half(const engine::WorldState& s) {
  if (last_command_.kind != RefboxCommandKind::Stop) {
    emit_command(s, RefboxCommandKind::Stop, std::nullopt, std::nullopt);
  }
  set_piece_.reset();
  taken_ = false;
  if (half_ == 1) {
    emit_command(s, RefboxCommandKind::HalfTime, std::nullopt, std::nullopt);
    mode_ = PlayMode::HalfTime;
    pending_ = kickoff_restart(other(params_.first_kickoff));
    pending_at_ = s.t + params_.half_time_break;
  } else {
    emit_command(s, RefboxCommandKind::EndGame, std::nullopt, std::nullopt);
    mode_ = PlayMode::Ended;
    pending_.reset();
  }
}

void Referee::update_set_piece(const engine::WorldState& s) {
  const double elapsed = s.t - positioning_start_;
  // Distances count from the ball where it is (a taker may nudge it within the placement
  // tolerance), or from its spot when START will put it back there.
  const Vec2 ball = ball_displaced(s) ? spot_ : ball_of(s);
  const auto close =
      too_close_robots(field_, params_, set_piece_->kind, set_piece_->team, ball, s.robots);
  // Placed: the distances hold and the robots have stopped moving (a referee waits for both),
  // and have for placed_hold: a robot that merely passes through zero speed is not standing.
  const bool settled =
      std::none_of(s.robots.begin(), s.robots.end(), [&](const engine::RobotState& r) {
        return r.active && std::hypot(r.vx, r.vy) > params_.placed_speed;
      });
  if (close.empty() && settled) {
    if (!placed_since_) placed_since_ = s.t;
  } else {
    placed_since_.reset();
  }
  if (elapsed + kTimeEpsilon < params_.positioning_min_time) return;
  if (placed_since_ && s.t - *placed_since_ + kTimeEpsilon >= params_.placed_hold) {
    give_start(s);
    return;
  }
  if (elapsed + kTimeEpsilon < params_.positioning_time) return;
  // Time is over: START anyway, and record who was still too close.
  for (Team t : {Team::Home, Team::Away}) {
    RefereeEvent e;
    e.kind = RefereeEventKind::TooClose;
    e.t = s.t;
    e.team = t;
    e.x = spot_.x;
    e.y = spot_.y;
    for (const auto& r : close) {
      if (r.team == t) e.ids.push_back(r.id);
    }
    if (!e.ids.empty()) out_.push_back(std::move(e));
  }
  give_start(s);
}

void Referee::foul(const engine::WorldState& s, RobotRef offender, FoulRule rule, Vec2 where) {
  RefereeEvent e;
  e.kind = RefereeEventKind::Foul;
  e.t = s.t;
  e.team = offender.team;
  e.robot = offender;
  e.rule = rule;
  e.x = where.x;
  e.y = where.y;
  out_.push_back(std::move(e));
  call_restart(s, foul_restart(field_, params_, offender.team, where, rule == FoulRule::Charging));
}

bool Referee::handle_touch(const engine::WorldState& s, const engine::Event& e) {
  const RobotRef ref{e.team, e.id};
  if (taken_ && kicker_ && kicker_alone_) {
    if (ref == *kicker_) {
      // FIFA Law 13.3 (MSL set pieces follow it): the kicker touched the ball again before
      // another robot did — free kick for the opponents where it happened.
      foul(s, ref, FoulRule::DoubleTouch, {e.x, e.y});
      return true;
    }
    kicker_alone_ = false;
  }
  if (!taken_ && set_piece_) {
    if (!kicker_ && restart_team_ && ref.team == *restart_team_) {
      kicker_ = ref;
    } else if (!kicker_ || !(ref == *kicker_)) {
      // Another robot played the ball before it moved 0.5 m: it is in play now.
      kicker_alone_ = false;
      RefereeEvent t;
      t.kind = RefereeEventKind::SetPieceTaken;
      t.t = s.t;
      t.team = restart_team_;
      t.robot = kicker_;
      t.x = e.x;
      t.y = e.y;
      out_.push_back(std::move(t));
      taken_ = true;
      set_piece_.reset();
    }
  }
  if (!restart_team_ && touchers_.empty()) restart_team_ = ref.team;  // the dropped ball's taker
  if (std::find(touchers_.begin(), touchers_.end(), ref) == touchers_.end()) {
    touchers_.push_back(ref);
  }
  const auto* r = find_robot(s.robots, ref.team, ref.id);
  last_touch_ = TouchRecord{ref, r ? Vec2{r->x, r->y} : Vec2{e.x, e.y}, e.t};
  return false;
}

bool Referee::continuous_checks(const engine::WorldState& s) {
  const Vec2 ball = ball_of(s);
  for (const auto& r : s.robots) {
    if (!r.active || r.id < 1 || r.id > kRobotsPerTeam) continue;
    RobotTrack& tr = track(r.team, r.id);
    const RobotRef ref{r.team, r.id};
    if (r.has_ball) {
      if (!tr.holding) {
        tr.holding = true;
        tr.catch_point = ball;
        tr.still_since.reset();
      }
      const Pose pose{r.x, r.y, r.theta};
      if (hull_intrusion(pose, ball, ball_radius_) >
          params_.max_intrusion_fraction * 2.0 * ball_radius_) {
        foul(s, ref, FoulRule::BallInHull, ball);
        return true;
      }
      if (dribble_distance(tr.catch_point, ball) > params_.max_dribble_distance) {
        foul(s, ref, FoulRule::DribbleDistance, ball);
        return true;
      }
      if (backward_dribble(tr.catch_point, ball, r.theta) > params_.max_backward_dribble) {
        foul(s, ref, FoulRule::DribbleBackwards, ball);
        return true;
      }
      if (standing_still(r, params_.still_speed, params_.still_omega)) {
        if (!tr.still_since) tr.still_since = s.t;
        if (s.t - *tr.still_since > params_.max_hold_still_time + kTimeEpsilon) {
          foul(s, ref, FoulRule::HoldingStill, ball);
          return true;
        }
      } else {
        tr.still_since.reset();
      }
    } else {
      tr.holding = false;
      tr.still_since.reset();
    }

    const Vec2 at{r.x, r.y};
    if (r.id != params_.goalkeeper_id && in_penalty_area(field_, r.team, at)) {
      if (!tr.in_own_penalty_area_since) tr.in_own_penalty_area_since = s.t;
    } else {
      tr.in_own_penalty_area_since.reset();
    }
    if (in_goal_area(field_, other(r.team), at)) {
      if (!tr.in_opponent_goal_area_since) tr.in_opponent_goal_area_since = s.t;
      if (s.t - *tr.in_opponent_goal_area_since > params_.area_violation_time + kTimeEpsilon) {
        foul(s, ref, FoulRule::GoalAreaIntrusion, at);
        return true;
      }
    } else {
      tr.in_opponent_goal_area_since.reset();
    }
  }

  // At most one robot besides the goalkeeper in its own penalty area; the latest to enter
  // is the offender.
  for (Team team : {Team::Home, Team::Away}) {
    const int ti = team == Team::Home ? 0 : 1;
    int inside = 0;
    std::optional<RobotRef> latest;
    double latest_since = 0.0;
    for (int id = 1; id <= kRobotsPerTeam; ++id) {
      const auto& since = track(team, id).in_own_penalty_area_since;
      const auto* r = find_robot(s.robots, team, id);
      if (!since || r == nullptr || !r->active) continue;
      ++inside;
      if (!latest || *since >= latest_since) {
        latest = RobotRef{team, id};
        latest_since = *since;
      }
    }
    if (inside < 2) {
      crowded_since_[ti].reset();
      continue;
    }
    if (!crowded_since_[ti]) crowded_since_[ti] = s.t;
    if (s.t - *crowded_since_[ti] > params_.area_violation_time + kTimeEpsilon) {
      const auto* r = find_robot(s.robots, latest->team, latest->id);
      foul(s, *latest, FoulRule::PenaltyAreaCrowded, {r->x, r->y});
      return true;
    }
  }
  return false;
}

void Referee::update_play(const engine::WorldState& s, std::span<const engine::Event> events) {
  // A goal wins over a line crossing reported in the same step.
  for (const auto& e : events) {
    if (e.kind != engine::EventKind::GoalEntered) continue;
    GoalContext ctx;
    if (last_touch_) {
      ctx.last_touch = last_touch_->robot;
      ctx.last_touch_robot_position = last_touch_->robot_position;
    }
    // Every MSL restart is indirect except the penalty, which may score directly.
    ctx.restart_team = restart_direct_ ? std::nullopt : restart_team_;
    ctx.touchers = touchers_;
    const GoalDecision d = judge_goal(field_, params_, ball_radius_, {e.x, e.y}, e.z, ctx);
    RefereeEvent g;
    g.kind = RefereeEventKind::Goal;
    g.t = s.t;
    g.team = d.credited;
    g.robot = d.scorer;
    g.valid = d.valid;
    g.reason = d.reason;
    g.x = e.x;
    g.y = e.y;
    out_.push_back(std::move(g));
    if (d.valid) {
      (d.credited == Team::Home ? score_.home : score_.away) += 1;
      call_restart(s, d.restart);
      emit_command(s, RefboxCommandKind::Goal, d.credited, std::nullopt);
    } else {
      call_restart(s, d.restart);
    }
    return;
  }

  for (const auto& e : events) {
    switch (e.kind) {
      case engine::EventKind::Touch:
        if (handle_touch(s, e)) return;
        break;
      case engine::EventKind::LineCrossed: {
        RefereeEvent o;
        o.kind = RefereeEventKind::Out;
        o.t = s.t;
        o.line = e.line;
        o.x = e.x;
        o.y = e.y;
        o.robot = last_touch();
        out_.push_back(std::move(o));
        const auto who = last_touch();
        call_restart(s, out_of_play_restart(field_, params_, e.line, {e.x, e.y},
                                            who ? std::optional<Team>(who->team) : std::nullopt));
        return;
      }
      case engine::EventKind::RobotContact: {
        Vec2 where;
        if (const auto offender = charging_offender(e, s.robots, previous_robots_,
                                                    params_.charging_closing_speed, &where)) {
          foul(s, *offender, FoulRule::Charging, where);
          return;
        }
        break;
      }
      default: break;
    }
  }

  if (!taken_) {
    const bool held = std::any_of(s.robots.begin(), s.robots.end(),
                                  [](const engine::RobotState& r) { return r.has_ball; });
    // In play once the free ball is 0.5 m from where it lay at START.
    const bool moved = !held && dist(ball_of(s), start_ball_) >= params_.in_play_distance;
    const bool timeout = s.t - start_t_ + kTimeEpsilon >= params_.kick_limit;
    if (moved || timeout) {
      RefereeEvent t;
      t.kind = RefereeEventKind::SetPieceTaken;
      t.t = s.t;
      t.team = restart_team_;
      t.robot = moved ? kicker_ : std::nullopt;
      t.by_timeout = !moved;
      t.x = s.ball.x;
      t.y = s.ball.y;
      out_.push_back(std::move(t));
      taken_ = true;
      if (!moved) kicker_.reset();  // nobody kicked: no double-touch restriction
      set_piece_.reset();
    }
  }

  if (continuous_checks(s)) return;

  if (taken_) {
    const Vec2 ball = ball_of(s);
    if (dist(ball, progress_point_) >= params_.stuck_distance) {
      progress_point_ = ball;
      progress_t_ = s.t;
    } else if (s.t - progress_t_ > params_.stuck_time + kTimeEpsilon) {
      call_restart(s, dropped_ball_restart(field_, params_, ball));
    }
  }
}

std::span<const RefereeEvent> Referee::update(const engine::WorldState& s,
                                              std::span<const engine::Event> events) {
  clear_output();
  switch (mode_) {
    case PlayMode::Play: update_play(s, events); break;
    case PlayMode::SetPiece: update_set_piece(s); break;
    case PlayMode::Stopped:
      if (pending_ && s.t + kTimeEpsilon >= pending_at_) give_set_piece(s, *pending_);
      break;
    case PlayMode::HalfTime:
      if (pending_ && s.t + kTimeEpsilon >= pending_at_) {
        half_ = 2;
        half_start_ = s.t;
        emit_command(s, RefboxCommandKind::SecondHalf, std::nullopt, std::nullopt);
        give_set_piece(s, *pending_);
      }
      break;
    case PlayMode::Ended: break;
  }
  if (match_clock_ && mode_ != PlayMode::HalfTime && mode_ != PlayMode::Ended &&
      s.t - half_start_ + kTimeEpsilon >= params_.half_duration) {
    end_half(s);
  }
  previous_robots_ = s.robots;
  return out_;
}

}  // namespace mslsim::referee
