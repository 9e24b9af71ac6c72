// The run-up before a dynamic push (agents/run_up.h) against the bang-bang bound and the
// time-and-velocity planner.
#include <gtest/gtest.h>

#include <cmath>

#include "agents/run_up.h"
#include "matches/config/agent_params.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

// A corner pass from the arc to a POI 1.2 m before a pusher at (0.8, 8), pushed at the goal.
struct Corner {
  AgentParams p = agent_params(Config::defaults());
  V2 shooter{6.8, 10.8};
  V2 target{0.4, 11.0};
  V2 poi;
  Corner() {
    poi = V2(0.8, 8.0) + (target - V2(0.8, 8.0)).normalized() * 1.2;
    p.push.run_up = true;
    p.motion.planner = MotionPlanner::TimeVelocity;
    p.model.impact = ImpactBelief::Rigid;
    p.push.dynamic_push_speed = 7.0;
  }
};

}  // namespace

TEST(RunUp, TheBangBangBound) {
  // From rest at 2.5 m/s^2 over 0.338 m: v = sqrt(2 a s) = 1.3 m/s, t = sqrt(2 s / a) = 0.52 s = v
  // / a.
  EXPECT_NEAR(run_up_speed(0.338, 2.5), 1.3, 1e-12);
  EXPECT_NEAR(run_up_time(0.338, 2.5), 0.52, 1e-12);
  EXPECT_NEAR(run_up_distance(1.3, 2.5), 0.338, 1e-12);
}

TEST(RunUp, ThePlannedPassFollowsTheDecelerationLaw) {
  // 5 m to arrive at 8 m/s with bdf -0.6: v0 = sqrt(64 + 6) (3.5), t = (v0 - 8) / 0.6 (3.6).
  const PlannedPass pass = planned_pass(V2(0.0, 0.0), V2(3.0, 4.0), 8.0, -0.6, 2.0, 10.0);
  EXPECT_NEAR(pass.v1.norm(), 8.0, 1e-12);
  EXPECT_NEAR(pass.v1.x() / pass.v1.norm(), 0.6, 1e-12);
  EXPECT_NEAR(pass.time, (std::sqrt(70.0) - 8.0) / 0.6, 1e-12);
}

TEST(RunUp, TheStartReachesThePlannedVelocityInTimeWhereThePoseCannot) {
  Corner c;
  const std::optional<RunUp> r = plan_run_up(c.shooter, c.poi, c.target, c.p);
  ASSERT_TRUE(r.has_value());
  const double a = c.p.robot.max_accel;
  // The bang-bang bound: from rest over `back` the robot reaches exactly |vr|, in |vr| / a.
  EXPECT_NEAR(run_up_speed(r->back, a), r->vr.norm(), 1e-9);
  EXPECT_NEAR(r->time, r->vr.norm() / a, 1e-9);
  const PlannedPass pass = planned_pass(c.shooter, c.poi, c.p.push.arrival_speed, c.p.model.bdf,
                                        c.p.kick.pass_speed_min, c.p.kick.pass_speed_max);
  EXPECT_LE(r->time, pass.time);
  // A second method: the time-and-velocity planner drives it from rest at the start, back
  // along vr, to the impact point at vr in the pass's time; from rest at the impact point itself
  // it cannot.
  strategy::TrajectoryRequest req;
  req.to.pos = V2(0.0, 0.0);
  req.to.vel = r->vr;
  req.time = pass.time;
  req.vmax = c.p.robot.max_speed;
  req.amax = a;
  req.from.pos = -r->vr.normalized() * r->back;
  EXPECT_TRUE(strategy::plan_trajectory(req).feasible);
  req.from.pos = V2(0.0, 0.0);
  EXPECT_FALSE(strategy::plan_trajectory(req).feasible);
}

TEST(RunUp, NoRunUpWhereTheDynamicPushDoesNotGain) {
  Corner c;
  // The static push of a pass arriving at 8 m/s sends it on faster than 4 m/s: nothing to gain.
  c.p.push.dynamic_push_speed = 4.0;
  EXPECT_FALSE(plan_run_up(c.shooter, c.poi, c.target, c.p).has_value());
  c.p.push.dynamic_push_speed = 7.0;
  c.p.motion.planner = MotionPlanner::VelocityLimiting;  // no planned velocity to reach
  EXPECT_FALSE(plan_run_up(c.shooter, c.poi, c.target, c.p).has_value());
  c.p.motion.planner = MotionPlanner::TimeVelocity;
  c.p.push.run_up = false;
  EXPECT_FALSE(plan_run_up(c.shooter, c.poi, c.target, c.p).has_value());
}
