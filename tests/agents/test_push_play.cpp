#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "agents/housing.h"
#include "agents/push_play.h"
#include "matches/config/agent_params.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

struct Fixture {
  AgentParams p = agent_params(Config::defaults());
  FieldGeometry f = kFieldMsl2024;
  Scene s;
  PushTask task;
  Fixture() {
    s.field = &f;
    s.params = &p;
    s.self_id = 3;
    s.bdf = p.model.bdf;
    s.self.pos = V2(0.8, 8.0);
    s.self.theta = 0.0;
    for (int i = 0; i < kRobotsPerTeam; ++i) s.mates[i].id = i + 1;
    s.mates[2].valid = true;
    s.mates[2].pos = s.self.pos;
    task.shooter = V2(6.8, 10.8);  // the corner arc
    task.shooter_id = 2;
    task.target = V2(0.4, 11.0);
    task.spot = s.self.pos;
    task.planned_poi = s.self.pos + (task.target - s.self.pos).normalized() * 1.2;
  }
  // The ball on its way from the shooter to the POI at `speed`, `along` metres out.
  void shoot(double speed, double along) {
    const V2 u = (task.planned_poi - task.shooter).normalized();
    s.ball.valid = true;
    s.ball.pos = task.shooter + u * along;
    s.ball.vel = u * speed;
    task.shot = true;
  }
};

}  // namespace

TEST(PushPlay, PreOrientationSendsThePlannedPassToTheTarget) {
  Fixture fx;
  const PushStep st = pusher_step(fx.s, fx.task, false);
  EXPECT_EQ(st.action, ActionKind::PreOrient);
  EXPECT_EQ(st.status, PartStatus::Running);
  ASSERT_GE(fx.task.surface, 0);
  EXPECT_FALSE(st.goal.handler_on);
  // §3.2 / (3.28): the robot waits where the chosen surface meets the planned POI: the surface
  // centre (robot frame, turned by the heading) plus a ball radius along its outward normal.
  const strategy::PushSurface surf = push_surfaces(fx.p.robot).faces[fx.task.surface];
  const double c = std::cos(st.goal.heading), sn = std::sin(st.goal.heading);
  const V2 centre = st.goal.target + V2(c * surf.centre.x() - sn * surf.centre.y(),
                                        sn * surf.centre.x() + c * surf.centre.y());
  const double na = st.goal.heading + surf.normal_angle;
  const V2 ball_at = centre + V2(std::cos(na), std::sin(na)) * fx.p.robot.ball_radius;
  EXPECT_NEAR((ball_at - fx.task.planned_poi).norm(), 0.0, 1e-9);
  // The prepared push uses the widest face, the flat back (0.30 m, docs/design.md §3's outline: x =
  // -0.259, |y| <= 0.150): the most room for a pass that misses the POI.
  EXPECT_NEAR(surf.centre.x(), -0.259, 1e-12);
  EXPECT_NEAR(surf.centre.y(), 0.0, 1e-12);
  // Independent check through the forward model: a static robot with this heading bounces the
  // planned pass towards the target.
  const double n = st.goal.heading + push_surfaces(fx.p.robot).faces[fx.task.surface].normal_angle;
  const double phi =
      std::atan2(std::cos(n), std::sin(n));  // normal (cos n, sin n) = (sin phi, cos phi)
  const V2 v1 = (fx.task.planned_poi - fx.task.shooter).normalized() * 3.0;
  const V2 v2 = strategy::forward_impact(v1, V2::Zero(), phi, strategy::ImpactModel::Thesis,
                                         {fx.p.model.e_n, fx.p.model.e_t});
  const V2 want = fx.task.target - fx.task.planned_poi;
  EXPECT_NEAR(std::atan2(v2.y(), v2.x()), std::atan2(want.y(), want.x()), 1e-6);
  // And the ball arrives on the surface's side.
  EXPECT_TRUE(strategy::ball_arrives(v1, V2::Zero(), phi));
}

