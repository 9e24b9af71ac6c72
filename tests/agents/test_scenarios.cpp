// Scenario tests with the engine and the referee (the tick of docs/design.md §1, written out here
// so the agents can be tested before and apart from the matches runners): fixed situations, each
// asserting an outcome and that the rules were kept.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <set>
#include <string>

#include "agents/agents.h"
#include "engine/engine.h"
#include "matches/config/agent_params.h"
#include "matches/config/engine_params.h"
#include "matches/config/referee_params.h"
#include "referee/referee.h"
#include "referee/rules.h"

using namespace mslsim;

namespace {

// engine.observe -> agents -> drive commands -> engine.step -> referee -> agents.
class Pitch {
 public:
  Pitch(const Config& home, const Config& away, std::uint64_t seed)
      : config_(Config::defaults()),
        engine_params_(engine_params(config_)),
        world_(engine_params_, seed, 0),
        referee_(referee_params(config_), engine_params_),
        home_(Team::Home, agent_params(home), engine_params_.field, seed * 2 + 1),
        away_(Team::Away, agent_params(away), engine_params_.field, seed * 2 + 2) {}

  engine::World& world() { return world_; }
  const referee::Referee& referee() const { return referee_; }
  agents::TeamAgent& team(Team t) { return t == Team::Home ? home_ : away_; }
  double time() const { return world_.time(); }
  std::span<const referee::RefereeEvent> events() const { return events_; }
  std::array<DriveCommand, kRobotsPerTeam> last_home{};
  std::set<int> frozen_away;

  void begin_set_piece(RefboxCommandKind kind, std::optional<Team> team, Vec2 ball) {
    deliver(referee_.begin_set_piece(world_, kind, team, ball));
  }
  void tick() {
    for (Team t : {Team::Home, Team::Away})
      for (int id = 1; id <= kRobotsPerTeam; ++id)
        if (world_.robot(t, id).active)
          if (auto obs = world_.observe(t, id)) team(t).on_observation(*obs);
    const double now = world_.time();
    const auto h = home_.tick(now);
    last_home = h;
    const auto a = away_.tick(now);
    for (int id = 1; id <= kRobotsPerTeam; ++id) {
      world_.command(Team::Home, id, h[static_cast<std::size_t>(id - 1)]);
      // A frozen away robot stands where it was put (a blocker, not a player).
      world_.command(Team::Away, id,
                     frozen_away.count(id) ? DriveCommand{} : a[static_cast<std::size_t>(id - 1)]);
    }
    world_.step();
    deliver(referee_.update(world_));
  }

 private:
  void deliver(std::span<const referee::RefereeEvent> events) {
    events_.assign(events.begin(), events.end());
    for (const auto& e : events_) {
      if (e.kind != referee::RefereeEventKind::Refbox) continue;
      home_.on_refbox(e.command);
      away_.on_refbox(e.command);
    }
  }

