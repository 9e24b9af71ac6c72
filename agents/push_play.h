// The push of thesis chapter 3 from the pusher's side (§3.3.2, Fig. 3.4): pre-orienting before
// the shot (§3.2), then each tick the POI where the ball's path crosses the line from the pusher
// to the target, the reversed impact model for the surface rotation (static push, or the push
// angle for the robot's own velocity: the dynamic push), (3.28) for the pose, and the motion by
// velocity limiting (4.16) or the time-and-velocity planner; ended by the four finished
// conditions of §3.3.2.1. The receiver's side of a ball-handling pass is here too.
#pragma once

#include <optional>

#include <string_view>

#include "agents/agents.h"
#include "agents/motion.h"
#include "agents/part.h"
#include "agents/scene.h"

namespace mslsim::agents {

// The push as the pusher plans it on a tick (team frame): the POI, the surface rotation, the
// target, the ball's velocity predicted at the POI (v1), the robot's velocity planned at impact
// (vr, zero for a static push) and the outgoing velocity the agent's impact model predicts (v2).
// The log's push_plan event is this plan when a push starts (docs/design.md §5c).
struct PlannedPush {
  V2 poi = V2::Zero();
  double phi_s = 0.0;  // (3.7)-(3.12), [0, 2 pi)
  V2 target = V2::Zero();
  V2 v1 = V2::Zero();
  V2 vr = V2::Zero();
  V2 v2 = V2::Zero();
  double t_ball_to_poi = 0.0;  // s
  int surface = -1;            // index into push_surfaces()
};

// The pusher's sight of the pass (when to go): how it was kicked, as the team knows it, and its
// last reliable sight in the worldmodel.
struct PushPassSight {
  bool moving_seen = false;         // the pass was seen rolling (a kick command is not a kick yet)
  strategy::BallMotion last_track;  // the last reliable sight of the pass (worldmodel) ...
  double t_last_track = 0.0;        // ... and when
  double t_kick = 0.0;              // when the pass was kicked ...
  double kick_speed = 0.0;          // ... and how hard (0 = unknown: wait until it is seen)
  V2 kick_dir = V2::Zero();         // ... and where: the kicker's heading (zero = the planned pass)
};

// How the pusher meets the ball, once committed: waiting in the pose (a static push, §3.2) or the
// planner's dynamic push (§6.2), which follows its last feasible trajectory.
struct PushCommitment {
  bool static_push = false;
  bool dynamic_push = false;          // its trajectory was feasible
  strategy::Trajectory dynamic_plan;  // ... the last feasible one, followed in time from ...
  double dynamic_t0 = 0.0;            // ... when it was made (s)
  PlannedPush dynamic_push_plan;      // ... and the push it drives
};

// Where the pushed ball goes with agents.push.keeper_aim: the point past the keeper kept from the
// last tick, once there is one.
struct PushAim {
  V2 point = V2::Zero();
  bool set = false;
};

struct PushTask {
  V2 target = V2::Zero();       // where the pushed ball should go (team frame)
  V2 planned_poi = V2::Zero();  // the shooter's POI
  V2 shooter = V2::Zero();      // where the pass comes from
  V2 spot = V2::Zero();         // the pusher's fixed spot: the POI line runs from it to the target
  int shooter_id = 0;
  bool shot = false;       // the pass is on its way
  int surface = -1;        // chosen push surface (index into push_surfaces()), -1 = none yet
  bool forced = false;     // the push must be tried (corner benchmark): no abort on cond. 3
  bool was_close = false;  // finished condition 4: the ball came within the threshold
  PushPassSight sight;     // when to go
  PushCommitment commit;   // how it meets the ball
  PushAim aim;             // where the pushed ball goes (agents.push.keeper_aim)
};

// The POI the shooter plans before it sees the pusher's mu-field: the middle of the candidate
// range on the pusher-target line (agents.push.poi_min_dist / poi_max_dist), m from the pusher.
inline double planned_poi_distance(const PushParams& p) {
  return 0.5 * (p.poi_min_dist + p.poi_max_dist);
}

// One tick of the pusher as a part's tick (agents/part.h): running, passed when the ball was
// pushed (§3.3.2.1 condition 4), failed when the push aborts (conditions 1-3, the ball lost).
struct PushStep {
  ActionKind action = ActionKind::PreOrient;
  MotionGoal goal;
  PartStatus status = PartStatus::Running;
  std::string_view reason;  // why it passed or failed ("pushed", "ball_past_poi", ...)
  V2 poi = V2::Zero();
  double t_ball_to_poi = 0.0;
  std::optional<PlannedPush> plan;  // a push_static / push_dynamic step whose POI is planned
};

// One tick of the pusher. `intercepted` is the worldmodel's flag (condition 1).
PushStep pusher_step(const Scene& s, PushTask& task, bool intercepted);

// Of `robot`'s housing (agents/housing.h), with its ball radius: the surface (index) and pose that
// give the surface rotation phi_s with the least rotation from the robot's current heading.
struct SurfacePose {
  int surface = 0;
  strategy::RobotPose pose;
};
SurfacePose best_surface(const V2& poi, double phi_s, double heading, const RobotBelief& robot);
SurfacePose surface_pose(int surface, const V2& poi, double phi_s, const RobotBelief& robot);

// The surface with the most room for a POI error (the widest face; of equally wide ones the
// least rotation from `heading`), for a push prepared in advance.
SurfacePose widest_surface(const V2& poi, double phi_s, double heading, const RobotBelief& robot);

// §3.2 pre-orienting: the static push for the planned pass (shooter -> planned POI -> target)
// and the pose (3.28) that meets the planned POI with the task's surface (chosen now, the
// widest, if none is yet: there is time to turn before the pass). With a run-up
// (agents.push.run_up, agents/run_up.h) the dynamic push's pose instead, stood back from along
// its impact velocity by the bang-bang distance.
SurfacePose preorient_pose(PushTask& task, double heading, const AgentParams& p);

// The receiver of a flat pass (ball handling): face the ball, then move onto its path with
// the mouth towards it (§1.2: little speed across the ball's path).
struct ReceiveStep {
  ActionKind action = ActionKind::Receive;
  MotionGoal goal;
  bool done = false;    // holding the ball
  bool missed = false;  // the ball passed or stopped out of reach, or was intercepted
};
// A lob pass (lob_catch: where its bounces have become lower than the handler takes): the
// receiver holds its spot facing the ball until the ball is past that point.
ReceiveStep receiver_step(const Scene& s, const V2& spot, bool shot, bool intercepted,
                          std::optional<V2> lob_catch = std::nullopt);

// Going for a free ball with the handler: the earliest point the robot can reach on its path.
MotionGoal intercept_ball_goal(const Scene& s);

}  // namespace mslsim::agents
