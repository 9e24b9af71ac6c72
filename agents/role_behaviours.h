// The behaviours of the roles without the ball (thesis §2.2.2.1): the goalkeeper covers the
// ball-goal line and saves shots, the defenders block and mark, the attacker assist takes the
// best spot of its mu-field (thesis Fig. 2.12).
#pragma once

#include <array>
#include <optional>

#include "agents/agents.h"
#include "agents/motion.h"
#include "agents/part.h"
#include "agents/scene.h"

namespace mslsim::agents {

struct BehaviourStep {
  ActionKind action = ActionKind::MoveTo;
  MotionGoal goal;
};

// The goalkeeper in play: a held ball is cleared (holding it still is a foul after 1 s,
// docs/design.md §3b): a flat pass to the best-placed field player or, with nobody free, a
// clearance at the opponents' goal; a slow ball in the own penalty area that it is nearest to of
// all robots is its to take (the field robots may not crowd the area); else it covers and saves.
// The shot test flickers at its edges: a save goes on towards where it aimed for
// agents.roles.action_hold after the test last held (`previous`: the keeper's action of the last
// tick).
struct KeeperSave {
  double held = kLongAgo;  // s: when the shot test last held
  MotionGoal goal;         // the save's goal then
};
struct KeeperStep {
  BehaviourStep step;
  KeeperSave save;
};
KeeperStep keeper_step(const Scene& s, const KeeperSave& save, ActionKind previous, double t);

// The goalkeeper as a part (agents/part.h): it owns each robot's save (whoever keeps goal); its
// Params are agents.goalkeeper.*. A phase change that stops the game (STOP, half time, a set piece
// given) ends a save: the robots stand or position before play goes on. Diagnostics name its
// action.
class Goalkeeper {
 public:
  using Params = KeeperParams;
  explicit Goalkeeper(const Params& p) : p_(&p) {}
  void reset(const PhaseEvent& e);
  PartTick<BehaviourStep> tick(const Scene& s, ActionKind previous, double t);
  const KeeperSave& save(int id) const { return save_[id - 1]; }
  const Params& params() const { return *p_; }

 private:
  const Params* p_;
  std::array<KeeperSave, kRobotsPerTeam> save_{};
};

// Whether the keeper takes a slow ball in its own penalty area (it is the nearest robot to it).
bool keeper_takes_ball(const Scene& s);

// Keeper: on the line `line_depth` in front of the goal, on the ball-goal-centre line; when a
// shot heads for the goal, where its path crosses that line.
BehaviourStep goalkeeper_step(const Scene& s);
// True when the ball's path crosses the own goal line between the posts (with a ball radius).
bool shot_on_own_goal(const Scene& s);

// Defender main: on the ball-own-goal line, block_dist from the goal centre, or further out at
// the edge of the own penalty area (grown by agents.defence.area_margin) when that spot is in it
// and the ball is far enough beyond the edge (the marking distance).
BehaviourStep defender_block_step(const Scene& s);
// Defender assist (k = 0) and assist 2 (k = 1): goal-side of the k-th most dangerous opponent
// (nearest to our goal, the ball carrier excluded); only the first follows it into the own
// penalty area, the second keeps to the area's edge (the one-robot rule, docs/design.md §3b).
BehaviourStep defender_mark_step(const Scene& s, int k);
// The spot a marking defender wants (for role matching); the block spot likewise.
V2 mark_spot(const Scene& s, int k);
V2 block_spot(const Scene& s);

// The attacker-assist mu-field (Fig. 2.12): near the opponent goal, free lines to the ball and
// the goal, away from opponents and not too near the ball. Evaluated on a coarse grid over the
// opponent half; returns the best local maximum.
V2 assist_spot(const Scene& s);
strategy::MuField assist_field(const Scene& s);

// The attacker assist's spot, evaluated on the view of the last evaluation tick
// (agents.rates.evaluation_hz), but only once something reads it (a mu-field is costly).
class AssistSpot {
 public:
  void refresh(const Scene& view) {
    view_ = view;  // a copy into kept storage
    fresh_ = false;
  }
  const V2& get() const {
    if (!fresh_) {
      spot_ = assist_spot(view_);
      fresh_ = true;
    }
    return spot_;
  }
  // Storage for the view's vectors (no allocation once warm).
  void reserve(std::size_t robots) {
    view_.opponents.reserve(robots);
    view_.obstacles.reserve(robots);
  }

 private:
  Scene view_;
  mutable V2 spot_ = V2::Zero();
  mutable bool fresh_ = true;
};

// The behaviours of the field roles without the ball (the defenders, the attacker assist at
// its spot facing the ball; not the goalkeeper nor the attacker main).
BehaviourStep field_role_step(Role role, const Scene& s, const AssistSpot& assist);

}  // namespace mslsim::agents