  Config config_;
  engine::EngineParams engine_params_;
  engine::World world_;
  referee::Referee referee_;
  agents::TeamAgent home_, away_;
  std::vector<referee::RefereeEvent> events_;
};

constexpr double kHalfPi = 0.5 * std::numbers::pi;

struct Outcome {
  int home_goals = 0;
  int away_goals = 0;
  int fouls = 0;
  std::set<std::string> pusher_actions;  // actions robot 5 of the home team used
  std::string pusher_action_at_impact;   // its action when the ball first hit its housing
  bool pusher_had_ball = false;
};

// The thesis' corner (Fig. 3.1): home robot 4 takes the corner at the away goal's +x corner,
// robot 5 waits before the goal; nobody else on the field (an open goal).
Outcome corner_on_open_goal(const Config& home, agents::CornerStrategy strategy, std::uint64_t seed,
                            double duration) {
  Pitch loop(home, Config::defaults(), seed);
  const FieldGeometry& f = loop.world().field();
  const double hl = f.half_length(), hw = f.half_width();
  for (int id = 1; id <= kRobotsPerTeam; ++id) loop.world().set_robot_active(Team::Away, id, false);
  for (int id = 1; id <= 3; ++id) loop.world().set_robot_active(Team::Home, id, false);
  loop.world().place_robot(Team::Home, 4, {hw - 1.5, hl - 2.0, kHalfPi});
  loop.world().place_robot(Team::Home, 5, {1.0, hl - 3.0, kHalfPi});
  loop.team(Team::Home).set_corner_strategy(strategy);
  const Vec2 ball =
      referee::corner_spot(f, loop.referee().params().corner_ball_inset, Team::Away, {hw, hl});
  loop.begin_set_piece(RefboxCommandKind::Corner, Team::Home, ball);
  Outcome out;
  while (loop.time() < duration) {
    loop.tick();
    out.pusher_actions.insert(
        std::string(agents::to_string(loop.team(Team::Home).status(5).action)));
    out.pusher_had_ball |= loop.world().robot(Team::Home, 5).has_ball;
    for (const auto& e : loop.world().events())
      if (e.kind == engine::EventKind::Impact && e.team == Team::Home && e.id == 5 &&
          out.pusher_action_at_impact.empty())
        out.pusher_action_at_impact =
            std::string(agents::to_string(loop.team(Team::Home).status(5).action));
    for (const auto& e : loop.events()) out.fouls += e.kind == referee::RefereeEventKind::Foul;
    if (std::getenv("TRACE")) {
      static int k = 0;
      for (const auto& e : loop.events())
        printf("t=%.3f event %s %s\n", loop.time(), std::string(referee::to_string(e.kind)).c_str(),
               e.kind == referee::RefereeEventKind::Refbox
                   ? std::string(to_string(e.command.kind)).c_str()
               : e.kind == referee::RefereeEventKind::Foul
                   ? std::string(referee::to_string(e.rule)).c_str()
                   : "");
      if (++k % 25 == 0) {
        const auto& b = loop.world().state().ball;
        const auto& r4 = loop.world().robot(Team::Home, 4);
        const auto& r5 = loop.world().robot(Team::Home, 5);
        printf(
            "t=%.2f mode=%s ball=(%.2f,%.2f v %.2f,%.2f) r4=(%.2f,%.2f,%.2f %s %s) "
            "r5=(%.2f,%.2f,%.2f %s %s)\n",
            loop.time(), std::string(referee::to_string(loop.referee().play_mode())).c_str(), b.x,
            b.y, b.vx, b.vy, r4.x, r4.y, r4.theta,
            std::string(agents::to_string(loop.team(Team::Home).status(4).action)).c_str(),
            r4.has_ball ? "B" : "", r5.x, r5.y, r5.theta,
            std::string(agents::to_string(loop.team(Team::Home).status(5).action)).c_str(),
            r5.has_ball ? "B" : "");
        const auto& c4 = loop.last_home[3];
        printf("   cmd4 vx %.2f vy %.2f w %.2f kick %d\n", c4.vx, c4.vy, c4.omega, c4.kick);
      }
    }
    if (loop.referee().score().home > 0) break;
  }
  out.home_goals = loop.referee().score().home;
  out.away_goals = loop.referee().score().away;
  return out;
}

int goals_over_seeds(const Config& home, agents::CornerStrategy strategy,
                     const char* required_action, int seeds, bool need_capture = false) {
  int goals = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const Outcome o = corner_on_open_goal(home, strategy, static_cast<std::uint64_t>(seed), 15.0);
    EXPECT_EQ(o.fouls, 0) << "seed " << seed;
    EXPECT_EQ(o.away_goals, 0) << "seed " << seed;
    EXPECT_TRUE(o.pusher_actions.count(required_action))
        << "seed " << seed << ": no " << required_action;
    if (need_capture) {
      EXPECT_TRUE(o.pusher_had_ball) << "seed " << seed;
    }
    goals += o.home_goals > 0;
  }
  return goals;
}

}  // namespace

