// Room for a robot at a pose (World::robot_clearance): the gap between its housing there and the
// nearest housing of another active robot, as Box2D measures it (skins included).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <box2d/b2_distance.h>

#include "engine/world_impl.h"

namespace mslsim::engine {

namespace {
// Rounding allowance (m) of robot_clearance's nearest-first cut: Box2D measures in float
// (~1e-6 m over the field), far below this, so a robot cut off could never have a smaller gap.
constexpr double kClearanceRejectMargin = 1e-3;
}  // namespace

double World::robot_clearance(Team team, int id, Pose pose) const {
  for (double v : {pose.x, pose.y, pose.theta})
    if (!std::isfinite(v)) throw std::invalid_argument("robot_clearance: non-finite pose");
  const Impl& w = *impl_;
  const int i = robot_index(team, id);
  const b2Transform at(to_b2({pose.x, pose.y}), b2Rot(static_cast<float>(pose.theta)));
  // The other robots nearest first, by a lower bound of their gap: the centre distance less
  // two housings' reach (circumradius and Box2D's skin). Once that bound exceeds the smallest
  // gap found (by more than Box2D's float rounding), no farther robot can lower it: the same
  // minimum as measuring every pair.
  const double reach = 2.0 * (housing_circumradius() + static_cast<double>(b2_polygonRadius));
  std::array<std::pair<double, int>, kRobotCount> near{};
  int n = 0;
  for (int j = 0; j < static_cast<int>(w.robots.size()); ++j) {
    if (j == i || !w.robots[j].active) continue;
    const b2Vec2 d = w.robots[j].body->GetPosition() - at.p;
    near[n++] = {std::hypot(static_cast<double>(d.x), static_cast<double>(d.y)) - reach, j};
  }
  std::sort(near.begin(), near.begin() + n);
  double gap = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    if (near[k].first > gap + kClearanceRejectMargin) break;
    const b2Body* other = w.robots[near[k].second].body;
    for (const b2Fixture* a = w.robots[i].body->GetFixtureList(); a; a = a->GetNext())
      for (const b2Fixture* b = other->GetFixtureList(); b; b = b->GetNext()) {
        b2DistanceInput in;
        in.proxyA.Set(a->GetShape(), 0);
        in.proxyB.Set(b->GetShape(), 0);
        in.transformA = at;
        in.transformB = other->GetTransform();
        in.useRadii = true;  // the polygons' skin counts: Box2D keeps bodies that far apart
        b2SimplexCache cache;
        cache.count = 0;
        b2DistanceOutput out;
        b2Distance(&out, &cache, &in);
        gap = std::min(gap, static_cast<double>(out.distance));
      }
  }
  return gap;
}

}  // namespace mslsim::engine
