// The referee with a real engine::World and scripted robots (no agents): the ball is placed in
// the world by the set-piece commands, and a short scripted match runs kick-off, a pass, a goal,
// the kick-off of the conceding team, an out over the touch line, the throw-in, half time, the
// second half's kick-off by the other team and the end of the game from the engine's own
// events — for both teams on both sides of the field.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "tests/referee/referee_test_util.h"

namespace mslsim::referee::test {
namespace {

#if !MSLSIM_HAVE_ENGINE
TEST(RefereeWorld, NeedsTheEngine) { GTEST_SKIP() << "engine target not built yet"; }
#else

constexpr double kPi = std::numbers::pi;
using K = RefboxCommandKind;
using E = RefereeEventKind;

// The engine defaults of docs/design.md §3 (matches/config/engine.json), written out so that this
// suite needs no configuration; perfect sensors and impacts without noise.
engine::EngineParams world_params() {
  engine::EngineParams p;
  p.dt = 0.002;
  p.field = kFieldMsl2024;
  p.ball = {.radius = 0.11,
            .mass = 0.43,
            .bdf = -0.6,
            .model = engine::BallModel::ConstantDeceleration,
            .slide_to_roll_ratio = 0.61,
            .slip_deceleration = 3.9,
            .floor_restitution = 0.65,
            .gravity = 9.81,
            .wall_restitution = 0.5};
  auto& r = p.robot;
  r.mass = 35.0;
  r.height = 0.8;
  r.max_speed = 5.0;
  r.max_accel = 2.5;
  r.max_brake = 4.0;
  r.max_omega = 6.0;
  r.max_alpha = 5.0;
  r.with_ball_forward = 1.5;
  r.with_ball_sideways = 0.5;
  r.with_ball_omega = 2.5;
  r.with_ball_accel = 1.0;
  r.max_kick_speed = 10.0;
  r.max_lob_speed = 9.5;
  r.min_lob_angle = 17.0 * kPi / 180.0;
  r.max_lob_angle = 48.0 * kPi / 180.0;
  r.capture_speed_certain = 3.0;
  r.capture_speed_max = 7.0;
  r.capture_range = 0.4;
  r.capture_half_angle = 20.0 * kPi / 180.0;
  r.handler_hold_release_tolerance = 0.3;
  r.handler_depth = 0.06;
  r.contact_friction = 0.3;
  r.contact_restitution = 0.1;
  p.impact = {.e_n = 0.71, .e_t = 0.8, .noise = 0.0, .push_speed = 0.05};
  p.sensors = {.noise = 0.0,
               .rate_hz = 68.0,
               .latency = 0.1,
               .range = 8.0,
               .ball_sigma_a = 0.01,
               .ball_sigma_b = -0.01,
               .ball_sigma_c = 0.039,
               .robot_sigma = 0.05,
               .self_sigma = 0.02,
               .self_theta_sigma = 0.01};
  return p;
}

class RefereeWorld : public testing::TestWithParam<Side> {
 protected:
  Side s = GetParam();
  engine::World world{world_params(), 7};
  RefereeParams params = [this] {
    RefereeParams p = rule_params();
    p.first_kickoff = s.t(Team::Home);
    p.half_duration = 20.0;
    return p;
  }();
  Referee ref{params, world.params()};
  std::vector<RefereeEvent> log;