// The pusher waits pre-oriented in the push pose (3.28) for the planned POI (§3.2) and the pass
// comes to it: the action when the ball hits its housing is the static push, and it scores. The
// pass is predicted from the taker's heading (preset heading_prediction), as when this was
// written; with the plan's prediction (thesis2013, the default team) seed 2's pass
// ends in the pusher's handler: 2 goals of 3.
TEST(Scenario, PreOrientedStaticPushScoresOnAnOpenGoal) {
  Config home = Config::defaults();
  home.set("agents.push.poi_min_dist=1.2");  // D_s of the thesis §5.1
  home.set("agents.push.poi_max_dist=1.2");
  home.set("agents.push.pass_prediction=kick_heading");
  int goals = 0;
  for (int seed = 1; seed <= 3; ++seed) {
    const Outcome o = corner_on_open_goal(home, agents::CornerStrategy::Push,
                                          static_cast<std::uint64_t>(seed), 15.0);
    EXPECT_EQ(o.fouls, 0) << "seed " << seed;
    EXPECT_EQ(o.away_goals, 0) << "seed " << seed;
    EXPECT_EQ(o.pusher_action_at_impact, "push_static") << "seed " << seed;
    EXPECT_FALSE(o.pusher_had_ball) << "seed " << seed;  // a push, not a capture
    goals += o.home_goals > 0;
  }
  EXPECT_EQ(goals, 3);
}

// A pusher pre-oriented in its pose pushes standing; the dynamic push (the robot moving into the
// ball at impact, §3.2) is the time-and-velocity planner's (§6.2), which meets the ball at speed.
// From its pose, in the 0.7 s of an 8 m/s corner pass, a robot can drive only a small vr: here
// the push wants 5.5 m/s out, a little more than the standing rebound gives (the default 4 m/s
// would need more than 1 m/s against the ball, and the push is then static).
TEST(Scenario, DynamicPushScoresOnAnOpenGoal) {
  Config home = Config::defaults();
  home.set("agents.push.poi_min_dist=1.2");  // D_s of the thesis §5.1
  home.set("agents.push.poi_max_dist=1.2");
  home.set("agents.motion.planner=time_velocity");
  home.set("agents.push.dynamic_push_speed=5.5");
  EXPECT_GE(goals_over_seeds(home, agents::CornerStrategy::Push, "push_dynamic", 3), 2);
}

// The handle corner on an open goal: the taker passes, robot 5 receives with its handler, turns
// and shoots; the passer keeps out of the shot's way. 18 of the first 20 seeds scored when this was
// written (two bounced off the handler).
TEST(Scenario, ReceiveTurnAndShootScoresOnAnOpenGoal) {
  EXPECT_GE(
      goals_over_seeds(Config::defaults(), agents::CornerStrategy::Handle, "receive", 10, true), 9);
}

TEST(Scenario, KeeperSavesASlowStraightShot) {
  int saves = 0;
  for (int seed = 1; seed <= 3; ++seed) {
    Pitch loop(Config::defaults(), Config::defaults(), static_cast<std::uint64_t>(seed));
    const FieldGeometry& f = loop.world().field();
    const double hl = f.half_length();
    for (int id = 1; id <= kRobotsPerTeam; ++id)
      loop.world().set_robot_active(Team::Away, id, false);
    for (int id = 2; id <= kRobotsPerTeam; ++id)
      loop.world().set_robot_active(Team::Home, id, false);
    loop.world().place_robot(Team::Home, 1, {0.0, -hl + 0.5, kHalfPi});
    const Vec2 spot{0.5, -hl + 5.0};
    loop.begin_set_piece(RefboxCommandKind::DropBall, std::nullopt, spot);
    while (loop.time() < 20.0 && loop.referee().play_mode() != referee::PlayMode::Play) loop.tick();
    ASSERT_EQ(loop.referee().play_mode(), referee::PlayMode::Play);
    // A slow straight shot at the goal, a little off the centre.
    loop.world().place_ball(spot.x, spot.y, 0.0, -0.1, -3.0);
    const double t_end = loop.time() + 4.0;
    while (loop.time() < t_end) loop.tick();
    EXPECT_EQ(loop.referee().score().away, 0) << "seed " << seed;
    saves += loop.referee().score().away == 0;
  }
  EXPECT_EQ(saves, 3);
}

