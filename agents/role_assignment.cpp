#include "agents/role_assignment.h"

#include <algorithm>
#include <limits>

#include "agents/ball_filter.h"

namespace mslsim::agents {

double time_to_ball(const V2& robot, double speed, const V2& ball, const V2& ball_vel, double bdf,
                    double horizon, double reach) {
  // Bisection on g(t) = |ball(t) - robot| - reach - speed t, which is positive at 0 when the
  // ball is out of reach; a rolling ball that slows makes g decrease after its first root is
  // crossed, so the first sign change on a coarse scan brackets the earliest meeting.
  auto gap = [&](double t) {
    const BallMotionEstimate b = roll_ball({ball, ball_vel}, bdf, t);
    return (b.pos - robot).norm() - reach - speed * t;
  };
  if (gap(0.0) <= 0.0) return 0.0;
  constexpr int kScan = 32;
  double lo = 0.0;
  for (int i = 1; i <= kScan; ++i) {
    double hi = horizon * i / kScan;
    if (gap(hi) <= 0.0) {
      for (int k = 0; k < 30; ++k) {
        const double mid = 0.5 * (lo + hi);
        (gap(mid) <= 0.0 ? hi : lo) = mid;
        if (hi - lo < 1e-4) break;
      }
      return hi;
    }
    lo = hi;
  }
  return horizon;
}

std::optional<int> RoleAssignment::holder_of(Role r) const {
  for (int i = 0; i < kRobotsPerTeam; ++i)
    if (roles_[i] == r) return i + 1;
  return std::nullopt;
}

const RoleTable& RoleAssignment::assign(const RoleInputs& in) {
  const RoleTable previous = roles_;
  RoleTable next{};
  auto active = [&](int id) { return id >= 1 && id <= kRobotsPerTeam && in.active[id - 1]; };
  auto had = [&](int id, Role r) { return previous[id - 1] == r; };
  if (in.freeze) {
    bool same = true;
    for (int id = 1; id <= kRobotsPerTeam; ++id) same = same && active(id) == previous[id - 1].has_value();
    if (in.forced_attacker && active(*in.forced_attacker)) same = same && had(*in.forced_attacker, Role::AttackerMain);
    if (same) return roles_;
  }

  // Goalkeeper: the configured keeper while in play, else whoever kept goal, else the robot
  // nearest our goal line.
  int keeper = 0;
  int n_active = 0;
  for (int id = 1; id <= kRobotsPerTeam; ++id) n_active += active(id) ? 1 : 0;
  // A stand-in keeper only when enough robots remain for an attacker main and one more field
  // role: two robots left (an experiment's shooter and pusher) both stay field players.
  constexpr int kMinForStandInKeeper = 3;
  if (active(params_.goalkeeper_id)) {
    keeper = params_.goalkeeper_id;
  } else if (n_active >= kMinForStandInKeeper) {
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
  if (n_active == 0) {
    roles_ = next;
    return roles_;
  }
  if (keeper != 0) next[keeper - 1] = Role::Goalkeeper;

  // Attacker main: the set play's taker, the ball holder, else the first at the ball with
  // hysteresis in favour of the current one.
  auto field = [&](int id) { return active(id) && id != keeper; };
  int attacker = 0;
  if (in.forced_attacker && field(*in.forced_attacker)) {
    attacker = *in.forced_attacker;
  } else if (in.ball_holder && field(*in.ball_holder)) {
    attacker = *in.ball_holder;
  } else {
    int best = 0;
    for (int id = 1; id <= kRobotsPerTeam; ++id)
      if (field(id) && (best == 0 || in.time_to_ball[id - 1] < in.time_to_ball[best - 1])) best = id;
    attacker = best;
    for (int id = 1; id <= kRobotsPerTeam; ++id) {
      if (field(id) && had(id, Role::AttackerMain) && best != 0 &&
          in.time_to_ball[best - 1] > in.time_to_ball[id - 1] - params_.attacker_hysteresis)
        attacker = id;
    }
  }
  if (attacker != 0) next[attacker - 1] = Role::AttackerMain;

  // The rest: cheapest matching of robots to role spots (at most 3! = 6 permutations).
  std::array<int, kRobotsPerTeam> rest{};
  int n = 0;
  for (int id = 1; id <= kRobotsPerTeam; ++id)
    if (field(id) && id != attacker) rest[n++] = id;
  const std::array<Role, 4> order =
      in.defensive ? std::array<Role, 4>{Role::DefenderMain, Role::DefenderAssist,
                                         Role::DefenderAssist2, Role::AttackerAssist}
                   : std::array<Role, 4>{Role::AttackerAssist, Role::DefenderMain,
                                         Role::DefenderAssist, Role::DefenderAssist2};
  std::array<int, 4> perm{0, 1, 2, 3};
  std::array<int, 4> best_perm = perm;
  double best_cost = std::numeric_limits<double>::infinity();
  do {
    double cost = 0.0;
    for (int k = 0; k < n; ++k) {
      const Role r = order[perm[k]];
      const int id = rest[k];
      cost += (in.pos[id - 1] - in.spot[static_cast<int>(r)]).norm();
      if (had(id, r)) cost -= params_.keep_bonus;
    }
    if (cost < best_cost) {
      best_cost = cost;
      best_perm = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.begin() + n));
  // Permuting the first n entries only: the n highest-priority roles are always the ones used.
  for (int k = 0; k < n; ++k) next[rest[k] - 1] = order[best_perm[k]];
  roles_ = next;
  return roles_;
}

}  // namespace mslsim::agents
