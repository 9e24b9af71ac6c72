#include "agents/role_assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "agents/ball_filter.h"

namespace mslsim::agents {

namespace {

// The ball of roll_ball (3.4)-(3.6) at time t, with everything that does not depend on t
// computed once per call: every TeamAgent tick asks this for five robots, and the scan and
// bisection below evaluate it up to ~45 times each. Same operations in the same order as
// roll_ball, so the positions are bit-identical to it.
struct RollingBall {
  RollingBall(const V2& pos, const V2& vel, double bdf)
      : start(pos), speed(vel.norm()), moving(!(speed <= 0.0)) {  // roll_ball's test, NaN included
    if (!moving) return;
    t_stop = -speed / bdf;
    dir = vel / speed;
    half_bdf = 0.5 * bdf;
  }
  V2 at(double t) const {
    if (!moving || t <= 0.0) return start;
    const double tt = std::min(t, t_stop);
    const double dist = speed * tt + half_bdf * tt * tt;
    return start + dir * dist;
  }
  V2 start;
  double speed;
  bool moving;
  double t_stop = 0.0;
  double half_bdf = 0.0;
  V2 dir = V2::Zero();
};

// Relative margin within which the sign of |d| - reach - v t is decided by the exact
// expression; outside it the squared comparison cannot disagree with it (rounding errors are
// ~1e-16 relative), so most evaluations need no square root.
constexpr double kSignMargin = 1e-9;

// A matching cost bonus (m) larger than any field's distances: a dwelling robot keeps its role
// whenever that role is handed out at all.
constexpr double kDwellBonus = 1e6;

}  // namespace

double time_to_ball(const V2& robot, double speed, const V2& ball, const V2& ball_vel, double bdf,
                    double horizon, double reach) {
  // Bisection on g(t) = |ball(t) - robot| - reach - speed t, which is positive at 0 when the
  // ball is out of reach; a rolling ball that slows makes g decrease after its first root is
  // crossed, so the first sign change on a coarse scan brackets the earliest meeting.
  const RollingBall rolling(ball, ball_vel, bdf);
  // g(t) <= 0, exactly as (|ball(t) - robot| - reach - speed t) <= 0 evaluates.
  auto met = [&](double t) {
    const V2 d = rolling.at(t) - robot;
    const double d2 = d.squaredNorm();
    const double st = speed * t;
    const double limit = reach + st;
    if (limit > 0.0 && std::isfinite(d2) && std::isfinite(limit)) {
      const double hi = limit * (1.0 + kSignMargin), lo = limit * (1.0 - kSignMargin);
      if (d2 > hi * hi) return false;
      if (d2 < lo * lo) return true;
    }
    return d.norm() - reach - st <= 0.0;
  };
  if (met(0.0)) return 0.0;
  constexpr int kScan = 32;
  double lo = 0.0;
  for (int i = 1; i <= kScan; ++i) {
    double hi = horizon * i / kScan;
    if (met(hi)) {
      for (int k = 0; k < 30; ++k) {
        const double mid = 0.5 * (lo + hi);
        (met(mid) ? hi : lo) = mid;
        if (hi - lo < 1e-4) break;
      }
      return hi;
    }
    lo = hi;
  }
  return horizon;
}

// Within min_dwell of its last change a robot keeps the role it won (no flicker between two
// robots whose times to the ball or matching costs cross back and forth).
bool RoleAssignment::dwelling(const RoleInputs& in, int id) const {
  return in.t - since_[id - 1] < params_.min_dwell;
}

std::optional<int> RoleAssignment::holder_of(Role r) const {
  for (int i = 0; i < kRobotsPerTeam; ++i)
    if (roles_[i] == r) return i + 1;
  return std::nullopt;
}

RoleAssignment::Prelude RoleAssignment::prelude(const RoleInputs& in) const {
  Prelude out;
  const RoleTable& previous = roles_;
  auto active = [&](int id) { return id >= 1 && id <= kRobotsPerTeam && in.active[id - 1]; };
  auto had = [&](int id, Role r) { return previous[id - 1] == r; };
  if (in.freeze) {
    bool same = true;
    for (int id = 1; id <= kRobotsPerTeam; ++id)
      same = same && active(id) == previous[id - 1].has_value();
    if (in.forced_attacker && active(*in.forced_attacker))
      same = same && had(*in.forced_attacker, Role::AttackerMain);
    if (same) {
      out.frozen = true;
      return out;
    }
  }

  // Goalkeeper: the configured keeper while in play, else whoever kept goal, else the robot
  // nearest our goal line.
  int keeper = 0;
  int n_active = 0;
  for (int id = 1; id <= kRobotsPerTeam; ++id) n_active += active(id) ? 1 : 0;
  // A stand-in keeper only when enough robots remain for an attacker main and one more field
  // role: two robots left (an experiment's shooter and pusher) both stay field players.
  if (active(params_.goalkeeper_id)) {
    keeper = params_.goalkeeper_id;
  } else if (n_active >= params_.stand_in_keeper_min) {
    for (int id = 1; id <= kRobotsPerTeam; ++id)
      if (active(id) && had(id, Role::Goalkeeper)) keeper = id;
    if (keeper == 0) {
      double lowest = std::numeric_limits<double>::infinity();
      for (int id = 1; id <= kRobotsPerTeam; ++id)
        if (active(id) && in.pos[id - 1].y() < lowest) {
          lowest = in.pos[id - 1].y();
          keeper = id;
        }
    }
  }
  out.n_active = n_active;
  out.keeper = keeper;
  // Attacker main: the set play's taker, else the ball holder (else the first at the ball).
  auto field = [&](int id) { return active(id) && id != keeper; };
  if (in.forced_attacker && field(*in.forced_attacker))
    out.attacker = *in.forced_attacker;
  else if (in.ball_holder && field(*in.ball_holder))
    out.attacker = *in.ball_holder;
  for (int id = 1; id <= kRobotsPerTeam; ++id) out.n_field += field(id) ? 1 : 0;
  return out;
}

std::array<Role, 4> RoleAssignment::matching_order(const RoleInputs& in) {
  return in.defensive ? std::array<Role, 4>{Role::DefenderMain, Role::DefenderAssist,
                                            Role::DefenderAssist2, Role::AttackerAssist}
                      : std::array<Role, 4>{Role::AttackerAssist, Role::DefenderMain,
                                            Role::DefenderAssist, Role::DefenderAssist2};
}

RoleAssignment::Needs RoleAssignment::needs(const RoleInputs& in) const {
  Needs out;
  const Prelude pre = prelude(in);
  if (pre.frozen || pre.n_active == 0) return out;
  out.time_to_ball = pre.attacker == 0;
  // Any field robot becomes attacker main; the matching hands out the first of the rest.
  const int n = std::max(0, pre.n_field - 1);
  const std::array<Role, 4> order = matching_order(in);
  for (int k = 0; k < n && k < static_cast<int>(order.size()); ++k)
    out.spot[static_cast<int>(order[k])] = true;
  return out;
}

const RoleTable& RoleAssignment::assign(const RoleInputs& in) {
  const RoleTable previous = roles_;
  RoleTable next{};
  auto active = [&](int id) { return id >= 1 && id <= kRobotsPerTeam && in.active[id - 1]; };
  auto had = [&](int id, Role r) { return previous[id - 1] == r; };
  const Prelude pre = prelude(in);
  if (pre.frozen) return roles_;
  if (pre.n_active == 0) {
    roles_ = next;
    return roles_;
  }
  const int keeper = pre.keeper;
  if (keeper != 0) next[keeper - 1] = Role::Goalkeeper;

  // Attacker main: the set play's taker, the ball holder, else the first at the ball with
  // hysteresis in favour of the current one.
  auto field = [&](int id) { return active(id) && id != keeper; };
  int attacker = pre.attacker;
  if (attacker == 0) {
    int best = 0;
    for (int id = 1; id <= kRobotsPerTeam; ++id)
      if (field(id) && (best == 0 || in.time_to_ball[id - 1] < in.time_to_ball[best - 1]))
        best = id;
    attacker = best;
    for (int id = 1; id <= kRobotsPerTeam; ++id) {
      if (field(id) && had(id, Role::AttackerMain) && best != 0 &&
          (in.time_to_ball[best - 1] > in.time_to_ball[id - 1] - params_.attacker_hysteresis ||
           dwelling(in, id)))
        attacker = id;
    }
  }
  if (attacker != 0) next[attacker - 1] = Role::AttackerMain;

  // The rest: cheapest matching of robots to role spots (at most 3! = 6 permutations).
  std::array<int, kRobotsPerTeam> rest{};
  int n = 0;
  for (int id = 1; id <= kRobotsPerTeam; ++id)
    if (field(id) && id != attacker) rest[n++] = id;
  const std::array<Role, 4> order = matching_order(in);
  std::array<int, 4> perm{0, 1, 2, 3};
  std::array<int, 4> best_perm = perm;
  double best_cost = std::numeric_limits<double>::infinity();
  do {
    double cost = 0.0;
    for (int k = 0; k < n; ++k) {
      const Role r = order[perm[k]];
      const int id = rest[k];
      cost += (in.pos[id - 1] - in.spot[static_cast<int>(r)]).norm();
      if (had(id, r)) cost -= dwelling(in, id) ? kDwellBonus : params_.keep_bonus;
    }
    if (cost < best_cost) {
      best_cost = cost;
      best_perm = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.begin() + n));
  // Permuting the first n entries only: the n highest-priority roles are always the ones used.
  for (int k = 0; k < n; ++k) next[rest[k] - 1] = order[best_perm[k]];
  for (int i = 0; i < kRobotsPerTeam; ++i)
    if (next[i] != previous[i]) since_[i] = in.t;
  roles_ = next;
  return roles_;
}

}  // namespace mslsim::agents