TEST(PushPlay, AfterTheShotThePusherHeadsForThePoiInTime) {
  Fixture fx;
  fx.shoot(4.0, 1.0);
  const PushStep st = pusher_step(fx.s, fx.task, false);
  EXPECT_EQ(st.status, PartStatus::Running) << st.reason;
  // The POI lies on the line pusher -> target (thesis §3.3.2.1 condition 2's POI).
  const V2 w = (fx.task.target - fx.s.self.pos).normalized();
  const V2 rel = st.poi - fx.s.self.pos;
  EXPECT_NEAR(rel.x() * w.y() - rel.y() * w.x(), 0.0, 1e-9);
  // and on the ball's path, reached after the predicted time (3.5).
  const double d = (st.poi - fx.s.ball.pos).norm();
  const double speed = 4.0, bdf = fx.p.model.bdf;
  const double t_expect = (speed - std::sqrt(speed * speed + 2.0 * bdf * d)) / -bdf;
  EXPECT_NEAR(st.t_ball_to_poi, t_expect, 1e-6);
  EXPECT_TRUE(st.action == ActionKind::PushDynamic || st.action == ActionKind::PushStatic);
  if (st.action == ActionKind::PushDynamic) {
    ASSERT_TRUE(st.goal.velocity_mode);
    // (4.16): about distance / time towards the POI pose.
    EXPECT_GT(st.goal.velocity.dot(st.poi - fx.s.self.pos), 0.0);
  }
}

TEST(PushPlay, FinishedCondition1InterceptedAborts) {
  Fixture fx;
  fx.shoot(4.0, 1.0);
  const PushStep st = pusher_step(fx.s, fx.task, true);
  EXPECT_EQ(st.status, PartStatus::Failed);
  EXPECT_EQ(st.reason, "intercepted");
}

TEST(PushPlay, FinishedCondition2BallPastThePoiAborts) {
  Fixture fx;
  fx.shoot(4.0, 1.0);
  fx.s.ball.vel = -fx.s.ball.vel;  // rolling back towards the corner: no crossing ahead
  const PushStep st = pusher_step(fx.s, fx.task, false);
  EXPECT_EQ(st.status, PartStatus::Failed);
  EXPECT_EQ(st.reason, "ball_past_poi");
}

TEST(PushPlay, FinishedCondition3AHardConditionAborts) {
  Fixture fx;
  fx.shoot(4.0, 1.0);
  // An opponent parks on the pushed ball's path to the target.
  fx.s.opponents.push_back(
      {fx.s.self.pos + (fx.task.target - fx.s.self.pos) * 0.8, fx.p.robot.radius});
  const PushStep st = pusher_step(fx.s, fx.task, false);
  EXPECT_EQ(st.status, PartStatus::Failed);
  EXPECT_FALSE(st.reason.empty());
}

// Our extension of condition 3 after the shot: an abort only helps when the handler could take
// the ball instead (below the receive ranking's zero speed, the capture limit); a faster pass is
// pushed on whatever moved into its way.
TEST(PushPlay, FinishedCondition3AfterTheShotOnlyWhileTheBallCouldBeReceived) {
  const double limit = agent_params(Config::defaults()).skill_selector.receive_speed.zero_at;
  for (const double speed : {limit - 1.0, limit + 1.0}) {
    Fixture fx;
    fx.shoot(speed, 1.0);
    fx.task.sight.moving_seen = true;
    fx.s.ball.vel_sigma = 0.0;
    fx.s.opponents.push_back(
        {fx.s.self.pos + (fx.task.target - fx.s.self.pos) * 0.8, fx.p.robot.radius});
    const PushStep st = pusher_step(fx.s, fx.task, false);
    if (speed < limit) {
      EXPECT_EQ(st.status, PartStatus::Failed) << speed;
      EXPECT_EQ(st.reason, "pushed_path_blocked") << speed;
    } else {
      EXPECT_EQ(st.status, PartStatus::Running) << speed;
    }
  }
}

TEST(PushPlay, FinishedCondition4TheBallCameAndWent) {
  Fixture fx;
  fx.shoot(4.0, 1.0);
  const double threshold =
      fx.p.robot.radius + 2.0 * fx.p.robot.ball_radius + fx.p.push.finished_margin;
  fx.s.ball.pos = fx.s.self.pos + V2(threshold * 0.8, 0.0);
  EXPECT_EQ(pusher_step(fx.s, fx.task, false).status, PartStatus::Running);
  EXPECT_TRUE(fx.task.was_close);
  fx.s.ball.pos = fx.s.self.pos + V2(0.0, threshold * 1.5);  // pushed away
  fx.s.ball.vel = V2(0.0, 2.0);
  const PushStep st = pusher_step(fx.s, fx.task, false);
  EXPECT_EQ(st.status, PartStatus::Passed);
  EXPECT_EQ(st.reason, "pushed");
}

