// The names of the public surface (agents/agents.h): what the log calls each action and role.
#include "agents/agents.h"

namespace mslsim::agents {

std::string_view to_string(ActionKind a) {
  switch (a) {
    case ActionKind::Idle: return "idle";
    case ActionKind::Stop: return "stop";
    case ActionKind::MoveTo: return "move_to";
    case ActionKind::SetPlayPosition: return "move_to_set_play";
    case ActionKind::InterceptBall: return "intercept_ball";
    case ActionKind::Receive: return "receive";
    case ActionKind::Shoot: return "turn_and_shoot";
    case ActionKind::Pass: return "pass";
    case ActionKind::PassForPush: return "push_pass";
    case ActionKind::Lob: return "lob_shot";
    case ActionKind::LobPass: return "lob_pass";
    case ActionKind::Dribble: return "dribble";
    case ActionKind::PreOrient: return "pre_orient";
    case ActionKind::PushStatic: return "push_static";
    case ActionKind::PushDynamic: return "push_dynamic";
    case ActionKind::KeeperCover: return "keeper_cover";
    case ActionKind::KeeperSave: return "keeper_save";
    case ActionKind::DefendBlock: return "defend_block";
    case ActionKind::DefendMark: return "defend_mark";
    case ActionKind::AssistPosition: return "assist_move_to";
  }
  return "?";
}

std::string_view role_name(const RobotStatus& s) {
  return s.role ? to_string(*s.role) : std::string_view{};
}

}  // namespace mslsim::agents
