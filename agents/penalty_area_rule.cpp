#include "agents/penalty_area_rule.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace mslsim::agents {

GuardedArea guarded_area(const FieldGeometry& f, double margin) {
  GuardedArea a;
  a.goal_line_y = -f.half_length();
  a.front_y = a.goal_line_y + f.penalty_area_depth + margin;
  a.half_width = 0.5 * f.penalty_area_width + margin;
  return a;
}

GuardedArea grown(const GuardedArea& a, double extra) {
  GuardedArea g = a;
  g.half_width += extra;
  g.front_y += extra;
  return g;
}

bool inside(const GuardedArea& a, const V2& p) {
  return std::abs(p.x()) < a.half_width && p.y() < a.front_y;
}

namespace {

// How far `p` is inside (distance to the nearest edge; the goal-line side is open).
double depth(const GuardedArea& a, const V2& p) {
  return std::min(a.half_width - std::abs(p.x()), a.front_y - p.y());
}

struct Segment {
  V2 a, b;
};

V2 nearest_on(const Segment& s, const V2& p) {
  const V2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return s.a + u * d;
}

// The part of a segment outside an open disc is at most two pieces; the point of them nearest
// to p is the plain projection when that is outside, else an end of the disc's chord.
bool nearest_on_outside(const Segment& s, const V2& p, const strategy::Circle& c, V2& out) {
  const V2 q = nearest_on(s, p);
  if ((q - c.centre).norm() >= c.radius) {
    out = q;
    return true;
  }
  const V2 d = s.b - s.a;
  const V2 f = s.a - c.centre;
  const double A = d.squaredNorm(), B = 2.0 * f.dot(d), C = f.squaredNorm() - c.radius * c.radius;
  const double disc = B * B - 4.0 * A * C;
  if (A <= 0.0 || disc < 0.0) return false;
  const double r = std::sqrt(disc);
  bool found = false;
  double best = std::numeric_limits<double>::infinity();
  for (const double u : {(-B - r) / (2.0 * A), (-B + r) / (2.0 * A)}) {
    if (u < 0.0 || u > 1.0) continue;
    const V2 x = s.a + u * d;
    const double dist = (x - p).norm();
    if (dist < best) {
      best = dist;
      out = x;
      found = true;
    }
  }
  return found;
}

}  // namespace

V2 nearest_outside(const GuardedArea& a, const V2& p,
                   const std::optional<strategy::Circle>& keep_out) {
  if (!inside(a, p)) return p;
  const std::array<Segment, 3> edges{{
      {{-a.half_width, a.front_y}, {a.half_width, a.front_y}},
      {{-a.half_width, a.goal_line_y}, {-a.half_width, a.front_y}},
      {{a.half_width, a.goal_line_y}, {a.half_width, a.front_y}},
  }};
  V2 best = p, plain = p;
  double d_best = std::numeric_limits<double>::infinity(), d_plain = d_best;
  for (const Segment& e : edges) {
    const V2 q = nearest_on(e, p);
    if ((q - p).norm() < d_plain) {
      d_plain = (q - p).norm();
      plain = q;
    }
    V2 x;
    if (keep_out ? nearest_on_outside(e, p, *keep_out, x) : (x = q, true)) {
      if ((x - p).norm() < d_best) {
        d_best = (x - p).norm();
        best = x;
      }
    }
  }
  // A zone covering the whole boundary cannot be kept at the same time: the area rule wins.
  return std::isfinite(d_best) ? best : plain;
}

bool crosses(const GuardedArea& a, const V2& from, const V2& to) {
  // Liang-Barsky clipping against -hw < x < hw, y < front (open towards the goal line).
  const V2 d = to - from;
  double lo = 0.0, hi = 1.0;
  const auto clip = [&](double start, double rate, double bound) {  // start + rate * u < bound
    if (rate == 0.0) return start < bound;
    const double u = (bound - start) / rate;
    if (rate > 0.0)
      hi = std::min(hi, u);
    else
      lo = std::max(lo, u);
    return lo < hi;
  };
  return clip(from.x(), d.x(), a.half_width) && clip(-from.x(), -d.x(), a.half_width) &&
         clip(from.y(), d.y(), a.front_y) && lo < hi;
}

AreaRuling keep_penalty_area_rule(std::span<const AreaRequest> robots, const GuardedArea& area,
                                  double settle, const std::optional<strategy::Circle>& keep_out) {
  AreaRuling out;
  const int n = std::min<int>(static_cast<int>(robots.size()), kRobotsPerTeam);
  const GuardedArea settled = grown(area, -settle);
  // Precedence as a tuple: the larger wins. The ball chaser and a robot already inside count
  // only while they want to be inside (one that is leaving needs no permit); of the robots
  // already inside, the deepest (it would take longest to leave).
  using Key = std::tuple<bool, bool, bool, bool, double, int, double, int>;
  std::optional<Key> best;
  // Wanting in: a target inside the area; but a robot standing (its target within `settle` of
  // where it is) outside the settled area does not: the band between is its hysteresis. A robot
  // moved out stops at the edge within its arrival tolerance, and its own noisy position as its
  // target (at STOP) would otherwise take it back in and out every few ticks.
  std::array<bool, kRobotsPerTeam> wants_in{};
  for (int i = 0; i < n; ++i) {
    const AreaRequest& r = robots[i];
    const bool standing = (r.target - r.pos).norm() <= settle;
    wants_in[i] = inside(standing && !inside(settled, r.pos) ? settled : area, r.target);
  }
  for (int i = 0; i < n; ++i) {
    const AreaRequest& r = robots[i];
    out.targets[i] = r.target;
    const bool in_now = inside(settled, r.pos);
    const bool wants = r.movable && wants_in[i];
    if (!in_now && !wants && !(!r.movable && inside(area, r.pos))) continue;
    const bool fixed_inside = !r.movable && inside(area, r.pos);
    const Key k{fixed_inside,
                r.urgent && wants,
                in_now && wants,
                in_now,
                in_now ? depth(area, r.pos) : 0.0,
                r.rank,
                wants ? depth(area, r.target) : -1.0,
                -i};
    if (!best || k > *best) {
      best = k;
      out.permit = i;
    }
  }
  if (out.permit < 0) return out;
  for (int i = 0; i < n; ++i) {
    const AreaRequest& r = robots[i];
    if (i == out.permit || !r.movable) continue;
    // Out of the area by the shortest way when inside (the referee's clock runs), else to the
    // edge point nearest to where it wanted to be.
    const bool in_now = inside(settled, r.pos);
    V2 target = r.target;
    if (wants_in[i]) target = nearest_outside(area, in_now ? r.pos : r.target, keep_out);
    // On the way round, not through: an outside robot whose straight path would cross the area
    // first heads for the front corner on its side, or when already in front of the area, for
    // the one on the target's side (from there the way on runs along the edge).
    if (!in_now && crosses(settled, r.pos, target)) {
      const double side_x = r.pos.y() >= settled.front_y ? target.x() : r.pos.x();
      const double side = side_x < 0.0 ? -1.0 : 1.0;
      target = V2(side * area.half_width, area.front_y);
    }
    out.moved[i] = target != r.target;
    out.targets[i] = target;
  }
  return out;
}

}  // namespace mslsim::agents
