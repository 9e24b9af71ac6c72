#include "agents/set_plays.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "agents/push_play.h"
#include "agents/role_behaviours.h"

namespace mslsim::agents {

namespace {
double heading_to(const V2& from, const V2& to) { return std::atan2(to.y() - from.y(), to.x() - from.x()); }
// A copy of `s` in per-thread storage that keeps its vectors' capacity: the set-play poses ask
// "what if the ball were at its spot" for every robot on every tick.
Scene& scratch_scene(const Scene& s) {
  thread_local Scene g;
  g = s;
  return g;
}

// The ball of `s` put at the placed ball's spot (at rest, or keeping its velocity) while this
// lives, and the scene's own ball back afterwards: "what if the ball were at its spot" asked of
// a scene that may be changed, without a copy of it.
class PlacedBall {
 public:
  PlacedBall(Scene& s, const V2& spot, bool at_rest) : s_(s), own_(s.ball) {
    s.ball.valid = true;
    s.ball.pos = spot;
    if (at_rest) s.ball.vel = V2::Zero();
  }
  ~PlacedBall() { s_.ball = own_; }
  PlacedBall(const PlacedBall&) = delete;
  PlacedBall& operator=(const PlacedBall&) = delete;

 private:
  Scene& s_;
  const BallBelief own_;
};
}  // namespace

double keep_distance(const SetPiece& sp, const SetPlayParams& p) {
  if (sp.kind == RefboxCommandKind::DropBall) return kDroppedBallDistance + p.distance_margin;
  return (sp.ours ? kTeammateDistance : kOpponentDistance) + p.distance_margin;
}

V2 keep_clear(const V2& target, const V2& ball, double dist) {
  const V2 d = target - ball;
  const double len = d.norm();
  if (len >= dist) return target;
  const V2 dir = len > 0.0 ? V2(d / len) : V2(0.0, -1.0);
  return ball + dir * dist;
}

V2 corner_spot(const SetPiece& sp, const SetPlayParams& p, const FieldGeometry& f) {
  const double side = sp.ball.x() >= 0.0 ? 1.0 : -1.0;
  return {side * p.corner_receiver_x, f.half_length() - p.corner_receiver_dist};
}

V2 taker_aim(const SetPiece& sp, const Scene& s, const V2& assist) {
  if (sp.kind == RefboxCommandKind::Corner) return corner_spot(sp, s.params->set_play, *s.field);
  if (sp.kind == RefboxCommandKind::Penalty) return s.opp_goal();
  return assist;
}

bool taker_aim_uses_assist(const SetPiece& sp) {
  return sp.kind != RefboxCommandKind::Corner && sp.kind != RefboxCommandKind::Penalty;
}

bool set_play_pose_uses_assist(Role role, const SetPiece& sp) {
  switch (role) {
    case Role::AttackerMain: return sp.ours && sp.kind != RefboxCommandKind::DropBall && taker_aim_uses_assist(sp);
    case Role::AttackerAssist:
      return !(sp.ours && sp.kind == RefboxCommandKind::Corner) && sp.kind != RefboxCommandKind::Kickoff;
    default: return false;
  }
}

strategy::RobotPose taker_pose(const V2& ball, const V2& aim, const AgentParams& p) {
  const V2 d = aim - ball;
  const V2 dir = d.norm() > 0.0 ? V2(d.normalized()) : V2(0.0, 1.0);
  strategy::RobotPose pose;
  pose.pos = ball - dir * (p.robot.front_offset + p.robot.ball_radius + p.kick.reach);
  pose.heading = std::atan2(dir.y(), dir.x());
  return pose;
}

V2 set_piece_mark_spot(const Scene& s, const SetPiece& sp, int k) {
  const AgentParams& p = *s.params;
  const V2 goal = s.own_goal();
  // The taker (the opponent nearest the ball) is kept away by the rule distance; the others
  // near our goal are the corner play's receivers: mark them, nearest to our goal first.
  const strategy::Circle* taker = nullptr;
  for (const auto& o : s.opponents)
    if (!taker || (o.centre - sp.ball).norm() < (taker->centre - sp.ball).norm()) taker = &o;
  // Insertion by distance to our goal (a handful of robots).
  std::array<V2, 2 * kRobotsPerTeam> threats{};
  int n = 0;
  for (const auto& o : s.opponents) {
    if (&o == taker || (o.centre - goal).norm() > p.defence.mark_zone || n >= static_cast<int>(threats.size()))
      continue;
    int at = n++;
    while (at > 0 && (threats[at - 1] - goal).norm() > (o.centre - goal).norm()) {
      threats[at] = threats[at - 1];
      --at;
    }
    threats[at] = o.centre;
  }
  if (k < n && p.defence.set_piece_man_marking) {
    const V2 d = goal - threats[k];
    return threats[k] + d.normalized() * std::min(p.defence.mark_dist, 0.5 * d.norm());
  }
  // Nobody to mark: cover a post at the defender's distance, near post first.
  const double side = (sp.ball.x() >= 0.0 ? 1.0 : -1.0) * (k == 0 ? 1.0 : -1.0);
  return {side * 0.5 * s.field->goal_width, goal.y() + p.defence.block_dist};
}

strategy::RobotPose set_play_pose(Role role, const SetPiece& sp, const Scene& s, const V2& assist) {
  return set_play_pose(role, sp, scratch_scene(s), assist);
}

strategy::RobotPose set_play_pose(Role role, const SetPiece& sp, Scene& s, const V2& assist) {
  const AgentParams& p = *s.params;
  const FieldGeometry& f = *s.field;
  const double keep = keep_distance(sp, p.set_play);
  const bool kickoff = sp.kind == RefboxCommandKind::Kickoff;
  strategy::RobotPose pose;
  V2 target = V2::Zero();
  switch (role) {
    case Role::Goalkeeper: {
      const PlacedBall placed(s, sp.ball, true);  // the keeper covers the placed ball
      target = goalkeeper_step(s).goal.target;
      break;
    }
    case Role::AttackerMain:
      if (sp.ours && sp.kind != RefboxCommandKind::DropBall) {
        return taker_pose(sp.ball, taker_aim(sp, s, assist), p);
      }
      // Passive: between the ball and the own goal at the rule distance.
      target = sp.ball + (s.own_goal() - sp.ball).normalized() * keep;
      break;
    case Role::AttackerAssist:
      if (sp.ours && sp.kind == RefboxCommandKind::Corner) target = corner_spot(sp, p.set_play, f);
      else if (kickoff) target = V2(sp.ball.x() + p.set_play.distance_margin + kTeammateDistance,
                                    -p.robot.radius - p.set_play.distance_margin);
      else target = assist;
      break;
    case Role::DefenderMain: {
      const PlacedBall placed(s, sp.ball, false);
      target = block_spot(s);
      break;
    }
    case Role::DefenderAssist:
    case Role::DefenderAssist2: {
      const int k = role == Role::DefenderAssist ? 0 : 1;
      if (!sp.ours) {
        target = set_piece_mark_spot(s, sp, k);
        break;
      }
      const PlacedBall placed(s, sp.ball, false);
      target = mark_spot(s, k);
      break;
    }
  }
  target = keep_clear(target, sp.ball, keep);
  if (kickoff) target.y() = std::min(target.y(), -p.robot.radius - p.set_play.distance_margin);
  // Keep on the field.
  const double hx = f.half_width() - p.robot.radius, hy = f.half_length() - p.robot.radius;
  target.x() = std::clamp(target.x(), -hx, hx);
  target.y() = std::clamp(target.y(), -hy, hy);
  target = keep_clear(target, sp.ball, keep);  // the clamp must not bring it back inside
  pose.pos = target;
  pose.heading = heading_to(target, sp.ball);
  return pose;
}

}  // namespace mslsim::agents

