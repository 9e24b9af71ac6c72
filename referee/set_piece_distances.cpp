// Distances at a set piece (docs/design.md §3b, MSL rules Law 13 adaptation): opponents at least 3
// m from the ball, one defender excepted inside its own penalty area (not at kick-off or goal
// kick); the taker's team-mates at least 2 m; everyone 1 m at a dropped ball. Kick-off (FIFA
// Law 8): every robot in its own half, the opponents outside the centre circle. Penalty
// (FIFA Law 14): everyone but the taker and the defending goalkeeper (in its goal area) keeps
// the opponent distance. Distances are robot centre to ball centre.
#include <cmath>

#include "referee/rules.h"

namespace mslsim::referee {

const engine::RobotState* find_robot(std::span<const engine::RobotState> robots, Team team,
                                     int id) {
  for (const auto& r : robots) {
    if (r.team == team && r.id == id) return &r;
  }
  return nullptr;
}

namespace {
double distance(const engine::RobotState& r, Vec2 p) { return std::hypot(r.x - p.x, r.y - p.y); }
}  // namespace

std::optional<RobotRef> set_piece_taker(std::span<const engine::RobotState> robots,
                                        std::optional<Team> taking, Vec2 ball) {
  if (!taking) return std::nullopt;
  std::optional<RobotRef> best;
  double best_d = 0.0;
  for (const auto& r : robots) {
    if (!r.active || r.team != *taking) continue;
    const double d = distance(r, ball);
    if (!best || d < best_d || (d == best_d && r.id < best->id)) {
      best = RobotRef{r.team, r.id};
      best_d = d;
    }
  }
  return best;
}

std::vector<RobotRef> too_close_robots(const FieldGeometry& f, const RefereeParams& p,
                                       RefboxCommandKind kind, std::optional<Team> taking,
                                       Vec2 ball, std::span<const engine::RobotState> robots) {
  std::vector<RobotRef> out;
  const auto taker = set_piece_taker(robots, taking, ball);
  const auto is_taker = [&](const engine::RobotState& r) {
    return taker && taker->team == r.team && taker->id == r.id;
  };

  if (kind == RefboxCommandKind::DropBall || !taking) {
    for (const auto& r : robots) {
      if (r.active && distance(r, ball) < p.dropped_ball_distance) out.push_back({r.team, r.id});
    }
    return out;
  }

  if (kind == RefboxCommandKind::Penalty) {
    const Team defending = other(*taking);
    for (const auto& r : robots) {
      if (!r.active || is_taker(r)) continue;
      const bool keeper_in_goal_area =
          r.team == defending && r.id == p.goalkeeper_id && in_goal_area(f, defending, {r.x, r.y});
      if (!keeper_in_goal_area && distance(r, ball) < p.opponent_distance) {
        out.push_back({r.team, r.id});
      }
    }
    return out;
  }

  // One defender inside its own penalty area may stay closer (not at kick-off or goal kick):
  // the goalkeeper if it is one of them, else the first in state order.
  std::optional<RobotRef> excepted;
  if (kind != RefboxCommandKind::Kickoff && kind != RefboxCommandKind::Goalkick) {
    for (const auto& r : robots) {
      if (!r.active || r.team == *taking) continue;
      if (distance(r, ball) >= p.opponent_distance || !in_penalty_area(f, r.team, {r.x, r.y})) {
        continue;
      }
      if (!excepted || r.id == p.goalkeeper_id) excepted = RobotRef{r.team, r.id};
    }
  }

  for (const auto& r : robots) {
    if (!r.active || is_taker(r)) {
      if (r.active && kind == RefboxCommandKind::Kickoff && !in_own_half(r.team, {r.x, r.y})) {
        out.push_back({r.team, r.id});
      }
      continue;
    }
    bool bad = false;
    if (kind == RefboxCommandKind::Kickoff) {
      if (!in_own_half(r.team, {r.x, r.y})) bad = true;
      if (r.team != *taking && distance(r, {0.0, 0.0}) < f.centre_circle_radius) bad = true;
      if (r.team == *taking && distance(r, ball) < p.teammate_distance) bad = true;
    } else if (r.team == *taking) {
      bad = distance(r, ball) < p.teammate_distance;
    } else {
      bad = distance(r, ball) < p.opponent_distance &&
            !(excepted && excepted->team == r.team && excepted->id == r.id);
    }
    if (bad) out.push_back({r.team, r.id});
  }
  return out;
}

}  // namespace mslsim::referee
