// The deliberative layer's gate (agents/deliberation.h, docs/design.md §1).
#include "agents/deliberation.h"

#include <algorithm>

namespace mslsim::agents {

namespace {
// A clock due at t is due at a tick that lands on it up to rounding (the team agent's clocks).
constexpr double kClockSlack = 1e-12;  // s
}  // namespace

PlanMark plan_mark(const TeamPlan& plan, const GamePhase& game, int taker, int lock,
                   bool corner_decided) {
  return {.kind = plan.kind,
          .passer = plan.passer,
          .receiver = plan.receiver,
          .shot = plan.shot,
          .phase = game.phase,
          .taker = taker,
          .lock = lock,
          .corner_decided = corner_decided};
}

bool DeliberationGate::due(double t) const {
  return mode_ == Deliberation::EveryTick || news_ || t + kClockSlack >= wake_;
}

void DeliberationGate::deliberated(const DeliberationOutcome& outcome, double next_timer) {
  const bool new_kick = (outcome.kicking & ~kicking_) != 0;
  news_ = outcome.plan_changed || outcome.decided || outcome.pushed || new_kick;
  kicking_ = outcome.kicking;
  wake_ = next_timer;
}

std::uint8_t kicking_mask(const std::array<double, kRobotsPerTeam>& kicked_at, double t) {
  std::uint8_t kicking = 0;
  for (int i = 0; i < kRobotsPerTeam; ++i)
    if (kicked_at[i] == t) kicking = static_cast<std::uint8_t>(kicking | (1u << i));
  return kicking;
}

double next_team_clock(double next_share, const std::array<double, kRobotsPerTeam>& last_obs,
                       const std::array<bool, kRobotsPerTeam>& active, double robot_timeout) {
  double next = next_share;
  for (int i = 0; i < kRobotsPerTeam; ++i)
    if (active[i]) next = std::min(next, last_obs[i] + robot_timeout);
  return next;
}

double next_clock_after(double t, double from, std::initializer_list<double> delays) {
  double next = std::numeric_limits<double>::infinity();
  for (const double d : delays)
    if (from + d > t + kClockSlack) next = std::min(next, from + d);
  return next;
}

}  // namespace mslsim::agents