// The rule distance counts from the placed ball; until it is in play the taker may move it by up
// to the in-play half metre (a capture, a turn with the ball), which no robot can mirror at once.
TEST(Scenario, PassiveCornerKeepsThreeMetresUntilTheBallIsInPlay) {
  for (int seed = 1; seed <= 2; ++seed) {
    Pitch loop(Config::defaults(), Config::defaults(), static_cast<std::uint64_t>(seed));
    const FieldGeometry& f = loop.world().field();
    const double hl = f.half_length(), hw = f.half_width();
    // Home defends a corner at its own goal (-y); several home robots start inside 3 m.
    loop.world().place_robot(Team::Home, 1, {0.0, -hl + 0.5, kHalfPi});
    loop.world().place_robot(Team::Home, 2, {hw - 1.0, -hl + 1.5, kHalfPi});
    loop.world().place_robot(Team::Home, 3, {hw - 2.5, -hl + 1.0, kHalfPi});
    loop.world().place_robot(Team::Home, 4, {1.0, -hl + 3.0, kHalfPi});
    loop.world().place_robot(Team::Home, 5, {-2.0, -hl + 4.0, kHalfPi});
    loop.world().place_robot(Team::Away, 1, {0.0, hl - 0.5, -kHalfPi});
    loop.world().place_robot(Team::Away, 2, {hw - 1.5, -hl + 2.5, -kHalfPi});
    loop.world().place_robot(Team::Away, 3, {1.0, -hl + 4.0, -kHalfPi});
    loop.world().place_robot(Team::Away, 4, {-1.0, -hl + 5.0, -kHalfPi});
    loop.world().place_robot(Team::Away, 5, {0.0, 0.0, -kHalfPi});
    const Vec2 ball =
        referee::corner_spot(f, loop.referee().params().corner_ball_inset, Team::Home, {hw, -hl});
    loop.begin_set_piece(RefboxCommandKind::Corner, Team::Away, ball);
    bool started = false, in_play = false;
    double closest = 1e9, closest_to_ball = 1e9;
    int too_close_events = 0;
    while (loop.time() < 30.0 && !in_play) {
      loop.tick();
      for (const auto& e : loop.events()) {
        if (e.kind == referee::RefereeEventKind::Refbox &&
            e.command.kind == RefboxCommandKind::Start)
          started = true;
        if (e.kind == referee::RefereeEventKind::TooClose && e.team == Team::Home)
          ++too_close_events;
        if (e.kind == referee::RefereeEventKind::SetPieceTaken) in_play = true;
      }
      if (!started) continue;
      const auto& b = loop.world().state().ball;
      if (std::hypot(b.x - ball.x, b.y - ball.y) >= 0.5) in_play = true;
      if (in_play) break;
      for (int id = 1; id <= kRobotsPerTeam; ++id) {
        const auto& r = loop.world().robot(Team::Home, id);
        closest = std::min(closest, std::hypot(r.x - ball.x, r.y - ball.y));
        closest_to_ball = std::min(closest_to_ball, std::hypot(r.x - b.x, r.y - b.y));
      }
    }
    EXPECT_TRUE(started) << "seed " << seed;
    EXPECT_EQ(too_close_events, 0) << "seed " << seed;
    EXPECT_GE(closest, 3.0) << "seed " << seed;
    EXPECT_GE(closest_to_ball, 3.0 - 0.5) << "seed " << seed;
  }
}