namespace mslsim::agents {

void separate_targets(std::span<V2> targets, std::span<const bool> movable, const V2& ball,
                      double keep, double separation, const V2& bounds) {
  const auto free_at = [&](const V2& q, std::size_t upto) {
    if (std::abs(q.x()) > bounds.x() || std::abs(q.y()) > bounds.y()) return false;
    for (std::size_t j = 0; j < upto; ++j)
      if ((targets[j] - q).norm() < separation) return false;
    return true;
  };
  // Candidate offsets tried in growing steps on both sides: a tenth of the separation each.
  constexpr int kSteps = 60;
  for (std::size_t i = 1; i < targets.size(); ++i) {
    if (!movable[i] || free_at(targets[i], i)) continue;
    const V2 from_ball = targets[i] - ball;
    const bool on_circle = std::abs(from_ball.norm() - keep) < 0.5 * separation;
    const double step = 0.1 * separation;
    // The same for every candidate (computed once; the candidates are bit-identical).
    const double a0 = on_circle ? std::atan2(from_ball.y(), from_ball.x()) : 0.0;
    const V2 dir = from_ball.norm() > 0.0 ? V2(from_ball.normalized()) : V2(1.0, 0.0);
    // On the circle, each candidate's exact place needs a cosine and a sine. A running rotation
    // gives it to within ~1e-14 m: a candidate that is taken by more than kSure there is taken
    // exactly too, and only the others are computed exactly (the same candidates, the same
    // choice).
    constexpr double kSure = 1e-9;  // m
    const double turn = step / keep;
    const V2 step_rot(std::cos(turn), std::sin(turn));
    std::array<V2, 2> approx{V2(std::cos(a0), std::sin(a0)), V2(std::cos(a0), std::sin(a0))};
    const auto surely_taken = [&](const V2& q) {
      if (std::abs(q.x()) > bounds.x() + kSure || std::abs(q.y()) > bounds.y() + kSure) return true;
      for (std::size_t j = 0; j < i; ++j)
        if ((targets[j] - q).norm() < separation - kSure) return true;
      return false;
    };
    for (int k = 1; k <= kSteps; ++k) {
      bool placed = false;
      for (const double side : {1.0, -1.0}) {
        V2 q;
        if (on_circle) {
          // Rotate the running direction by one step towards this side.
          V2& r = approx[side > 0.0 ? 0 : 1];
          const double sy = side * step_rot.y();
          r = V2(r.x() * step_rot.x() - r.y() * sy, r.x() * sy + r.y() * step_rot.x());
          if (surely_taken(ball + keep * r)) continue;
          const double a = a0 + side * k * step / keep;
          q = ball + keep * V2(std::cos(a), std::sin(a));
        } else {
          q = targets[i] + side * k * step * V2(-dir.y(), dir.x());
        }
        if (free_at(q, i)) {
          targets[i] = q;
          placed = true;
          break;
        }
      }
      if (placed) break;
    }
  }
}

}  // namespace mslsim::agents