TEST(PushPlay, SurfacePoseTouchesTheBallAtThePoi) {
  // (3.28): with the pose, the ball centre at the POI is one ball radius off the surface centre
  // along the surface normal (an independent reconstruction of the geometry).
  const RobotBelief robot;  // ball radius 0.11 m
  const auto& surfaces = push_surfaces(robot).faces;
  for (int i = 0; i < kPushSurfaceCount; ++i) {
    const V2 poi(1.0, 2.0);
    const double phi = 0.3 + 0.5 * i;
    const SurfacePose sp = surface_pose(i, poi, phi, robot);
    const double c = std::cos(sp.pose.heading), s = std::sin(sp.pose.heading);
    const V2 centre = sp.pose.pos + V2(c * surfaces[i].centre.x() - s * surfaces[i].centre.y(),
                                       s * surfaces[i].centre.x() + c * surfaces[i].centre.y());
    const V2 normal(std::sin(phi), std::cos(phi));
    EXPECT_NEAR((centre + normal * 0.11 - poi).norm(), 0.0, 1e-12);
  }
}

TEST(PushPlay, ReceiverFacesTheBallThenMovesOntoItsPath) {
  Fixture fx;
  fx.s.ball.valid = true;
  fx.s.ball.pos = fx.task.shooter;
  const ReceiveStep wait = receiver_step(fx.s, fx.task.spot, false, false);
  const V2 to_ball = fx.task.shooter - fx.s.self.pos;
  EXPECT_NEAR(wait.goal.heading, std::atan2(to_ball.y(), to_ball.x()), 1e-12);
  EXPECT_TRUE(wait.goal.handler_on);
  // Shot straight at the receiver at 4 m/s: it stays on the path, mouth towards the ball.
  const V2 u = (fx.s.self.pos - fx.task.shooter).normalized();
  fx.s.ball.pos = fx.task.shooter + u * 1.0;
  fx.s.ball.vel = u * 4.0;
  const ReceiveStep go = receiver_step(fx.s, fx.task.spot, true, false);
  EXPECT_FALSE(go.missed);
  EXPECT_NEAR(go.goal.heading, std::atan2(-u.y(), -u.x()), 1e-9);
  const V2 rel = go.goal.target - fx.task.shooter;
  EXPECT_NEAR(std::abs(rel.x() * u.y() - rel.y() * u.x()), 0.0, 1e-6);  // on the ball's line
}

TEST(PushPlay, ReceiverJudgesThePassOnlyOnceItsVelocityIsCertain) {
  Fixture fx;
  fx.s.ball.valid = true;
  // A fresh kick: the filter's velocity still overshoots in a wrong direction (away from the
  // receiver, which would read "the ball passed me"), with a large sigma.
  const V2 u = (fx.s.self.pos - fx.task.shooter).normalized();
  fx.s.ball.pos = fx.task.shooter + u * 0.3;
  fx.s.ball.vel = V2(-u.y(), u.x()) * 10.0;
  fx.s.ball.vel_sigma = 2.0 * fx.p.kick.track_vel_sigma;
  const ReceiveStep early = receiver_step(fx.s, fx.task.spot, true, false);
  EXPECT_FALSE(early.missed);
  EXPECT_EQ(early.goal.target, fx.task.spot);  // holds the spot the pass was aimed at
  // The same estimate once certain is believed: the receiver leaves its spot for that path.
  fx.s.ball.vel_sigma = 0.5 * fx.p.kick.track_vel_sigma;
  const ReceiveStep sure = receiver_step(fx.s, fx.task.spot, true, false);
  EXPECT_GT((sure.goal.target - fx.task.spot).norm(), 0.5);
  EXPECT_NEAR(sure.goal.heading, std::atan2(-u.x(), u.y()), 1e-9);  // mouth against that velocity
}