// agents.rates.strategy_hz below the match tick: decisions (role and action events) come only
// on strategy ticks, every 1 / strategy_hz; between them the motion layer still drives the held
// goal from the robot's own pose brought to now, so the commands of a robot on its way change
// from tick to tick (a held command would repeat exactly).
TEST(Scenario, BetweenStrategyTicksOnlyTheMotionLayerRuns) {
  Config home = Config::defaults();
  home.set_value("agents.rates.strategy_hz", 100.0, "test");
  Pitch loop(home, Config::defaults(), 3);
  const FieldGeometry& f = loop.world().field();
  const double hl = f.half_length(), hw = f.half_width();
  const double dt = loop.world().params().dt;
  ASSERT_NEAR(dt, 0.005, 1e-12);  // two match ticks per strategy tick at 100 Hz
  for (int id = 1; id <= kRobotsPerTeam; ++id) {
    loop.world().place_robot(Team::Home, id, {-4.0 + 2.0 * id, -3.0, kHalfPi});
    loop.world().place_robot(Team::Away, id, {-4.0 + 2.0 * id, 3.0, -kHalfPi});
  }
  const Vec2 ball =
      referee::corner_spot(f, loop.referee().params().corner_ball_inset, Team::Away, {hw, hl});
  loop.begin_set_piece(RefboxCommandKind::Corner, Team::Home, ball);
  int strategy_ticks_with_events = 0, motion_ticks = 0, motion_ticks_changed = 0;
  std::array<DriveCommand, kRobotsPerTeam> before{};
  for (int k = 0; k < 400; ++k) {
    const bool strategy_tick = k % 2 == 0;
    loop.tick();
    const auto& decisions = loop.team(Team::Home).decisions();
    if (strategy_tick) {
      strategy_ticks_with_events += decisions.empty() ? 0 : 1;
    } else {
      EXPECT_TRUE(decisions.empty()) << "tick " << k;
      ++motion_ticks;
      bool changed = false;
      for (int i = 0; i < kRobotsPerTeam; ++i)
        changed = changed || loop.last_home[i].vx != before[i].vx ||
                  loop.last_home[i].vy != before[i].vy ||
                  loop.last_home[i].omega != before[i].omega;
      motion_ticks_changed += changed ? 1 : 0;
    }
    before = loop.last_home;
  }
  EXPECT_GT(strategy_ticks_with_events, 0);
  // The robots walk to their set-play places for most of these two seconds.
  EXPECT_GT(motion_ticks_changed, motion_ticks / 2);
}

namespace {

// Play a lone home robot `id` (everyone else off the field) with the ball at rest at its mouth
// for `seconds` of play: the fouls the referee called, how far the ball got, and whether the
// robot still holds it at the end.
struct HoldOutcome {
  std::vector<referee::FoulRule> fouls;
  double ball_travel = 0.0;  // m the ball got from where the robot was given it
  bool holds_at_end = false;
};
HoldOutcome play_holder(int id, Vec2 at, double heading, std::uint64_t seed, double seconds) {
  Pitch loop(Config::defaults(), Config::defaults(), seed);
  for (int k = 1; k <= kRobotsPerTeam; ++k) {
    loop.world().set_robot_active(Team::Away, k, false);
    if (k != id) loop.world().set_robot_active(Team::Home, k, false);
  }
  loop.world().place_robot(Team::Home, id, {at.x, at.y, heading});
  // Into play by a dropped ball elsewhere, then the ball at the robot's mouth.
  loop.begin_set_piece(RefboxCommandKind::DropBall, std::nullopt, {at.x + 3.0, at.y + 3.0});
  while (loop.time() < 20.0 && loop.referee().play_mode() != referee::PlayMode::Play) loop.tick();
  EXPECT_EQ(loop.referee().play_mode(), referee::PlayMode::Play);
  const double mouth =
      Config::defaults().number("agents.robot.front_offset") + loop.world().params().ball.radius;
  const Vec2 ball{at.x + std::cos(heading) * mouth, at.y + std::sin(heading) * mouth};
  // Back where it started (it may have moved for the dropped ball), at rest, the ball at its mouth.
  loop.world().place_robot(Team::Home, id, {at.x, at.y, heading});
  loop.world().place_ball(ball.x, ball.y, 0.0, 0.0, 0.0);
  HoldOutcome out;
  const double t_end = loop.time() + seconds;
  while (loop.time() < t_end && loop.referee().play_mode() == referee::PlayMode::Play) {
    loop.tick();
    for (const auto& e : loop.events())
      if (e.kind == referee::RefereeEventKind::Foul) out.fouls.push_back(e.rule);
    const auto& b = loop.world().state().ball;
    out.ball_travel = std::max(out.ball_travel, std::hypot(b.x - ball.x, b.y - ball.y));
  }
  out.holds_at_end = loop.world().robot(Team::Home, id).has_ball;
  return out;
}

}  // namespace

