// Set plays for every restart (docs/design.md §3b), active and passive: where each role stands
// before START, keeping the rule distances (opponents 3 m, the taker's team-mates 2 m, everyone 1 m
// at a dropped ball, everyone in the own half at kick-off), the taker behind the ball facing its
// aim, the receiver or pusher of the corner play before the goal (thesis Fig. 3.1).
#pragma once

#include <limits>
#include <optional>
#include <span>

#include "agents/params.h"
#include "agents/role_assignment.h"
#include "agents/role_behaviours.h"
#include "agents/scene.h"
#include "messages/messages.h"

namespace mslsim::agents {

struct SetPiece {
  RefboxCommandKind kind = RefboxCommandKind::Freekick;
  bool ours = false;
  V2 ball = V2::Zero();  // team frame
};

// The distance a non-taking robot keeps from the ball: the rule's
// (agents.set_play.opponent_distance, teammate_distance, dropped_ball_distance: the referee's by
// default), margin included.
double keep_distance(const SetPiece& sp, const SetPlayParams& p);
// `target` moved radially out of the circle of radius `dist` around `ball` (towards the own goal
// when it is at the centre), and into the own half at a kick-off.
V2 keep_clear(const V2& target, const V2& ball, double dist);

// Where the corner play's receiver / pusher waits (team frame).
V2 corner_spot(const SetPiece& sp, const SetPlayParams& p, const FieldGeometry& f);
// Where the taker aims from the ball before START: the corner spot, or a team-mate's spot.
V2 taker_aim(const SetPiece& sp, const Scene& s, const V2& assist);
// Whether taker_aim reads `assist` (the corner and the penalty have aims of their own): the
// attacker assist's mu-field is evaluated only when something reads it.
bool taker_aim_uses_assist(const SetPiece& sp);
// The taker's pose behind the ball facing `aim`.
strategy::RobotPose taker_pose(const V2& ball, const V2& aim, const AgentParams& p);

// A defender assist's spot (k = 0, 1) at the opponents' set piece: goal-side of the k-th
// opponent near our goal other than the taker, else covering a goal post.
V2 set_piece_mark_spot(const Scene& s, const SetPiece& sp, int k);

// The positioning target of a role at a set piece (before START, and for the passive team
// until the ball is in play). `assist` is the attacker assist's normal-play spot.
strategy::RobotPose set_play_pose(Role role, const SetPiece& sp, const Scene& s, const V2& assist);
// The same pose from a scene that may be changed: the roles that ask "what if the ball were at
// its spot" put the placed ball into `s` itself for the question and its own ball back after it
// (no copy of the scene; `s` is as it was when this returns).
strategy::RobotPose set_play_pose(Role role, const SetPiece& sp, Scene& s, const V2& assist);
// Whether set_play_pose(role, sp, ...) reads `assist`.
bool set_play_pose_uses_assist(Role role, const SetPiece& sp);

// Two robots sent to the same spot push each other around and never settle (and the referee
// waits for settled robots). Moves each target, in order, that lies closer than `separation`
// to an earlier one: around the ball on its keep-distance circle when it is on that circle,
// else sideways, to the nearest free place on either side, within |x| <= bounds.x() and
// |y| <= bounds.y(). Earlier targets have priority.
void separate_targets(std::span<V2> targets, std::span<const bool> movable, const V2& ball,
                      double keep, double separation, const V2& bounds);

// ---- the team's poses ---------------------------------------------------------------------------

// Every robot's set-play pose for this tick (index id - 1) before they are separated, and the
// order of priority among them (the taker first, then by role; `n` robots in play).
struct TeamSetPlay {
  std::array<strategy::RobotPose, kRobotsPerTeam> poses{};
  std::array<int, kRobotsPerTeam> order{};  // robot indices (id - 1)
  int n = 0;
};
// `live`: the set piece with the ball where the team sees it; the scenes are only asked "what
// if the ball were at its spot" (each as it was when this returns).
TeamSetPlay team_set_play_poses(const SetPiece& live, const RoleTable& roles,
                                const std::array<bool, kRobotsPerTeam>& active, int taker,
                                std::array<Scene, kRobotsPerTeam>& scenes,
                                const AssistSpot& assist);
// The poses separated (separate_targets: the taker and the keeper keep theirs; then by the
// order), a moved robot facing the ball.
std::array<strategy::RobotPose, kRobotsPerTeam> separate_set_play_poses(
    const TeamSetPlay& team, const RoleTable& roles, int taker, const SetPiece& live,
    const AgentParams& p, const FieldGeometry& f);

}  // namespace mslsim::agents
