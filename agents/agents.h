// The agents' public surface (docs/design.md §1): one TeamAgent runs the five robots of a team,
// each with the thesis' stack (§2.2.2): Observation -> WorldModel -> RoleAssignment -> role
// behaviour / SkillSelector -> Action -> motion -> DriveCommand (robot frame). It sees the
// world only through observations and referee commands, and acts only through drive commands.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "agents/corner_features.h"
#include "agents/params.h"
#include "messages/field_geometry.h"
#include "messages/messages.h"

namespace mslsim::agents {

// What a robot is doing (docs/design.md §5: snake_case names containing the skill they serve).
enum class ActionKind : std::uint8_t {
  Idle,             // "idle": no role (out of play) or the game is stopped
  Stop,             // "stop": standing still at STOP, half time, end
  MoveTo,           // "move_to": to a pose with obstacle-avoiding sub-targets
  SetPlayPosition,  // "move_to_set_play": positioning before START
  InterceptBall,    // "intercept_ball": get a free ball with the handler
  Receive,          // "receive": intercept a pass with the handler (orient to the ball)
  Shoot,            // "turn_and_shoot": aim at the goal and kick
  Pass,             // "pass": aim at a team-mate and kick flat
  PassForPush,      // "push_pass": the shooter's pass to the POI of a team-mate's push
  Lob,              // "lob_shot": a lob at the goal
  LobPass,          // "lob_pass": aim at a team-mate and lob over the opponents between
  Dribble,          // "dribble": carry the ball towards the goal
  PreOrient,        // "pre_orient": the pusher waits in its pre-orientation pose (§3.2)
  PushStatic,       // "push_static": the pusher stands at the POI at impact
  PushDynamic,      // "push_dynamic": the pusher moves through the POI at impact
  KeeperCover,      // "keeper_cover": on the ball-goal line
  KeeperSave,       // "keeper_save": intercepting a shot
  DefendBlock,      // "defend_block": on the ball-goal line ahead of the keeper
  DefendMark,       // "defend_mark": marking an opponent
  AssistPosition,   // "assist_move_to": the attacker assist's mu-field spot
};
std::string_view to_string(ActionKind a);

struct RobotStatus {
  bool active = false;
  std::optional<Role> role;
  ActionKind action = ActionKind::Idle;
  std::optional<Skill> skill;   // the attacker main's current skill
  Vec2 target{};                // where its motion goal points (global frame), for inspection
  double target_heading = 0.0;  // and the heading it wants there (global frame)
};
std::string_view role_name(const RobotStatus& s);  // "" when no role

// A role or action change, with the rankings that decided (docs/design.md §5 `role` / `action`
// events).
struct DecisionEvent {
  enum class Kind : std::uint8_t { Role, Action } kind = Kind::Action;
  double t = 0.0;
  int id = 0;
  std::string_view from;  // static names (to_string of Role / ActionKind); "" = none
  std::string_view to;
  bool has_rankings = false;  // skill-selector decisions carry their rankings
  SkillValues rankings{};     // unweighted, [0, 1]
  SkillValues weighted{};     // x agents.skill_selector.weights
};

// How the last own corner's play was decided: when, on which rankings, what the skill
// selector chose freely and the play taken (the forced strategy's or the free choice).
struct CornerDecisionRecord {
  double t = 0.0;              // s
  bool at_setup = false;       // before START (agents.set_play.corner_decide setup) or at the taker
  Skill chosen = Skill::Pass;  // push or pass
  Skill free_choice = Skill::Pass;  // what auto would play
  double push_rank = 0.0,
         pass_rank = 0.0;  // (3.1) and the pass ranking, 0 when a hard condition fails
  double push_soft = 0.0, pass_soft = 0.0;  // the same without their yes/no parts
  int failed = 0;  // the push's failed hard condition (strategy::PushHardCondition, 0: none)
  Vec2 spot_push{}, spot_pass{};  // setup: the receiver's spot for each play (global frame)
  CornerFeatures features;        // what the taker knew then, in the team frame
};

// A chooser of auto's corner play of one's own (the Python module's selector, a plugin's): given
// the decision as made (free_choice the skill selector's, chosen not yet final), push or pass. It
// may throw: the exception leaves TeamAgent::tick.
using CornerChooser = std::function<Skill(const CornerDecisionRecord&)>;

// True for the push action (push_static, push_dynamic): the log's `touch` says "push" only for
// a robot doing it (docs/design.md §5c).
constexpr bool is_push_action(ActionKind a) {
  return a == ActionKind::PushStatic || a == ActionKind::PushDynamic;
}

// A push as its robot planned it when the push started (docs/design.md §5c `push_plan`), global
// frame: the POI (the ball's centre at impact), the push-surface rotation phi_s of (3.7)-(3.12) in
// [0, 2 pi), the target, the ball's velocity predicted at the POI, the robot's planned velocity
// at impact (zero for a static push) and the outgoing velocity of the agent's impact model.
struct PushPlanEvent {
  double t = 0.0;
  int id = 0;
  ActionKind action = ActionKind::PushStatic;  // push_static or push_dynamic
  Vec2 poi{};
  double phi_s = 0.0;
  Vec2 target{};
  Vec2 v1{};
  Vec2 vr{};
  Vec2 v2{};
  double t_ball_to_poi = 0.0;  // s from the plan to the ball at the POI
  int face = -1;               // the push surface's housing face (engine::kHousingOutline order)
};

class TeamController;  // agents/team_controller.h
// What a team believes at a moment, in its team frame (+y towards the opponent goal, headings
// counter-clockwise from +x; docs/design.md §2): each robot's own pose from its own worldmodel,
// the ball of the robot that is surest of it, and the opponents that robot tracks. What a team
// would send the RefBox as its worldstate (docs/refbox.md).
struct TeamBelief {
  struct Robot {
    int id = 0;
    Vec2 pos{}, vel{};
    double theta = 0.0, omega = 0.0;
    Vec2 target{};  // where its motion goal points
    double target_heading = 0.0;
    ActionKind action = ActionKind::Idle;
    bool has_ball = false;
  };
  struct Ball {
    Vec2 pos{}, vel{};
    double z = 0.0;
    double sigma = 0.0;  // standard deviation of the position, m
    double age = 0.0;    // s since the estimate was last corrected
  };
  struct Opponent {
    Vec2 pos{}, vel{};
  };
  std::vector<Robot> robots;  // the active robots whose own pose is valid, by id
  std::optional<Ball> ball;
  std::vector<Opponent> opponents;
};

class TeamAgent {
 public:
  TeamAgent(Team team, const AgentParams& params, const FieldGeometry& field, std::uint64_t seed);
  ~TeamAgent();
  TeamAgent(TeamAgent&&) noexcept;
  TeamAgent& operator=(TeamAgent&&) noexcept;
  TeamAgent(const TeamAgent&) = delete;
  TeamAgent& operator=(const TeamAgent&) = delete;