// A keeper that has caught the ball passes or clears it: holding it at standstill for more than
// 1 s is a foul (MSL rules, ball handling; docs/design.md §3b). A team-mate upfield is not needed:
// with nobody free it clears at the far goal.
TEST(Scenario, AKeeperWithTheBallGetsRidOfItWithinASecond) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const double hl = engine_params(Config::defaults()).field.half_length();
    const HoldOutcome o = play_holder(1, {0.3, -hl + 0.5}, kHalfPi, seed, 3.0);
    EXPECT_TRUE(o.fouls.empty()) << "seed " << seed << ": "
                                 << (o.fouls.empty() ? "" : referee::to_string(o.fouls[0]));
    EXPECT_GT(o.ball_travel, 3.0) << "seed " << seed;
    EXPECT_FALSE(o.holds_at_end) << "seed " << seed;
  }
}

// A lone attacker with the ball in its own half: nothing to pass to, no shot from there; it
// carries the ball towards the goal, but never beyond the rule's 3 m from where it caught it,
// and does not stand holding it (docs/design.md §3b), then shoots.
TEST(Scenario, ALoneAttackerDribblesWithinTheRuleAndThenShoots) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const HoldOutcome o = play_holder(4, {1.0, -3.0}, 0.0, seed, 8.0);
    EXPECT_TRUE(o.fouls.empty()) << "seed " << seed << ": "
                                 << (o.fouls.empty() ? "" : referee::to_string(o.fouls[0]));
    EXPECT_FALSE(o.holds_at_end) << "seed " << seed;
    EXPECT_GT(o.ball_travel, 3.0) << "seed "
                                  << seed;  // it let the ball go (a shot), not carried it
  }
}

namespace {

// A lone home attacker holding the ball 4 m before the away goal at `heading` (rad), in play:
// when its kick (a touch "kick") first sent the ball off (s; -1: none within 5 s).
double lone_turn_and_shoot(const char* deliberation, std::uint64_t seed, double heading) {
  Config home = Config::defaults();
  home.set_value("agents.rates.deliberation", deliberation, "test");
  Pitch loop(home, Config::defaults(), seed);
  for (int k = 1; k <= kRobotsPerTeam; ++k) {
    loop.world().set_robot_active(Team::Away, k, false);
    loop.world().set_robot_active(Team::Home, k, k == 4);
  }
  const double hl = loop.world().field().half_length();
  const Vec2 at{1.5, hl - 4.0};
  loop.world().place_robot(Team::Home, 4, {at.x, at.y, heading});
  loop.begin_set_piece(RefboxCommandKind::DropBall, std::nullopt, {at.x - 4.0, at.y - 4.0});
  while (loop.time() < 20.0 && loop.referee().play_mode() != referee::PlayMode::Play) loop.tick();
  EXPECT_EQ(loop.referee().play_mode(), referee::PlayMode::Play);
  const double mouth =
      Config::defaults().number("agents.robot.front_offset") + loop.world().params().ball.radius;
  loop.world().place_robot(Team::Home, 4, {at.x, at.y, heading});
  loop.world().place_ball(at.x + std::cos(heading) * mouth, at.y + std::sin(heading) * mouth, 0.0,
                          0.0, 0.0);
  double shot = -1.0;
  const double t_end = loop.time() + 5.0;
  while (loop.time() < t_end && shot < 0.0) {
    loop.tick();
    for (const auto& e : loop.world().events())
      if (e.kind == engine::EventKind::Touch && e.how == engine::TouchHow::Kick &&
          e.team == Team::Home)
        shot = loop.time();
  }
  return shot;
}

}  // namespace

// Deciding on events (docs/design.md §1), a shot held between deliberations is the reactive
// layer's to fire: the turning robot kicks at the tick its heading comes within the aim
// tolerance, as every tick's stack does, not at the next vision frame's deliberation, when the
// heading has often turned past it (a later, different shot). Same seeds, same noise: the two
// modes' shots leave within a tick of each other.
TEST(Scenario, OnEventsAHeldShotLeavesWhenEveryTicksDoes) {
  const double tick = engine_params(Config::defaults()).dt;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    // Its back to the goal, give or take: a long turn with the ball.
    const double heading = -kHalfPi + 0.1 * static_cast<double>(seed % 8) - 0.35;
    const double every = lone_turn_and_shoot("every_tick", seed, heading);
    const double events = lone_turn_and_shoot("on_events", seed, heading);
    ASSERT_GT(every, 0.0) << "seed " << seed << ": no shot at every tick";
    ASSERT_GT(events, 0.0) << "seed " << seed << ": no shot on events";
    EXPECT_LE(std::abs(events - every), tick + 1e-9)
        << "seed " << seed << ": every tick " << every << " s, on events " << events << " s";
  }
}