// Kicked but not yet tracked: the pusher predicts the pass from the kicker's heading when it
// fired (agents.push.pass_prediction = kick_heading), and meets it where that line crosses the
// planned pusher-target line; with `plan` it keeps the planned POI.
TEST(PushPlay, UntilTrackedThePassIsPredictedAlongTheKickersHeading) {
  for (bool heading : {true, false}) {
    Fixture fx;
    fx.p.push.predict_from_kick_heading = heading;
    fx.task.shot = true;
    fx.task.sight.t_kick = 0.0;
    fx.task.sight.kick_speed = 6.0;
    const V2 planned = (fx.task.planned_poi - fx.task.shooter).normalized();
    const double off = 0.03;  // rad: the kicker fired this far off the plan
    const V2 d(std::cos(off) * planned.x() - std::sin(off) * planned.y(),
               std::sin(off) * planned.x() + std::cos(off) * planned.y());
    fx.task.sight.kick_dir = d;
    fx.s.t = 0.1;
    fx.s.ball.valid = false;  // the worldmodel has not got the pass yet
    const PushStep st = pusher_step(fx.s, fx.task, false);
    ASSERT_EQ(st.status, PartStatus::Running) << st.reason;
    // shooter + a d = planned_poi + b w, by Cramer's rule.
    const V2 w = (fx.task.target - fx.task.planned_poi).normalized();
    const V2 dir = heading ? d : planned;
    const V2 r = fx.task.planned_poi - fx.task.shooter;
    const double det = dir.x() * (-w.y()) - dir.y() * (-w.x());
    const double a = (r.x() * (-w.y()) - r.y() * (-w.x())) / det;
    const V2 expect = fx.task.shooter + dir * a;
    EXPECT_NEAR((st.poi - expect).norm(), 0.0, 1e-9) << (heading ? "kick_heading" : "plan");
    if (!heading) {
      EXPECT_NEAR((st.poi - fx.task.planned_poi).norm(), 0.0, 1e-9);
    }
  }
}

namespace {

// The surface choices by their plain definition: every surface's whole pose, then the least
// turn (best) or the widest face with the least turn among equally wide ones (widest).
SurfacePose best_of_all_poses(const V2& poi, double phi_s, double heading, const RobotBelief& r,
                              bool widest_first) {
  SurfacePose best;
  double widest = -1.0, least = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kPushSurfaceCount; ++i) {
    const SurfacePose sp = surface_pose(i, poi, phi_s, r);
    const double turn = std::abs(wrap_angle(sp.pose.heading - heading));
    const double half = push_surfaces(r).half_length[i];
    const bool take = widest_first
                          ? (half > widest + 1e-3 || (half > widest - 1e-3 && turn < least))
                          : turn < least;
    if (take) {
      widest = std::max(widest, half);
      least = turn;
      best = sp;
    }
  }
  return best;
}

TEST(PushPlay, SurfaceChoicesNeedOnlyTheChosenPose) {
  std::mt19937_64 rng(77);
  const auto u = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  for (int k = 0; k < 2000; ++k) {
    const V2 poi(u(-6, 6), u(-9, 9));
    const double phi = u(-3.2, 3.2), heading = u(-3.2, 3.2);
    const RobotBelief r;
    for (bool widest_first : {false, true}) {
      const SurfacePose a =
          widest_first ? widest_surface(poi, phi, heading, r) : best_surface(poi, phi, heading, r);
      const SurfacePose b = best_of_all_poses(poi, phi, heading, r, widest_first);
      EXPECT_EQ(a.surface, b.surface) << k;
      EXPECT_EQ(a.pose.heading, b.pose.heading) << k;
      EXPECT_EQ(a.pose.pos.x(), b.pose.pos.x()) << k;
      EXPECT_EQ(a.pose.pos.y(), b.pose.pos.y()) << k;
    }
  }
}

}  // namespace

// The push surfaces of any housing: on a regular decagon of circumradius R (vertex i at angle
// (i - 0.5) 2 pi / 10) every face's centre is at the apothem R cos(pi / 10) along its outward
// normal, and half of it is R sin(pi / 10) long; the push surfaces are faces 2 to 8.
TEST(PushPlay, PushSurfacesOfARegularHousing) {
  const double R = 0.3, step = 2.0 * std::numbers::pi / 10.0;
  HousingOutline decagon{};
  for (int i = 0; i < kHousingVertices; ++i)
    decagon[i] = {R * std::cos((i - 0.5) * step), R * std::sin((i - 0.5) * step)};
  const PushSurfaces ps = push_surfaces(decagon);
  ASSERT_EQ(ps.list.size(), static_cast<std::size_t>(kPushSurfaceCount));
  for (int k = 0; k < kPushSurfaceCount; ++k) {
    const double a = (k + 2) * step;  // face k + 2's outward direction
    EXPECT_NEAR(wrap_angle(ps.faces[k].normal_angle - a), 0.0, 1e-12) << k;
    EXPECT_NEAR(
        (ps.faces[k].centre - R * std::cos(0.5 * step) * V2(std::cos(a), std::sin(a))).norm(), 0.0,
        1e-12);
    EXPECT_NEAR(ps.half_length[k], R * std::sin(0.5 * step), 1e-12);
    EXPECT_EQ(ps.list[static_cast<std::size_t>(k)].normal_angle, ps.faces[k].normal_angle);
  }
  // A robot's own housing: the same as worked out directly.
  RobotBelief robot;
  robot.housing = decagon;
  EXPECT_EQ(push_surfaces(robot).faces[3].normal_angle, ps.faces[3].normal_angle);
}

