#include "agents/set_play_intent.h"

#include "agents/ball_actions.h"
#include "agents/corner_receiver.h"

namespace mslsim::agents {

RobotIntent set_play_intent(const TeamView& team, int id, Role role, bool positioning, int taker,
                            CornerPositioning corner, bool for_push) {
  const Scene& s = team.scene(id);
  const strategy::RobotPose& pose = team.set_pose[id - 1];
  RobotIntent in = intent_of(hold_goal(s), role == Role::Goalkeeper ? ActionKind::KeeperCover
                                                                    : ActionKind::SetPlayPosition);
  in.goal.target = pose.pos;
  in.goal.heading = pose.heading;
  if (positioning) {
    in.goal.handler_on = false;
    if (id == taker)
      in.goal = approach_placed_ball(in.goal, team.game.set_piece.ball, s.self.pos, team.p);
  }
  if (const auto g = corner_preorient(s, in.goal, team.game.set_piece, role, corner, for_push)) {
    in.goal = *g;
    in.action = ActionKind::PreOrient;
  }
  return in;
}

}  // namespace mslsim::agents
