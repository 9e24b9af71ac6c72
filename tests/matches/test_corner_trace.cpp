// The corner episode's trace (matches/corners/corner_trace.h) on scripted ticks worked by hand, and
// on a real traced batch: a trace never changes the play.
#include <gtest/gtest.h>

#include <cmath>

#include "matches/corners/corner_batch.h"
#include "matches/corners/corner_trace.h"
#include "tests/matches/corner_test_requests.h"

namespace mslsim {
namespace {

engine::Event touch(Team team, int id, engine::TouchHow how, double x, double y) {
  engine::Event e;
  e.kind = engine::EventKind::Touch;
  e.team = team;
  e.id = id;
  e.how = how;
  e.x = x;
  e.y = y;
  return e;
}

CornerTracer::Statuses statuses(agents::ActionKind receiver_action) {
  CornerTracer::Statuses s{};
  s[3].role = agents::Role::AttackerMain;    // the taker, 4
  s[2].role = agents::Role::AttackerAssist;  // the receiver, 3
  s[2].action = receiver_action;
  return s;
}

// The taker kicks, the pass is pushed by the receiver from (1, 9) with (2, 4) m/s out: its path
// crosses the goal line y = 11 (msl2024: length 22) at x = 1 + 2 * (2 / 4) = 2, outside the posts
// (goal width 2.4). Then the keeper touches.
TEST(CornerTrace, AScriptedPush) {
  const FieldGeometry field = *field_preset("msl2024");
  CornerTracer tr(field);
  engine::WorldState w;
  tr.see_tick(0.5,
              std::vector<engine::Event>{touch(Team::Home, 4, engine::TouchHow::Kick, 6.8, 10.8)},
              w, statuses(agents::ActionKind::PreOrient));
  w.ball.vx = -6.0;
  w.ball.vy = -1.0;
  tr.see_tick(0.505, {}, w, statuses(agents::ActionKind::PreOrient));
  engine::Event impact;
  impact.kind = engine::EventKind::Impact;
  impact.team = Team::Home;
  impact.id = 3;
  impact.x = 1.0;
  impact.y = 9.0;
  impact.v_before = {-6.0, -1.0};
  impact.v_after = {2.0, 4.0};
  impact.v_surface = {0.3, 0.4};
  impact.face = 5;
  tr.see_tick(
      1.4,
      std::vector<engine::Event>{impact, touch(Team::Home, 3, engine::TouchHow::Push, 1.0, 9.0)}, w,
      statuses(agents::ActionKind::PushStatic));
  tr.see_tick(1.9,
              std::vector<engine::Event>{touch(Team::Away, 1, engine::TouchHow::Bounce, 1.8, 10.6)},
              w, statuses(agents::ActionKind::PushStatic));
  const CornerTrace& t = tr.trace();
  EXPECT_EQ(t.receiver, 3);
  ASSERT_TRUE(t.kick);
  EXPECT_EQ(t.kick->id, 4);
  EXPECT_NEAR(*t.pass_speed, std::sqrt(37.0), 1e-12);
  ASSERT_TRUE(t.first_after_kick);
  EXPECT_EQ(t.first_after_kick->id, 3);
  EXPECT_TRUE(t.receiver_reached);
  ASSERT_TRUE(t.push);
  EXPECT_EQ(t.push->action, "push_static");
  EXPECT_EQ(t.push->face, 5);
  EXPECT_NEAR(t.push->v_in, std::sqrt(37.0), 1e-12);
  EXPECT_NEAR(t.push->v_out, std::sqrt(20.0), 1e-12);
  EXPECT_NEAR(t.push->pusher_speed, 0.5, 1e-12);
  EXPECT_NEAR(*t.push->goal_line_x, 2.0, 1e-12);
  EXPECT_FALSE(t.push->on_target);
  ASSERT_TRUE(t.last);
  EXPECT_EQ(t.last->team, Team::Away);
}

// A defender first: the receiver's later touch does not count as reaching the pass; a ball
// leaving away from the goal has no goal-line crossing.
TEST(CornerTrace, TheDefenceFirst) {
  const FieldGeometry field = *field_preset("msl2024");
  CornerTracer tr(field);
  const engine::WorldState w;
  tr.see_tick(0.5,
              std::vector<engine::Event>{touch(Team::Home, 4, engine::TouchHow::Kick, 6.8, 10.8)},
              w, statuses(agents::ActionKind::Receive));
  tr.see_tick(0.9,
              std::vector<engine::Event>{touch(Team::Away, 2, engine::TouchHow::Bounce, 4.0, 9.5)},
              w, statuses(agents::ActionKind::Receive));
  engine::Event impact;
  impact.kind = engine::EventKind::Impact;
  impact.team = Team::Home;
  impact.id = 3;
  impact.v_after = {1.0, -2.0};
  tr.see_tick(
      1.2,
      std::vector<engine::Event>{impact, touch(Team::Home, 3, engine::TouchHow::Bounce, 2.0, 8.0)},
      w, statuses(agents::ActionKind::Receive));
  const CornerTrace& t = tr.trace();
  EXPECT_FALSE(t.receiver_reached);
  EXPECT_EQ(t.first_after_kick->team, Team::Away);
  ASSERT_TRUE(t.push);
  EXPECT_FALSE(t.push->goal_line_x);
  EXPECT_EQ(t.push->action, "receive");
}

// Tracing observes only: the traced batch's outcomes equal the untraced one's, and every played
// episode has a kick.
TEST(CornerTrace, ATraceChangesNothing) {
  CornerRequest r = testing::small_corner_request(4);
  const nlohmann::json plain = run_corners(r);
  r.trace = true;
  const nlohmann::json traced = run_corners(r);
  ASSERT_EQ(plain["episode_results"].size(), traced["episode_results"].size());
  for (std::size_t i = 0; i < plain["episode_results"].size(); ++i) {
    nlohmann::json t = traced["episode_results"][i];
    ASSERT_TRUE(t.contains("trace"));
    EXPECT_TRUE(t["trace"].contains("kick"));
    t.erase("trace");
    EXPECT_EQ(t, plain["episode_results"][i]);
  }
}

}  // namespace
}  // namespace mslsim