  Team team() const;

  void on_refbox(const RefboxCommand& command);
  // A vision frame for one of this team's robots (obs.team must be this team).
  void on_observation(const Observation& obs);
  // One strategy/motion step at simulated time t; the commands for robots 1..5 (index id - 1).
  // Layers below the strategy rate keep their last output between their own ticks.
  std::array<DriveCommand, kRobotsPerTeam> tick(double t);

  RobotStatus status(int id) const;
  // Role and action changes made by the last tick().
  std::span<const DecisionEvent> decisions() const;
  // The pushes that started in the last tick(), with their plans.
  std::span<const PushPlanEvent> push_plans() const;

  // The corner benchmark's strategy for this team's active corners (default auto).
  void set_corner_strategy(CornerStrategy s);
  // Auto's corner play chosen by `chooser` instead of the skill selector (empty: the selector's);
  // forced strategies stay pinned.
  void set_corner_chooser(CornerChooser chooser);
  // The whole team driven by `controller` (a plugin team) instead of the built-in stack: it gets
  // the referee's commands and the observations, tick() returns its commands, and the robots'
  // status stays idle. Null: the built-in stack again.
  void set_controller(std::shared_ptr<TeamController> controller);
  // The skill the corner taker chose at the last active corner (push or pass), if any.
  std::optional<Skill> corner_choice() const;
  // The same with what decided it.
  std::optional<CornerDecisionRecord> corner_decision() const;

  // What the team believes now (reads only: play is the same with or without a look).
  TeamBelief belief() const;

  // The online ball-deceleration estimate of robot id's worldmodel, if it has one.
  std::optional<double> bdf_estimate(int id) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mslsim::agents
