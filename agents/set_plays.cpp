#include "agents/set_plays.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "agents/ball_actions.h"
#include "agents/push_play.h"
#include "agents/role_behaviours.h"

namespace mslsim::agents {

namespace {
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
  if (sp.kind == RefboxCommandKind::DropBall) return p.dropped_ball_distance + p.distance_margin;
  return (sp.ours ? p.teammate_distance : p.opponent_distance) + p.distance_margin;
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
    case Role::AttackerMain:
      return sp.ours && sp.kind != RefboxCommandKind::DropBall && taker_aim_uses_assist(sp);
    case Role::AttackerAssist:
      return !(sp.ours && sp.kind == RefboxCommandKind::Corner) &&
             sp.kind != RefboxCommandKind::Kickoff;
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
    if (&o == taker || (o.centre - goal).norm() > p.defence.mark_zone ||
        n >= static_cast<int>(threats.size()))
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
      if (sp.ours && sp.kind == RefboxCommandKind::Corner)
        target = corner_spot(sp, p.set_play, f);
      else if (kickoff)
        target = V2(sp.ball.x() + p.set_play.distance_margin + p.set_play.teammate_distance,
                    -p.robot.radius - p.set_play.distance_margin);
      else
        target = assist;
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

TeamSetPlay team_set_play_poses(const SetPiece& live, const RoleTable& roles,
                                const std::array<bool, kRobotsPerTeam>& active, int taker,
                                std::array<Scene, kRobotsPerTeam>& scenes,
                                const AssistSpot& assist) {
  TeamSetPlay out;
  const auto add = [&](int i) {
    if (std::find(out.order.begin(), out.order.begin() + out.n, i) == out.order.begin() + out.n)
      out.order[out.n++] = i;
  };
  if (taker != 0 && active[taker - 1]) add(taker - 1);
  for (int r = 0; r < kRoleCount; ++r)
    for (int i = 0; i < kRobotsPerTeam; ++i)
      if (active[i] && roles[i] && static_cast<int>(*roles[i]) == r) add(i);
  for (int k = 0; k < out.n; ++k) {
    const int i = out.order[k];
    const Role role = *roles[i];
    out.poses[i] =
        set_play_pose(role, live, scenes[i],
                      set_play_pose_uses_assist(role, live) ? assist.get() : V2(V2::Zero()));
  }
  return out;
}

std::array<strategy::RobotPose, kRobotsPerTeam> separate_set_play_poses(
    const TeamSetPlay& team, const RoleTable& roles, int taker, const SetPiece& live,
    const AgentParams& p, const FieldGeometry& f) {
  std::array<strategy::RobotPose, kRobotsPerTeam> poses = team.poses;
  std::array<V2, kRobotsPerTeam> targets{};
  std::array<bool, kRobotsPerTeam> movable{};
  const int n = team.n;
  for (int k = 0; k < n; ++k) {
    const int i = team.order[k];
    targets[k] = poses[i].pos;
    movable[k] = i + 1 != taker && roles[i] != Role::Goalkeeper;
  }
  const V2 bounds(f.half_width() - p.robot.radius, f.half_length() - p.robot.radius);
  separate_targets(std::span(targets.data(), n), std::span<const bool>(movable.data(), n),
                   live.ball, keep_distance(live, p.set_play),
                   2.0 * p.robot.radius + p.motion.obstacle_clearance, bounds);
  for (int k = 0; k < n; ++k) {
    const int i = team.order[k];
    if (targets[k] == poses[i].pos) continue;
    poses[i].pos = targets[k];
    poses[i].heading = heading_to(targets[k], live.ball);
  }
  return poses;
}

}  // namespace mslsim::agents