namespace mslsim::agents {

double lane_margin(const V2& from, const V2& to, std::span<const strategy::Circle> opponents,
                   const LaneThreat& threat, double stop_below) {
  double least = std::numeric_limits<double>::infinity();
  const V2 d = to - from;
  const double len2 = d.squaredNorm();
  const double len = std::sqrt(len2);
  // At lane fraction u: the gap to the opponent less how far it gets towards that point before
  // the ball does (it reacts, then accelerates). Its reach grows along the lane, so the least
  // may lie beyond the nearest point: the nearest point and samples along the lane.
  const auto reach_at = [&](double u) {
    const double moving = std::max(0.0, u * len / threat.ball_speed - threat.reaction);
    return 0.5 * threat.accel * moving * moving;
  };
  const auto gap_at = [&](const strategy::Circle& o, double u) {
    return (from + u * d - o.centre).norm() - o.radius - threat.ball_radius;
  };
  const auto margin_at = [&](const strategy::Circle& o, double u) { return gap_at(o, u) - reach_at(u); };
  const double most_reach = reach_at(1.0);
  // First every opponent's nearest point (cheap), so that the least is low before the costly
  // search along the lane starts and prunes more of it.
  constexpr std::size_t kMaxOpponents = 16;
  std::array<double, kMaxOpponents> nearest_gap{};
  const std::size_t n = std::min(opponents.size(), kMaxOpponents);
  for (std::size_t k = 0; k < opponents.size(); ++k) {
    const strategy::Circle& o = opponents[k];
    const double nearest = len2 > 0.0 ? std::clamp((o.centre - from).dot(d) / len2, 0.0, 1.0) : 0.0;
    const double gap_nearest = gap_at(o, nearest);
    if (k < n) nearest_gap[k] = gap_nearest;
    least = std::min(least, gap_nearest - reach_at(nearest));
    if (least < stop_below) return least;
  }
  for (std::size_t k = 0; k < opponents.size(); ++k) {
    const strategy::Circle& o = opponents[k];
    double gap_nearest = 0.0;
    if (k < n) {
      gap_nearest = nearest_gap[k];
    } else {
      const double nearest = len2 > 0.0 ? std::clamp((o.centre - from).dot(d) / len2, 0.0, 1.0) : 0.0;
      gap_nearest = gap_at(o, nearest);
    }
    // No point of the lane can be worse than its nearest gap less the most reach: skip it.
    if (gap_nearest - most_reach >= least) continue;
    int best = 0;
    double best_value = std::numeric_limits<double>::infinity();
    for (int k2 = 0; k2 <= kLaneSamples; ++k2) {
      const double v = margin_at(o, static_cast<double>(k2) / kLaneSamples);
      if (v < best_value) {
        best_value = v;
        best = k2;
      }
    }
    // Refined between the best sample's neighbours (golden section: smooth there) ...
    double lo = std::max(0.0, (best - 1.0) / kLaneSamples), hi = std::min(1.0, (best + 1.0) / kLaneSamples);
    least = std::min(least, best_value);
    if (least < stop_below) return least;
    // ... unless no point there can be worse than the nearest gap less the reach at its end.
    if (gap_nearest - reach_at(hi) >= least) continue;
    constexpr double kGolden = 0.6180339887498949;
    for (int it = 0; it < kLaneRefinements; ++it) {
      const double a = hi - kGolden * (hi - lo), b = lo + kGolden * (hi - lo);
      if (margin_at(o, a) < margin_at(o, b)) hi = b;
      else lo = a;
    }
    least = std::min(least, margin_at(o, 0.5 * (lo + hi)));
    if (least < stop_below) return least;
  }
  return least;
}

double corner_lane_margin(const Scene& s, const SetPiece& sp, const V2& spot, double stop_below) {
  const AgentParams& p = *s.params;
  const LaneThreat threat{p.robot.ball_radius, p.kick.pass_speed_max, p.set_play.defender_reaction, p.robot.max_accel};
  // A push's POI lies towards the goal from the pusher: the pass goes there.
  const V2 poi = spot + (s.opp_goal() - spot).normalized() * planned_poi_distance(p.push);
  const double to_spot = lane_margin(sp.ball, spot, s.opponents, threat, stop_below);
  if (to_spot < stop_below) return to_spot;
  return std::min(to_spot, lane_margin(sp.ball, poi, s.opponents, threat, stop_below));
}

V2 best_corner_spot(const Scene& s, const SetPiece& sp, const V2& nominal, const V2& current, double drift_cost) {
  const AgentParams& p = *s.params;
  const FieldGeometry& f = *s.field;
  const double search = p.set_play.corner_spot_search;
  const auto score = [&](const V2& q) {
    return std::min(corner_lane_margin(s, sp, q), p.set_play.corner_lane_clearance) -
           drift_cost * (q - nominal).norm();
  };
  const double y_max = f.half_length() - f.goal_area_depth - p.robot.radius;
  const double x_max = f.half_width() - p.robot.radius;
  V2 best = current;
  double best_score = score(current) + p.set_play.corner_spot_keep_bonus;
  // The grid in the order of growing drift, so that a good spot is found early and the many
  // that cannot beat it are skipped; the winner is the one the row-by-row scan would keep (the
  // first of the best in that order: ties go to the lower scan index).
  struct Candidate {
    V2 q;
    double drift;
    int index;  // in the row-by-row scan
  };
  constexpr int kMaxCandidates = 41 * 41;
  std::array<Candidate, kMaxCandidates> cand;
  int m = 0;
  const int n = std::min(static_cast<int>(std::floor(search / p.set_play.corner_spot_grid)), 20);
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      const V2 q = nominal + p.set_play.corner_spot_grid * V2(i, j);
      if ((q - nominal).norm() > search || q.y() > y_max || std::abs(q.x()) > x_max) continue;
      if ((q - sp.ball).norm() < keep_distance(sp, p.set_play)) continue;
      cand[m] = {q, drift_cost * (q - nominal).norm(), m};
      ++m;
    }
  }
  std::stable_sort(cand.begin(), cand.begin() + m,
                   [](const Candidate& a, const Candidate& b) { return a.drift < b.drift; });
  int best_index = -1;  // the current spot comes before the scan
  for (int k = 0; k < m; ++k) {
    const Candidate& c = cand[k];
    // A score is at most the clearance sought less the drift: skip what cannot win, and stop
    // judging a lane once it cannot.
    const double bound = p.set_play.corner_lane_clearance - c.drift;
    if (bound < best_score || (bound == best_score && c.index > best_index)) continue;
    const double v = std::min(corner_lane_margin(s, sp, c.q, best_score + c.drift), p.set_play.corner_lane_clearance) - c.drift;
    if (v > best_score || (v == best_score && c.index < best_index)) {
      best_score = v;
      best = c.q;
      best_index = c.index;
    }
  }
  return best;
}

}  // namespace mslsim::agents
