// Dynamic role assignment (thesis §2.2.2.1): exactly one goalkeeper (the configured one, or a
// stand-in while three or more robots play), the robot in possession
// or first at the ball is attacker main, the others take the remaining roles by the cheapest
// matching to each role's spot. Hysteresis: the attacker main changes only when a challenger
// reaches the ball clearly sooner, and keeping one's role earns a bonus in the matching.
#pragma once

#include <array>
#include <optional>

#include "agents/params.h"
#include "agents/team_frame.h"
#include "messages/messages.h"

namespace mslsim::agents {

struct RoleInputs {
  std::array<bool, kRobotsPerTeam> active{};          // robots in play (index id - 1)
  std::array<V2, kRobotsPerTeam> pos{};               // team frame
  std::array<double, kRobotsPerTeam> time_to_ball{};  // s, from the ball's predicted motion
  std::optional<int> ball_holder;                     // team-mate id holding the ball
  std::optional<int> forced_attacker;                 // a set play's taker (id)
  bool defensive = false;  // defender assist 2 replaces the attacker assist
  // Positioning for a set piece: keep the roles as they are while the same robots play (a
  // swap would send two robots across each other's paths while the referee waits for them).
  bool freeze = false;
  std::array<V2, kRoleCount> spot{};  // where each role wants to be, index = Role
  double t = 0.0;                     // s: now (for the roles' dwell time)
};

using RoleTable = std::array<std::optional<Role>, kRobotsPerTeam>;

class RoleAssignment {
 public:
  RoleAssignment() = default;
  explicit RoleAssignment(const RoleParams& params) : params_(params) {}

  // New roles for this tick (inactive robots get none).
  const RoleTable& assign(const RoleInputs& in);
  // Which of the expensive inputs assign(in) reads, from the cheap ones (active, pos, holder,
  // forced attacker, defensive, freeze): time_to_ball not while the roles are frozen nor when a
  // forced attacker or the ball holder is attacker main; a role's spot only when that role is
  // handed out by the matching. The caller may leave the others unset.
  struct Needs {
    bool time_to_ball = false;
    std::array<bool, kRoleCount> spot{};  // index = Role
  };
  Needs needs(const RoleInputs& in) const;
  const RoleTable& roles() const { return roles_; }
  std::optional<int> holder_of(Role r) const;

 private:
  // The parts of assign() decided before the time to the ball is needed.
  struct Prelude {
    bool frozen = false;  // the roles stay as they are
    int n_active = 0;
    int keeper = 0;
    int attacker = 0;  // forced or ball holder; 0 = the first at the ball
    int n_field = 0;   // active robots other than the keeper
  };
  static std::array<Role, 4> matching_order(const RoleInputs& in);
  Prelude prelude(const RoleInputs& in) const;

  bool dwelling(const RoleInputs& in, int id) const;

  RoleParams params_{};
  RoleTable roles_{};
  // When each robot's role last changed (s).
  std::array<double, kRobotsPerTeam> since_{kLongAgo, kLongAgo, kLongAgo, kLongAgo, kLongAgo};
};

// The earliest time a robot at `robot` moving at up to `speed` can be where the rolling ball
// is (ball prediction (3.4)-(3.6)); `horizon` if never within it.
double time_to_ball(const V2& robot, double speed, const V2& ball, const V2& ball_vel, double bdf,
                    double horizon, double reach);

}  // namespace mslsim::agents