namespace {

// The pusher of `fx` driven in a closed loop as a match drives it: a command every `dt` (the
// strategy at every tick), held for the tick, the robot's velocity following it within its
// acceleration (the engine's rule, engine/drive_limits.cpp, written out here) and a position
// goal held standing (the pusher is at its pose). The ball rolls at the belief's deceleration.
// Returns the robot at the moment the ball reaches the POI, and the last plan.
struct DrivenPush {
  V2 pos = V2::Zero(), vel = V2::Zero();
  std::optional<PlannedPush> plan;
  bool dynamic = false;  // some step was a dynamic push
  bool reached = false;  // the ball reached the POI
  std::string ended;     // why the push ended before, if it did
};
DrivenPush drive_push(Fixture& fx, double dt) {
  DrivenPush out;
  fx.s.command_period = dt;
  const double a = fx.p.robot.max_accel;
  for (double t = 0.0; t < 3.0; t += dt) {
    const PushStep st = pusher_step(fx.s, fx.task, false);
    if (st.status != PartStatus::Running) {
      out.ended = std::string(st.reason) + " at t = " + std::to_string(t) + " " +
                  std::to_string(static_cast<int>(st.action));
      break;
    }
    if (st.plan) out.plan = st.plan;
    out.dynamic = out.dynamic || st.action == ActionKind::PushDynamic;
    const V2 u = fx.s.ball.vel.normalized();
    if (!out.plan || (out.plan->poi - fx.s.ball.pos).dot(u) <= 0.0) {
      out.reached = out.plan.has_value();
      break;
    }
    const V2 cmd = st.goal.velocity_mode ? st.goal.velocity : V2::Zero();
    V2 dv = cmd - fx.s.self.vel;
    if (dv.norm() > a * dt) dv *= a * dt / dv.norm();
    fx.s.self.vel += dv;
    fx.s.self.pos += fx.s.self.vel * dt;
    const double speed = std::max(0.0, fx.s.ball.vel.norm() + fx.p.model.bdf * dt);
    fx.s.ball.pos += fx.s.ball.vel * dt;
    fx.s.ball.vel = u * speed;
    fx.s.t += dt;
  }
  out.pos = fx.s.self.pos;
  out.vel = fx.s.self.vel;
  return out;
}

// The pusher standing at its pre-oriented pose, the planner the time-and-velocity one (§6.2).
Fixture standing_time_velocity_pusher() {
  Fixture fx;
  fx.p.motion.planner = MotionPlanner::TimeVelocity;
  const PushStep pre = pusher_step(fx.s, fx.task, false);
  fx.s.self.pos = pre.goal.target;
  fx.s.self.theta = pre.goal.heading;
  fx.s.mates[2].pos = fx.s.self.pos;
  return fx;
}

}  // namespace

// A slow pass leaves time to build up speed: the dynamic push is driven as planned, the robot
// meeting the ball at the plan's pose with the plan's velocity. Commands read the plan's velocity
// at the end of the tick they hold for; read 1 ms ahead, a 5 ms tick would drive the robot at a
// fifth of its acceleration and it would arrive nearly standing.
TEST(PushPlay, ADynamicPushIsDrivenAsPlanned) {
  Fixture fx = standing_time_velocity_pusher();
  fx.p.push.dynamic_push_speed =
      3.0;  // a little more than the static rebound: the robot meets the ball at about 0.6 m/s
  fx.shoot(4.0, 3.0);
  const DrivenPush d = drive_push(fx, 0.005);
  ASSERT_TRUE(d.reached) << d.ended;
  ASSERT_TRUE(d.dynamic);
  ASSERT_TRUE(d.plan);
  const V2 vr = d.plan->vr;
  ASSERT_GT(vr.norm(), 0.2) << "a dynamic push that moves";
  const SurfacePose pose = surface_pose(d.plan->surface, d.plan->poi, d.plan->phi_s, fx.p.robot);
  EXPECT_LT((d.pos - pose.pose.pos).norm(), 0.05);
  EXPECT_NEAR(d.vel.x(), vr.x(), 0.25 * vr.norm());
  EXPECT_NEAR(d.vel.y(), vr.y(), 0.25 * vr.norm());
}

