// The team's two layers (docs/design.md §1): a reactive layer at every match tick (the motion
// layer driving each robot's held goal from its own pose brought to now, with obstacle braking,
// the ball handler's and the kicker's held commands) and a deliberative layer (worldmodel
// update, scenes, phase, roles, set-play poses, skills, actions, plans) that runs only when the
// team has new information. What counts as new information and when it is due lives here; the
// team agent asks at each of its strategy ticks.
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>
#include <limits>

#include "agents/game_phase.h"
#include "agents/params.h"
#include "agents/team_plan.h"

namespace mslsim::agents {

// What of a deliberation's outcome the next one must see at once: a plan begun, shot, finished
// or failed, the game's phase, the taker, the retouch lock, the corner play decided. A change of
// any of them between before and after a deliberation is a plan event.
struct PlanMark {
  TeamPlan::Kind kind = TeamPlan::Kind::None;
  int passer = 0;
  int receiver = 0;
  bool shot = false;
  Phase phase = Phase::Stopped;
  int taker = 0;
  int lock = 0;
  bool corner_decided = false;
  bool operator==(const PlanMark&) const = default;
};
PlanMark plan_mark(const TeamPlan& plan, const GamePhase& game, int taker, int lock,
                   bool corner_decided);

// What the last deliberation did that a team-mate or the robot itself reacts to before the next
// vision frame: changed its plan mark, emitted role or action decisions, started a push;
// `kicking`, the robots (bit id - 1) it commanded to kick: a kick none commanded the time before
// counts (a restart kick repeated while unconfirmed does not).
struct DeliberationOutcome {
  bool plan_changed = false;
  bool decided = false;
  bool pushed = false;
  std::uint8_t kicking = 0;
};

// The robots (bit id - 1) whose last kick command was given at t.
std::uint8_t kicking_mask(const std::array<double, kRobotsPerTeam>& kicked_at, double t);
// When the team's clocks are next due (s): the next team packet, or the first vision timeout
// (agents.worldmodel.robot_timeout after its last frame) of a robot in play.
double next_team_clock(double next_share, const std::array<double, kRobotsPerTeam>& last_obs,
                       const std::array<bool, kRobotsPerTeam>& active, double robot_timeout);

// The first of the clocks `from + d` (s), d of `delays`, after t; none after t: +infinity. The
// restart's and the corner's timers (the taker's wait, the push's ready timeout, the passive
// team's kick limit after START; the setup decision's delay after the CORNER).
double next_clock_after(double t, double from, std::initializer_list<double> delays);

// Whether the deliberative layer runs at a strategy tick. every_tick: always (the reference).
// on_events: at a vision frame or referee command received since the last deliberation, after a
// deliberation with an outcome, or when a clock of the team is due (the team packets at
// agents.rates.worldmodel_hz, a robot's vision timeout agents.worldmodel.robot_timeout, the
// evaluations agents.rates.evaluation_hz, a restart's or corner's timer): the first strategy tick
// at or after it.
class DeliberationGate {
 public:
  DeliberationGate() = default;
  explicit DeliberationGate(Deliberation mode) : mode_(mode) {}

  Deliberation mode() const { return mode_; }
  // New information from outside: a vision frame, a referee command.
  void news() { news_ = true; }
  bool due(double t) const;
  // A deliberation ran: what it did, and when the team's clocks are due next (s).
  void deliberated(const DeliberationOutcome& outcome, double next_timer);

 private:
  Deliberation mode_ = Deliberation::EveryTick;
  bool news_ = true;          // nothing deliberated yet
  std::uint8_t kicking_ = 0;  // the robots the last deliberation commanded to kick
  double wake_ = -std::numeric_limits<double>::infinity();
};

}  // namespace mslsim::agents