  void place(Team as_built, int id, double x, double y, double theta) {
    const Vec2 q = s.p(x, y);
    world.place_robot(s.t(as_built), id, {q.x, q.y, s.heading(theta)});
    world.command(s.t(as_built), id, DriveCommand{});
  }
  // Home (as built) in its own half, away in its own, nobody near the centre line's path.
  void formation() {
    place(Team::Home, 1, 0.0, -10.0, kPi / 2);
    place(Team::Home, 2, -3.0, -1.0, kPi / 2);
    place(Team::Home, 3, 0.0, -2.5, kPi / 2);
    place(Team::Home, 4, -5.0, -4.0, kPi / 2);
    place(Team::Home, 5, 5.0, -4.0, kPi / 2);
    place(Team::Away, 1, 3.0, 10.0, -kPi / 2);
    place(Team::Away, 2, -2.5, 6.0, -kPi / 2);
    place(Team::Away, 3, -3.0, 2.5, -kPi / 2);
    place(Team::Away, 4, 5.0, 4.0, -kPi / 2);
    place(Team::Away, 5, -5.0, 4.0, -kPi / 2);
  }
  std::span<const RefereeEvent> step() {
    world.step();
    const auto out = ref.update(world);
    log.insert(log.end(), out.begin(), out.end());
    return out;
  }
  static bool has_command(std::span<const RefereeEvent> out, K k) {
    for (const auto& e : out) {
      if (e.kind == E::Refbox && e.command.kind == k) return true;
    }
    return false;
  }
  // Steps until `k` is commanded (at most `limit` simulated seconds).
  bool run_until_command(K k, double limit) {
    const double end = world.time() + limit;
    while (world.time() < end) {
      if (has_command(step(), k)) return true;
    }
    return false;
  }
  Vec2 ball() const { return {world.state().ball.x, world.state().ball.y}; }
};

TEST_P(RefereeWorld, SetPieceCommandsPlaceTheBallInTheWorld) {
  formation();
  world.place_ball(s.p(2.0, 3.0).x, s.p(2.0, 3.0).y);
  const Vec2 spot = s.p(6.75, 10.75);
  ref.begin_set_piece(world, K::Corner, s.t(Team::Home), spot);
  EXPECT_NEAR(ball().x, spot.x, 1e-6);
  EXPECT_NEAR(ball().y, spot.y, 1e-6);
  // Knocked away during positioning: START puts it back.
  world.place_ball(s.p(5.5, 9.0).x, s.p(5.5, 9.0).y);
  ASSERT_TRUE(run_until_command(K::Start, 2.0));
  EXPECT_NEAR(ball().x, spot.x, 1e-6);
  EXPECT_NEAR(ball().y, spot.y, 1e-6);
}

TEST_P(RefereeWorld, AScriptedHalfKickoffGoalRestartOutThrowInHalfTime) {
  formation();
  place(Team::Home, 3, 0.0, -0.35, kPi / 2);  // the kick-off taker behind the ball
  ref.begin_match(world);
  EXPECT_NEAR(ball().x, 0.0, 1e-6);
  ASSERT_TRUE(run_until_command(K::Start, 1.0));

  // Kick-off: home 3 passes forward; home 2 receives at (0, 3) facing its own goal.
  DriveCommand pass;
  pass.kick = true;
  pass.kick_speed = 2.5;
  world.command(s.t(Team::Home), 3, pass);
  place(Team::Home, 2, 0.0, 3.0, -kPi / 2);
  const double end_capture = world.time() + 3.0;
  while (!world.robot(s.t(Team::Home), 2).has_ball && world.time() < end_capture) step();
  ASSERT_TRUE(world.robot(s.t(Team::Home), 2).has_ball) << "the pass was not received";
  EXPECT_TRUE(ref.ball_in_play());
  // Turn with the ball towards the away goal (a proportional turn within the with-ball
  // rotation limit, so that it stops on target), then shoot.
  const double target = s.heading(kPi / 2);
  const double end_turn = world.time() + 5.0;
  while (world.time() < end_turn) {
    const auto& me = world.robot(s.t(Team::Home), 2);
    const double err = std::remainder(target - me.theta, 2 * kPi);
    if (std::abs(err) < 0.01 && std::abs(me.omega) < 0.05) break;
    DriveCommand turn;
    turn.omega = std::clamp(3.0 * (std::abs(err) > 3.0 ? 3.0 : err), -2.0, 2.0);
    world.command(s.t(Team::Home), 2, turn);
    step();
  }
  ASSERT_TRUE(world.robot(s.t(Team::Home), 2).has_ball) << "lost the ball while turning";
  DriveCommand shot;
  shot.kick = true;
  shot.kick_speed = 6.0;
  world.command(s.t(Team::Home), 2, shot);
  ASSERT_TRUE(run_until_command(K::Goal, 4.0)) << "no goal";
  EXPECT_EQ(ref.score().of(s.t(Team::Home)), 1);
  EXPECT_EQ(ref.score().of(s.t(Team::Away)), 0);

  // The conceding team kicks off; the scorers go back to their half.
  ASSERT_TRUE(run_until_command(K::Kickoff, 2.0));
  EXPECT_EQ(ref.last_command().team, s.t(Team::Away));
  EXPECT_NEAR(ball().x, 0.0, 1e-6);
  EXPECT_NEAR(ball().y, 0.0, 1e-6);
  formation();
  place(Team::Away, 3, -0.35, 0.0, 0.0);  // the away taker beside the ball, facing +x
  ASSERT_TRUE(run_until_command(K::Start, 2.0));
  // It kicks the ball over the touch line.
  DriveCommand out_kick;
  out_kick.kick = true;
  out_kick.kick_speed = 4.0;
  world.command(s.t(Team::Away), 3, out_kick);
  ASSERT_TRUE(run_until_command(K::Stop, 5.0)) << "the ball did not go out";
  ASSERT_TRUE(run_until_command(K::Throwin, 2.0));
  EXPECT_EQ(ref.last_command().team, s.t(Team::Home));
  // On the touch line where it crossed.
  EXPECT_NEAR(std::abs(ball().x), 7.0, 1e-6);
  EXPECT_GT(s.vx(ball().x), 0.0);
  EXPECT_LT(std::abs(ball().y), 0.5);

  // Throw-in by home 5 from outside the line, back into the field.
  formation();
  const double y_in = s.mirrored ? -ball().y : ball().y;
  place(Team::Home, 5, 7.35, y_in, kPi);
  ASSERT_TRUE(run_until_command(K::Start, 2.0));
  DriveCommand throw_in;
  throw_in.kick = true;
  throw_in.kick_speed = 2.0;
  world.command(s.t(Team::Home), 5, throw_in);
  ASSERT_TRUE(run_until_command(K::HalfTime, 15.0));
  EXPECT_EQ(ref.play_mode(), PlayMode::HalfTime);

  // The whole decision record, in order.
  std::vector<std::pair<K, std::optional<Team>>> cmds;
  for (const auto& e : log) {
    if (e.kind == E::Refbox) cmds.emplace_back(e.command.kind, e.command.team);
  }
  const Team H = s.t(Team::Home), A = s.t(Team::Away);
  const std::vector<std::pair<K, std::optional<Team>>> want = {{K::Start, std::nullopt},
                                                               {K::Stop, std::nullopt},
                                                               {K::Goal, H},
                                                               {K::Kickoff, A},
                                                               {K::Start, std::nullopt},
                                                               {K::Stop, std::nullopt},
                                                               {K::Throwin, H},
                                                               {K::Start, std::nullopt},
                                                               {K::Stop, std::nullopt},
                                                               {K::HalfTime, std::nullopt}};
  EXPECT_EQ(cmds, want);  // FIRST_HALF and the first KICKOFF came from begin_match()
  const auto goals = of_kind(log, E::Goal);
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_TRUE(goals[0].valid);
  EXPECT_EQ(goals[0].robot, (RobotRef{H, 2}));
  const auto outs = of_kind(log, E::Out);
  ASSERT_EQ(outs.size(), 1u);
  EXPECT_EQ(outs[0].line, engine::Line::Touch);
  EXPECT_EQ(outs[0].robot, (RobotRef{A, 3}));
  EXPECT_TRUE(of_kind(log, E::Foul).empty());
  EXPECT_TRUE(of_kind(log, E::TooClose).empty());
  EXPECT_EQ(of_kind(log, E::SetPieceTaken).size(), 3u);

  // The second half: kicked off by the other team than the first, then the end of the game.
  ASSERT_TRUE(run_until_command(K::SecondHalf, 5.0));
  EXPECT_EQ(ref.half(), 2);
  EXPECT_EQ(ref.last_command().kind, K::Kickoff);
  EXPECT_EQ(ref.last_command().team, A);
  formation();
  place(Team::Away, 3, 0.0, 0.35, -kPi / 2);
  ASSERT_TRUE(run_until_command(K::Start, 2.0));
  ASSERT_TRUE(run_until_command(K::EndGame, 25.0));
  EXPECT_EQ(ref.play_mode(), PlayMode::Ended);
  EXPECT_EQ(ref.score().of(H), 1);
  EXPECT_EQ(ref.score().of(A), 0);
}

TEST_P(RefereeWorld, AShotStraightFromTheKickoffIsNoGoal) {
  formation();
  place(Team::Home, 3, 0.0, -0.35, kPi / 2);
  ref.begin_match(world);
  ASSERT_TRUE(run_until_command(K::Start, 1.0));
  DriveCommand shot;
  shot.kick = true;
  shot.kick_speed = 8.0;
  world.command(s.t(Team::Home), 3, shot);
  ASSERT_TRUE(run_until_command(K::Stop, 4.0));
  const auto goals = of_kind(log, E::Goal);
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_FALSE(goals[0].valid);
  EXPECT_EQ(goals[0].reason, GoalInvalidReason::Indirect);
  EXPECT_EQ(ref.score(), Score{});
  ASSERT_TRUE(run_until_command(K::Goalkick, 2.0));
  EXPECT_EQ(ref.last_command().team, s.t(Team::Away));
  EXPECT_NEAR(std::abs(ball().x), 3.5, 1e-6);  // Box2D keeps positions in float
  EXPECT_NEAR(ball().y, s.p(0.0, 7.4).y, 1e-6);
}

TEST_P(RefereeWorld, OverTheGoalLineByAnAttackerIsAGoalKick) {
  formation();
  ref.begin_set_piece(world, K::DropBall, std::nullopt, s.p(4.0, 8.0));
  ASSERT_TRUE(run_until_command(K::Start, 1.0));
  place(Team::Home, 4, 4.0, 7.65, kPi / 2);
  DriveCommand kick;
  kick.kick = true;
  kick.kick_speed = 3.0;
  world.command(s.t(Team::Home), 4, kick);
  ASSERT_TRUE(run_until_command(K::Stop, 4.0));
  const auto outs = of_kind(log, E::Out);
  ASSERT_EQ(outs.size(), 1u);
  EXPECT_EQ(outs[0].line, engine::Line::Goal);
  EXPECT_EQ(outs[0].robot, (RobotRef{s.t(Team::Home), 4}));
  ASSERT_TRUE(run_until_command(K::Goalkick, 2.0));
  EXPECT_EQ(ref.last_command().team, s.t(Team::Away));
  EXPECT_NEAR(ball().x, s.p(3.5, 7.4).x, 1e-6);
  EXPECT_NEAR(ball().y, s.p(3.5, 7.4).y, 1e-6);
}

TEST_P(RefereeWorld, DribblingTheHeldBallMoreThanThreeMetresIsAFoul) {
  formation();
  ref.begin_set_piece(world, K::DropBall, std::nullopt, s.p(0.0, 2.0));
  ASSERT_TRUE(run_until_command(K::Start, 1.0));
  place(Team::Home, 2, 0.0, 1.65, kPi / 2);
  const double end = world.time() + 1.0;
  while (!world.robot(s.t(Team::Home), 2).has_ball && world.time() < end) step();
  ASSERT_TRUE(world.robot(s.t(Team::Home), 2).has_ball);
  const Vec2 caught = ball();
  DriveCommand drive;
  drive.vx = 1.2;  // forward, within the with-ball limit
  world.command(s.t(Team::Home), 2, drive);
  ASSERT_TRUE(run_until_command(K::Stop, 6.0));
  const auto fouls = of_kind(log, E::Foul);
  ASSERT_EQ(fouls.size(), 1u);
  EXPECT_EQ(fouls[0].rule, FoulRule::DribbleDistance);
  EXPECT_EQ(fouls[0].robot, (RobotRef{s.t(Team::Home), 2}));
  const double dribbled = std::hypot(fouls[0].x - caught.x, fouls[0].y - caught.y);
  EXPECT_GT(dribbled, 3.0);
  EXPECT_LT(dribbled, 3.01);  // called within one step of crossing the limit
  ASSERT_TRUE(run_until_command(K::Freekick, 2.0));
  EXPECT_EQ(ref.last_command().team, s.t(Team::Away));
}

TEST_P(RefereeWorld, DrivingIntoAnOpponentIsCharging) {
  formation();
  ref.begin_set_piece(world, K::DropBall, std::nullopt, s.p(4.0, 3.0));
  ASSERT_TRUE(run_until_command(K::Start, 1.0));
  place(Team::Home, 2, -3.0, -4.0, kPi / 2);
  place(Team::Away, 3, -3.0, 0.0, -kPi / 2);
  DriveCommand ram;
  ram.vx = 3.0;
  world.command(s.t(Team::Home), 2, ram);
  ASSERT_TRUE(run_until_command(K::Stop, 4.0));
  const auto fouls = of_kind(log, E::Foul);
  ASSERT_EQ(fouls.size(), 1u);
  EXPECT_EQ(fouls[0].rule, FoulRule::Charging);
  EXPECT_EQ(fouls[0].robot, (RobotRef{s.t(Team::Home), 2}));
  ASSERT_TRUE(run_until_command(K::Freekick, 2.0));
  EXPECT_EQ(ref.last_command().team, s.t(Team::Away));
  EXPECT_NEAR(ball().x, s.p(-3.0, -0.26).x, 0.05);  // where they met
  EXPECT_NEAR(ball().y, s.p(-3.0, -0.26).y, 0.05);
}

INSTANTIATE_TEST_SUITE_P(BothSides, RefereeWorld, testing::Values(Side{false}, Side{true}),
                         side_name);

#endif

}  // namespace
}  // namespace mslsim::referee::test
