// The push-accuracy experiment (thesis §5.1) measures what it claims: a scripted ideal push in
// the engine (a standing robot, a ball shot at its flat back face with known geometry) against
// the goal-line crossing and the pass's crossing of the pusher-target line worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "matches/config/engine_params.h"
#include "matches/experiments/experiment_push_accuracy.h"

using namespace mslsim;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kBackFaceX = 0.259;  // docs/design.md §3 housing outline: flat back at x = -0.259

struct ScriptedPush {
  PushAccuracyProbe::Result result = PushAccuracyProbe::Result::Pending;
  double along = 0.0, offset = 0.0;
};

// A robot stands so that its back face (outward normal at `normal_angle`) is touched by a ball
// centred at `contact`; the ball comes along `in_angle` at `speed`, from 2 m before the contact.
// The probe watches for the pusher at `pusher` aiming at `target` with D_s = `shot_distance`.
ScriptedPush scripted_push(const Config& config, Vec2 contact, double normal_angle, double in_angle,
                           double speed, Vec2 pusher, Vec2 target, double shot_distance) {
  const engine::EngineParams ep = engine_params(config);
  engine::World world(ep, 1, 0);
  for (Team team : {Team::Home, Team::Away})
    for (int id = 1; id <= kRobotsPerTeam; ++id)
      if (!(team == Team::Home && id == 5)) world.set_robot_active(team, id, false);
  const Vec2 n{std::cos(normal_angle), std::sin(normal_angle)};
  const double reach = kBackFaceX + ep.ball.radius;
  world.place_robot(Team::Home, 5,
                    {contact.x - reach * n.x, contact.y - reach * n.y, normal_angle - kPi});
  const Vec2 d{std::cos(in_angle), std::sin(in_angle)};
  world.place_ball(contact.x - 2.0 * d.x, contact.y - 2.0 * d.y, 0.0, speed * d.x, speed * d.y);
  PushAccuracyProbe probe(pusher, target, shot_distance, 0.5);
  probe.shot();
  ScriptedPush out;
  for (int k = 0; k < 20000 && out.result == PushAccuracyProbe::Result::Pending; ++k) {
    world.step();
    out.result = probe.observe(world.state().ball, world.events());
  }
  out.along = probe.along();
  out.offset = probe.offset();
  return out;
}

Config fine_step() {
  Config c = Config::defaults();
  c.set("sim.dt=0.001");  // the ball enters the housing by at most speed x dt before the impact
  c.set("impact.noise=0");
  return c;
}

}  // namespace

// Normal incidence: the ball comes back along the normal whatever e_t; the normal points from
// the contact at (0.3, goal line), so the ball crosses the line 0.3 m beside the goal centre.
TEST(PushAccuracyExperiment, ProbeMeasuresAStraightPushBackAtTheGoalLine) {
  const Config config = fine_step();
  const double hl = engine_params(config).field.half_length();
  const Vec2 target{0.0, hl}, contact{0.9, hl - 2.5};
  const double normal = std::atan2(hl - contact.y, 0.3 - contact.x);
  const Vec2 u{(target.x - contact.x) / std::hypot(target.x - contact.x, target.y - contact.y),
               (target.y - contact.y) / std::hypot(target.x - contact.x, target.y - contact.y)};
  const Vec2 pusher{contact.x - 1.2 * u.x, contact.y - 1.2 * u.y};  // the pass crosses at D_s = 1.2
  const ScriptedPush r =
      scripted_push(config, contact, normal, normal + kPi, 5.0, pusher, target, 1.2);
  ASSERT_EQ(r.result, PushAccuracyProbe::Result::Kept);
  EXPECT_NEAR(r.along, 1.2, 1e-3);
  EXPECT_NEAR(r.offset, 0.3, 5e-3);
}

