// The team's plan of a pass between two team-mates (shared through team communication): a
// push pass to a pusher's POI (thesis chapter 3) or a flat or lobbed pass to a receiver (ball
// handling, §1.2). The kick bookkeeping is written once: a kick commanded by a plan's passer is
// a SentKick; a restart kick waits to be seen leaving (vision is a latency late, the kick may
// not go), a normal-play kick counts at once, and both mark the plan shot the same way.
#pragma once

#include <array>
#include <optional>

#include "agents/game_phase.h"
#include "agents/push_play.h"
#include "agents/robot_intent.h"
#include "agents/role_assignment.h"
#include "agents/role_behaviours.h"
#include "agents/scene.h"

namespace mslsim::agents {

struct TeamPlan {
  enum class Kind : std::uint8_t { None, Push, Receive } kind = Kind::None;
  int passer = 0;
  int receiver = 0;
  bool shot = false;
  double t_shot = 0.0;
  PushTask push;
  V2 spot = V2::Zero();  // the receiver's waiting spot
  // A lob pass: where along it the bounces have become low; the receiver waits until then.
  std::optional<V2> lob_catch;
};

// A push pass from `from` to the POI of `receiver`'s push towards `target`, the POI line
// starting at the pusher's fixed `spot`; `forced`: the push must be tried (no abort on §3.3.2.1
// condition 3).
TeamPlan push_plan(int passer, int receiver, const V2& from, const V2& poi, const V2& target,
                   const V2& spot, bool forced);
// A pass to `receiver`, who waits at `spot`.
TeamPlan receive_plan(int passer, int receiver, const V2& spot);

// ---- the kick bookkeeping ----------------------------------------------------------------------

// A kick of the plan's passer: when it was commanded, how hard and along which heading; `from`,
// where the shot starts when the passer knows it better than the plan (normal play: its own
// pose); `restart_filters`: the team's ball filters take the ball as kicked from then on.
struct SentKick {
  double t = 0.0;
  double speed = 0.0;
  double heading = 0.0;
  std::optional<V2> from;
  bool restart_filters = false;
};
// The plan once its pass is on its way (the pusher reads the kick's time, speed and direction).
TeamPlan plan_shot(TeamPlan plan, const SentKick& kick);

// A restart kick between its command and its sight: repeated while pending, confirmed when the
// ball is seen leaving (or in play), tried again when not seen within agents.kick.confirm_time.
struct RestartKick {
  bool pending = false;  // commanded, not seen leaving yet
  bool kicked = false;   // seen leaving
  double t_sent = 0.0;
  MotionGoal goal;       // the commanded kick
  double heading = 0.0;  // the taker's heading when it sent the kick (the pass's direction)
  SentKick sent() const { return {t_sent, goal.kick_speed, heading, std::nullopt, true}; }
};
RestartKick send_restart_kick(const RestartKick& k, double t, const MotionGoal& goal,
                              double heading);
RestartKick confirm_restart_kick(const RestartKick& k);

// ---- what the plan's parts share ---------------------------------------------------------------

// Where the line to the target of a push to `m` starts: the pusher's fixed spot (the spot of a
// push already planned, or its corner spot while an own corner is positioned or restarted),
// not where the pre-orienting robot stands, so that the POI the shooter aims at stays where
// the pusher waits for it.
RobotTrack push_anchor(const RobotTrack& m, const TeamPlan& plan, const GamePhase& game,
                       const RoleTable& roles,
                       const std::array<strategy::RobotPose, kRobotsPerTeam>& set_pose);

// §3.2: the pusher (its scene) stands pre-oriented in the push pose for the planned POI, slow
// enough; `planned`: the plan's push task (its surface), for the pass from `from`.
bool pusher_ready(const PushTask& planned, const Scene& pusher, const V2& from, const V2& poi,
                  const V2& target);

// The plan's step for its receiver and for its passer once the pass is on its way (before, the
// passer is the attacker main that chose it). `intercepted`: the robot's worldmodel flag.
struct PlanStep {
  RobotIntent intent;
  TeamPlan plan;          // the plan after the step (ended: Kind::None)
  bool received = false;  // the receiver of a pass holds the ball
};
PlanStep plan_step(const TeamPlan& plan, const Scene& s, bool intercepted,
                   const AssistSpot& assist);

// Team-mates on their way somewhere wait at the edge of the ball holder's (or the planned
// push's) way to the goal rather than walk through it (it may shoot any moment): the target
// `goal` heads for now. `holder`: the team-mate holding the ball, from the robot's worldmodel.
V2 shot_lane_target(const MotionGoal& goal, ActionKind action, const Scene& s,
                    std::optional<int> holder, const TeamPlan& plan);

}  // namespace mslsim::agents
