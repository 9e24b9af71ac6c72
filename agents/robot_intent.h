// One robot's intent for a strategy tick, as every behaviour part hands it to the team agent:
// between choosing it and driving it (the penalty-area rule looks at all five first).
#pragma once

#include <optional>

#include "agents/agents.h"
#include "agents/motion.h"
#include "agents/push_play.h"
#include "agents/skill_selector.h"

namespace mslsim::agents {

struct RobotIntent {
  MotionGoal goal;
  ActionKind action = ActionKind::Idle;
  // The skill selector decided this tick (its state follows `choice`; nothing = every weighted
  // ranking was 0), and the decision with its rankings, for the log.
  bool selected = false;
  std::optional<SkillChoice> choice;
  bool stop = false;                     // standing still: a zero command
  std::optional<PlannedPush> push_plan;  // a push's plan of this tick (the log's push_plan)
};

inline RobotIntent intent_of(const MotionGoal& goal, ActionKind action) {
  RobotIntent in;
  in.goal = goal;
  in.action = action;
  return in;
}

}  // namespace mslsim::agents