// A corner pass (7.5 m/s) 0.7 s from the POI: to send it on at 4 m/s the robot would need more
// than 1 m/s there, and a robot standing at its pose reaches at most 0.414 a T (back off, then
// accelerate through the pose: 0.72 m/s at a = 2.5 m/s^2). No dynamic push then: it pushes
// standing, with the static push's surface angle, which sends the ball to the target.
TEST(PushPlay, ADynamicPushTheRobotCannotDriveIsAStaticPush) {
  Fixture fx = standing_time_velocity_pusher();
  const V2 u = (fx.task.planned_poi - fx.task.shooter).normalized();
  const double to_poi = 7.5 * 0.7;
  fx.shoot(7.5, (fx.task.planned_poi - fx.task.shooter).norm() - to_poi);
  const PushStep st = pusher_step(fx.s, fx.task, false);
  ASSERT_EQ(st.status, PartStatus::Running) << st.reason;
  ASSERT_TRUE(st.plan);
  const V2 v1 = st.plan->v1;  // the pass as it reaches the POI
  EXPECT_NEAR(v1.dot(u), 7.5 + fx.p.model.bdf * st.t_ball_to_poi, 0.01);
  // The independent bound: the dynamic solution's robot velocity against what a standing robot
  // can reach in the time the ball needs.
  const strategy::PushSolution dyn = strategy::solve_dynamic_push(
      v1, (fx.task.target - st.poi).normalized() * fx.p.push.dynamic_push_speed,
      strategy::ImpactModel::Thesis, {fx.p.model.e_n, fx.p.model.e_t});
  ASSERT_TRUE(dyn.feasible);
  const double reach =
      (std::sqrt(2.0) / (2.0 + std::sqrt(2.0))) * fx.p.robot.max_accel * st.t_ball_to_poi;
  ASSERT_GT(dyn.vr.norm(), reach);
  EXPECT_EQ(st.action, ActionKind::PushStatic);
  EXPECT_EQ(st.plan->vr, V2::Zero());
  // Standing, its surface sends the pass at the target (the forward model, robot at rest).
  const V2 v2 =
      strategy::forward_impact(v1, V2::Zero(), st.plan->phi_s, strategy::ImpactModel::Thesis,
                               {fx.p.model.e_n, fx.p.model.e_t});
  const V2 want = fx.task.target - st.poi;
  EXPECT_NEAR(std::atan2(v2.y(), v2.x()), std::atan2(want.y(), want.x()), 0.02);
}

// The push's state in its slices (agents/push_play.h): the sight of the pass remembers its last
// reliable track, so that a ball lost from sight afterwards is pushed on that track (the same
// straight path, so the same POI) instead of aborting as "ball_lost"; a static push, once
// committed, stays static.
TEST(PushPlay, TheSightRemembersThePassAndTheCommitmentHolds) {
  Fixture fx;
  fx.s.t = 1.0;
  fx.shoot(4.0, 1.0);
  const PushStep seen = pusher_step(fx.s, fx.task, false);
  ASSERT_EQ(seen.status, PartStatus::Running) << seen.reason;
  EXPECT_TRUE(fx.task.sight.moving_seen);
  EXPECT_EQ(fx.task.sight.last_track.pos, fx.s.ball.pos);
  EXPECT_DOUBLE_EQ(fx.task.sight.t_last_track, 1.0);
  const bool committed_static = fx.task.commit.static_push;
  EXPECT_EQ(committed_static, seen.action == ActionKind::PushStatic);
  fx.s.t = 1.05;
  fx.s.ball.valid = false;  // lost from sight
  const PushStep held = pusher_step(fx.s, fx.task, false);
  EXPECT_EQ(held.status, PartStatus::Running) << held.reason;
  EXPECT_DOUBLE_EQ(fx.task.sight.t_last_track, 1.0);
  EXPECT_NEAR((held.poi - seen.poi).norm(), 0.0, 1e-9);
  EXPECT_LT(held.t_ball_to_poi, seen.t_ball_to_poi);
  if (committed_static) {
    EXPECT_EQ(held.action, ActionKind::PushStatic);
  }
}