// A lob pass over a blocker (not in the thesis; "pass flat or lob"): the flat lane to
// the only team-mate is blocked by an opponent 2.2 m ahead of the ball holder, the mate is
// 9 m away and free. The holder lobs, the ball flies over the blocker, and the mate takes it
// with its handler once the bounces are low, without a foul. The team does not dribble: the
// 2 m free in front of the holder would rank a dribble (0.3) far above the long lob.
TEST(Scenario, ALobPassFliesOverABlockerAndIsReceived) {
  int received = 0;
  Config home = Config::defaults();
  home.set_value("agents.skill_selector.weights.dribble", 0.0, "test");
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Pitch loop(home, Config::defaults(), seed);
    for (int k = 1; k <= kRobotsPerTeam; ++k) {
      loop.world().set_robot_active(Team::Away, k, k == 3);
      loop.world().set_robot_active(Team::Home, k, k == 4 || k == 5);
    }
    loop.frozen_away.insert(3);
    const Vec2 at{0.0, -4.0};
    loop.world().place_robot(Team::Home, 4, {at.x, at.y, kHalfPi});
    loop.world().place_robot(Team::Home, 5, {0.4, 5.0, -kHalfPi});
    loop.world().place_robot(Team::Away, 3, {0.0, -1.8, -kHalfPi});
    loop.begin_set_piece(RefboxCommandKind::DropBall, std::nullopt, {4.0, -6.0});
    while (loop.time() < 20.0 && loop.referee().play_mode() != referee::PlayMode::Play) loop.tick();
    ASSERT_EQ(loop.referee().play_mode(), referee::PlayMode::Play);
    const double mouth =
        Config::defaults().number("agents.robot.front_offset") + loop.world().params().ball.radius;
    loop.world().place_robot(Team::Home, 4, {at.x, at.y, kHalfPi});
    loop.world().place_robot(Team::Home, 5, {0.4, 5.0, -kHalfPi});
    loop.world().place_robot(Team::Away, 3, {0.0, -1.8, -kHalfPi});
    loop.world().place_ball(at.x, at.y + mouth, 0.0, 0.0, 0.0);
    std::set<std::string> passer_actions;
    bool mate_had_ball = false;
    double highest = 0.0;
    bool passed_over = false;
    int fouls = 0;
    const double t_end = loop.time() + 6.0;
    while (loop.time() < t_end && loop.referee().play_mode() == referee::PlayMode::Play &&
           !mate_had_ball) {
      loop.tick();
      passer_actions.insert(std::string(agents::to_string(loop.team(Team::Home).status(4).action)));
      mate_had_ball = loop.world().robot(Team::Home, 5).has_ball;
      highest = std::max(highest, loop.world().state().ball.z);
      for (const auto& e : loop.events()) fouls += e.kind == referee::RefereeEventKind::Foul;
      // Over the blocker, not off it (later a ball bounced off the mate may roll back into it).
      const bool beyond = loop.world().state().ball.y > -1.8 + 0.5;
      passed_over |= beyond;
      for (const auto& e : loop.world().events())
        EXPECT_FALSE(!passed_over && e.kind == engine::EventKind::Impact && e.team == Team::Away)
            << "seed " << seed << ": the blocker was hit at t = " << loop.time() << ", ball z "
            << loop.world().state().ball.z;
    }
    EXPECT_TRUE(passer_actions.count("lob_pass")) << "seed " << seed;
    EXPECT_GT(highest, 0.8) << "seed " << seed;  // over the blocker's 80 cm
    EXPECT_TRUE(passed_over) << "seed " << seed;
    EXPECT_EQ(fouls, 0) << "seed " << seed;
    received += mate_had_ball;
  }
  // It arrives at about 4.4 m/s, where the handler captures with a probability of about 2/3
  // (robot.capture_speed_certain 3 m/s, _max 7 m/s).
  EXPECT_GE(received, 3);
}