// An oblique static push: the hand-worked rigid restitution (thesis (3.13), (3.14) for a standing
// robot; docs/design.md §3) with e_n 0.71, e_t 0.8, the normal at 70 deg and the ball coming along
// 215 deg (35 deg incidence): v1 = (cos 215, sin 215); in the face's frame t = (sin 70, -cos 70),
// v1.n = cos 145 = -0.81915, v1.t = cos(215 - (-20)) = cos 235 = -0.57358;
// v2 = 0.8 (-0.57358) t + 0.71 (0.81915) n = (-0.43119 + 0.19892, 0.15694 + 0.54653)
//    = (-0.23227, 0.70347); from the contact (0.5, hl - 2.4) the ball crosses y = hl at
// x = 0.5 - 2.4 x 0.23227 / 0.70347 = 0.5 - 0.79244 = -0.29244.
TEST(PushAccuracyExperiment, ProbeMeasuresAnObliqueStaticPushAtTheGoalLine) {
  const Config config = fine_step();
  const double hl = engine_params(config).field.half_length();
  const Vec2 target{0.0, hl}, contact{0.5, hl - 2.4};
  const double len = std::hypot(target.x - contact.x, target.y - contact.y);
  const Vec2 u{(target.x - contact.x) / len, (target.y - contact.y) / len};
  const Vec2 pusher{contact.x - 1.2 * u.x, contact.y - 1.2 * u.y};
  const ScriptedPush r = scripted_push(config, contact, 70.0 * kPi / 180.0, 215.0 * kPi / 180.0,
                                       5.0, pusher, target, 1.2);
  ASSERT_EQ(r.result, PushAccuracyProbe::Result::Kept);
  EXPECT_NEAR(r.along, 1.2, 1e-3);
  // The ball enters the housing by up to 5 mm before the impact is resolved: up to 3 mm along
  // the face, which the outgoing path carries to the line.
  EXPECT_NEAR(r.offset, -0.29244, 5e-3);
}

// §5.1's discard rule: a pass crossing the pusher-target line 0.6 m beyond D_s is not counted.
TEST(PushAccuracyExperiment, ProbeDiscardsAPassThatMissesDsByMoreThanHalfAMetre) {
  const Config config = fine_step();
  const double hl = engine_params(config).field.half_length();
  const Vec2 target{0.0, hl}, contact{0.5, hl - 2.4};
  const double len = std::hypot(target.x - contact.x, target.y - contact.y);
  const Vec2 u{(target.x - contact.x) / len, (target.y - contact.y) / len};
  const Vec2 pusher{contact.x - 1.8 * u.x, contact.y - 1.8 * u.y};  // the pass crosses at 1.8 m
  const ScriptedPush r = scripted_push(config, contact, 70.0 * kPi / 180.0, 215.0 * kPi / 180.0,
                                       5.0, pusher, target, 1.2);
  EXPECT_EQ(r.result, PushAccuracyProbe::Result::Discarded);
  EXPECT_NEAR(r.along, 1.8, 1e-3);
}

// The whole experiment with perfect perception: every trial kept, within a few cm. The thesis'
// pusher (`thesis2013`: the pass predicted from the plan until the worldmodel has it) keeps
// the taker's aim error that it learns of late; predicted along the taker's heading, the push
// is within a centimetre or two.
TEST(PushAccuracyExperiment, PerfectPerceptionPushesWithinAFewCentimetres) {
  for (const char* prediction : {"plan", "kick_heading"}) {
    PushAccuracyRequest req;
    req.config = Config::defaults();
    req.config.set("sensors.noise=0");
    req.config.set("impact.noise=0");
    req.config.set(std::string("agents.push.pass_prediction=") + prediction);
    req.trials = 2;
    const nlohmann::json r = run_push_accuracy(req);
    for (const auto& s : r["situations"]) {
      EXPECT_EQ(s["kept"].get<int>(), 2) << s["name"] << " " << prediction;
      EXPECT_LT(s["mean_abs_offset_m"].get<double>(),
                std::string(prediction) == "plan" ? 0.08 : 0.02)
          << s["name"] << " " << prediction;
    }
  }
}
