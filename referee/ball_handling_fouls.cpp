// Ball handling (docs/design.md §3b, MSL rules "ball handling"): the ball may enter the convex hull
// of the housing by at most 1/3 of its diameter; dribbling at most 3 m from where the ball was
// caught, 2 m of it backwards; holding the ball at standstill at most 1 s.
#include <algorithm>
#include <iterator>
#include <cmath>
#include <limits>

#include "referee/rules.h"

namespace mslsim::referee {

namespace {
// The housing's outline (engine::kHousingOutline, the Falcons robot model of docs/design.md §3) is
// convex, so it is its own convex hull: the rule's hull is measured against it directly.
constexpr auto& kHull = engine::kHousingOutline;
constexpr std::size_t kHullSize = std::size(engine::kHousingOutline);

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double len2 = ex * ex + ey * ey;
  const double s = std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / len2, 0.0, 1.0);
  return std::hypot(p.x - (a.x + s * ex), p.y - (a.y + s * ey));
}
}  // namespace

double hull_intrusion(Pose robot, Vec2 ball, double ball_radius) {
  // The ball centre in the robot frame.
  const double c = std::cos(robot.theta), s = std::sin(robot.theta);
  const double dx = ball.x - robot.x, dy = ball.y - robot.y;
  const Vec2 q{c * dx + s * dy, -s * dx + c * dy};
  // Signed distance of q to the convex polygon: the largest outward edge offset when inside,
  // the distance to the boundary when outside.
  double max_offset = -std::numeric_limits<double>::infinity();
  double boundary = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < kHullSize; ++i) {
    const Vec2 a = kHull[i], b = kHull[(i + 1) % kHullSize];
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double len = std::hypot(ex, ey);
    const double offset = ((q.x - a.x) * ey - (q.y - a.y) * ex) / len;  // outward normal (ey,-ex)
    max_offset = std::max(max_offset, offset);
    boundary = std::min(boundary, segment_distance(q, a, b));
  }
  const double signed_distance = max_offset <= 0.0 ? max_offset : boundary;
  return std::max(0.0, ball_radius - signed_distance);
}

double dribble_distance(Vec2 catch_point, Vec2 ball) {
  return std::hypot(ball.x - catch_point.x, ball.y - catch_point.y);
}

double backward_dribble(Vec2 catch_point, Vec2 ball, double heading) {
  const double along =
      (ball.x - catch_point.x) * std::cos(heading) + (ball.y - catch_point.y) * std::sin(heading);
  return std::max(0.0, -along);
}

bool standing_still(const engine::RobotState& r, double still_speed, double still_omega) {
  return std::hypot(r.vx, r.vy) < still_speed && std::abs(r.omega) < still_omega;
}

}  // namespace mslsim::referee
