// The attacker main (thesis §2.2.2.1), rated the way TIGERs Sumatra rates offensive actions:
// each candidate skill has a viability gate (its hard conditions: a ranking of 0), a score
// (its ranking in [0, 1], agents/skill_rankings.h), a configurable weight
// (agents.skill_selector.weights.<skill>) and an anti-toggle bonus for the current skill
// (agents.skill_selector.hysteresis); the skill selector takes the best weighted one.
//
// | candidate | viable when                                          | score                          |
// | shoot     | in the opponent half, part of the goal mouth open    | distance (3.2) + open fraction |
// | pass      | a team-mate's lane is free (else a lob pass over it) | length (3.2) + receiver's shot |
// | dribble   | free space ahead, the dribble limit not used up      | free space                     |
// | lob       | about the ideal distance, the flat shot blocked      | distance (3.2) + blocking      |
// | push      | a team-mate's push ranks (no hard condition fails)   | the push ranking (§3.3.1.2)    |
// | receive   | (without the ball) the ball comes at the robot       | path offset + relative speed   |
//
// Without the ball it receives a ball coming at it, or pushes it on when that ranks better,
// or goes for the free ball.
#pragma once

#include <array>
#include <optional>

#include "agents/part.h"
#include "agents/robot_intent.h"
#include "agents/rule_keeping.h"
#include "agents/skill_rankings.h"
#include "agents/skill_selector.h"
#include "agents/team_plan.h"
#include "agents/team_view.h"

namespace mslsim::agents {

// The candidates with the ball, rated at agents.rates.evaluation_hz (cached between).
struct AttackerCandidates {
  SkillValues rankings{};  // each candidate's score, 0 when not viable
  int pass_mate = 0;       // the pass's receiver
  LobPass lob;             // found: every flat lane is blocked, the pass to pass_mate is lobbed
  int push_mate = 0;       // the push pass's pusher ...
  PushPlan push;           // ... and the plan of its push
};
// `anchors`: where the line of a push to each team-mate starts (push_anchor, index id - 1).
AttackerCandidates rate_candidates(const Scene& s, double dribbled,
                                   const std::array<RobotTrack, kRobotsPerTeam>& anchors);

struct AttackerMainState {
  AttackerCandidates cached;
  int cached_for = 0;  // the robot the cache was rated for
  // s: when each robot's receive test last held (agents.roles.action_hold).
  std::array<double, kRobotsPerTeam> receive_held{kLongAgo, kLongAgo, kLongAgo, kLongAgo, kLongAgo};
  int must_shoot = 0;  // a corner receiver that must turn and shoot (agents/corner_receiver.h)
  int turn_dir = 0;  // agents.handling.turn_away: the way round of the turn to the shot (+1 / -1),
                     // kept while it holds the ball
};
// A new set piece given: no corner receiver must shoot any more.
inline AttackerMainState reset_on_set_piece(AttackerMainState s) {
  s.must_shoot = 0;
  return s;
}

struct AttackerInputs {
  double t = 0.0;
  int id = 0;
  const TeamPlan& plan;
  const SkillSelector& selector;
  ActionKind previous = ActionKind::Idle;  // its action of the last tick
  bool evaluate = false;                   // an evaluation tick: the candidates are rated again
  const BallHandlingClock& clock;  // the dribble and hold-still rules (agents/rule_keeping.h)
  int locked = 0;                  // the taker under its retouch lock
};
struct AttackerStep {
  RobotIntent intent;
  TeamPlan plan;  // a pass it started (its kick not yet marked: see `kick`), or the plan it ended
  AttackerMainState state;
  std::optional<SentKick> kick;  // a pass or push pass kicked this tick
};
AttackerStep attacker_main_step(const TeamView& team, const AttackerInputs& in,
                                AttackerMainState state);

// The attacker main as a part (agents/part.h): it owns its cached candidates, the receive tests'
// clocks, the corner receiver that must shoot and the way round of its turn; its Params are
// agents.skill_selector.*. Passed on a tick it kicks (a pass, a push pass or a shot it
// planned); diagnostics name its action.
class AttackerMain {
 public:
  using Params = SkillSelectorParams;
  explicit AttackerMain(const Params& p) : p_(&p) {}
  // A new set piece given: no corner receiver must shoot any more.
  void reset(const PhaseEvent& e);
  // The receiver `id` of a corner's pass holds the ball and must turn and shoot.
  void on_corner_reception(int id) { s_.must_shoot = id; }
  // The reactive layer fired robot `id`'s armed shot: a shot as one kicked on a tick of its own
  // (a corner receiver that must shoot has shot).
  void on_shot_fired(int id) {
    if (s_.must_shoot == id) s_.must_shoot = 0;
  }
  PartTick<AttackerStep> tick(const TeamView& team, const AttackerInputs& in);
  const AttackerMainState& state() const { return s_; }
  const Params& params() const { return *p_; }

 private:
  const Params* p_;
  AttackerMainState s_;
};

}  // namespace mslsim::agents
