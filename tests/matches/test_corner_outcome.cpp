// The corner judge (matches/corners/corner_outcome.h) on hand-made ticks: each rule of how a corner
// ends, before and after START, and which event wins when one tick has several.
#include <gtest/gtest.h>

#include <vector>

#include "matches/corners/corner_outcome.h"

namespace mslsim {
namespace {

using referee::RefereeEvent;
using referee::RefereeEventKind;

constexpr int kKeeper = 1;
constexpr double kDuration = 10.0;

RefereeEvent start_at(double t) {
  RefereeEvent e;
  e.kind = RefereeEventKind::Refbox;
  e.t = t;
  e.command.kind = RefboxCommandKind::Start;
  return e;
}

RefereeEvent goal(double t, Team team, bool valid) {
  RefereeEvent e;
  e.kind = RefereeEventKind::Goal;
  e.t = t;
  e.team = team;
  e.valid = valid;
  return e;
}

RefereeEvent of_kind(RefereeEventKind kind, double t) {
  RefereeEvent e;
  e.kind = kind;
  e.t = t;
  return e;
}

RefereeEvent foul_by(Team team, double t) {
  RefereeEvent e = of_kind(RefereeEventKind::Foul, t);
  e.robot = referee::RobotRef{team, 3};
  return e;
}

engine::Event touch(Team team, int id, engine::TouchHow how) {
  engine::Event e;
  e.kind = engine::EventKind::Touch;
  e.team = team;
  e.id = id;
  e.how = how;
  return e;
}

// A judge that has seen START at t = 2.
CornerJudge started() {
  CornerJudge j(kKeeper, kDuration);
  const std::vector<RefereeEvent> events{start_at(2.0)};
  j.see_tick(2.0, events, {});
  return j;
}

TEST(CornerJudge, NothingIsJudgedBeforeStart) {
  CornerJudge j(kKeeper, kDuration);
  const std::vector<RefereeEvent> events{goal(1.0, Team::Home, true),
                                         of_kind(RefereeEventKind::Out, 1.0)};
  const std::vector<engine::Event> touches{touch(Team::Away, kKeeper, engine::TouchHow::Capture)};
  j.see_tick(1.0, events, touches);
  j.see_tick(100.0, {}, {});
  EXPECT_FALSE(j.start());
  EXPECT_FALSE(j.outcome());
}

TEST(CornerJudge, WatchingForStartJudgesNothing) {
  CornerJudge j(kKeeper, kDuration);
  const std::vector<RefereeEvent> events{start_at(3.0), goal(3.0, Team::Home, true)};
  j.watch_start(events);
  ASSERT_TRUE(j.start());
  EXPECT_DOUBLE_EQ(*j.start(), 3.0);
  EXPECT_FALSE(j.outcome());
  // A later START (another restart) does not move the first.
  const std::vector<RefereeEvent> later{start_at(9.0)};
  j.watch_start(later);
  EXPECT_DOUBLE_EQ(*j.start(), 3.0);
}

TEST(CornerJudge, AValidHomeGoalIsAGoalTimedFromStart) {
  CornerJudge j = started();
  const std::vector<RefereeEvent> events{goal(5.25, Team::Home, true)};
  j.see_tick(5.25, events, {});
  ASSERT_TRUE(j.outcome());
  EXPECT_EQ(*j.outcome(), CornerOutcome::Goal);
  EXPECT_DOUBLE_EQ(j.time_to_goal(), 3.25);
}

TEST(CornerJudge, AStartAndAGoalInOneTickCount) {
  CornerJudge j(kKeeper, kDuration);
  const std::vector<RefereeEvent> events{start_at(2.0), goal(2.0, Team::Home, true)};
  j.see_tick(2.0, events, {});
  ASSERT_TRUE(j.outcome());
  EXPECT_EQ(*j.outcome(), CornerOutcome::Goal);
  EXPECT_DOUBLE_EQ(j.time_to_goal(), 0.0);
}

TEST(CornerJudge, AnInvalidOrOwnGoalOrTheBallOutIsOut) {
  for (const RefereeEvent& e : {goal(4.0, Team::Home, false), goal(4.0, Team::Away, true),
                                of_kind(RefereeEventKind::Out, 4.0)}) {
    CornerJudge j = started();
    const std::vector<RefereeEvent> events{e};
    j.see_tick(4.0, events, {});
    ASSERT_TRUE(j.outcome());
    EXPECT_EQ(*j.outcome(), CornerOutcome::Out);
    EXPECT_DOUBLE_EQ(j.time_to_goal(), 0.0);
  }
}

TEST(CornerJudge, TheDefencesFoulBlocksTheAttackersFoulLosesTheBall) {
  CornerJudge a = started(), h = started();
  const std::vector<RefereeEvent> away{foul_by(Team::Away, 4.0)}, home{foul_by(Team::Home, 4.0)};
  a.see_tick(4.0, away, {});
  h.see_tick(4.0, home, {});
  EXPECT_EQ(*a.outcome(), CornerOutcome::Blocked);
  EXPECT_EQ(*h.outcome(), CornerOutcome::Intercepted);
}

TEST(CornerJudge, AnAwayTouchIsASaveAnInterceptionOrABlock) {
  const std::pair<engine::Event, CornerOutcome> cases[] = {
      {touch(Team::Away, kKeeper, engine::TouchHow::Bounce), CornerOutcome::Saved},
      {touch(Team::Away, kKeeper, engine::TouchHow::Capture), CornerOutcome::Saved},
      {touch(Team::Away, 3, engine::TouchHow::Capture), CornerOutcome::Intercepted},
      {touch(Team::Away, 3, engine::TouchHow::Bounce), CornerOutcome::Blocked},
      {touch(Team::Away, 4, engine::TouchHow::Kick), CornerOutcome::Blocked},
  };
  for (const auto& [t, expected] : cases) {
    CornerJudge j = started();
    const std::vector<engine::Event> touches{t};
    j.see_tick(4.0, {}, touches);
    ASSERT_TRUE(j.outcome());
    EXPECT_EQ(*j.outcome(), expected) << t.id;
  }
  // The attack's own touches end nothing.
  CornerJudge j = started();
  const std::vector<engine::Event> home{touch(Team::Home, 4, engine::TouchHow::Capture)};
  j.see_tick(4.0, {}, home);
  EXPECT_FALSE(j.outcome());
}

TEST(CornerJudge, TheRefereesEventsComeBeforeTheTouchesOfTheSameTick) {
  CornerJudge j = started();
  const std::vector<RefereeEvent> events{goal(4.0, Team::Home, true)};
  const std::vector<engine::Event> touches{touch(Team::Away, kKeeper, engine::TouchHow::Bounce)};
  j.see_tick(4.0, events, touches);
  EXPECT_EQ(*j.outcome(), CornerOutcome::Goal);
}

TEST(CornerJudge, TheFirstOutcomeStays) {
  CornerJudge j = started();
  const std::vector<RefereeEvent> out{of_kind(RefereeEventKind::Out, 4.0)},
      later{goal(5.0, Team::Home, true)};
  j.see_tick(4.0, out, {});
  j.see_tick(5.0, later, {});
  EXPECT_EQ(*j.outcome(), CornerOutcome::Out);
  EXPECT_DOUBLE_EQ(j.time_to_goal(), 0.0);
}

TEST(CornerJudge, TimeoutAtTheDurationAfterStart) {
  CornerJudge j = started();
  j.see_tick(2.0 + kDuration - 0.001, {}, {});
  EXPECT_FALSE(j.outcome());
  j.see_tick(2.0 + kDuration, {}, {});
  ASSERT_TRUE(j.outcome());
  EXPECT_EQ(*j.outcome(), CornerOutcome::Timeout);
}

TEST(CornerOutcome, NamesAreTheResultSchemas) {
  const char* names[kCornerOutcomeCount] = {"goal", "saved",   "blocked", "intercepted",
                                            "out",  "timeout", "failed"};
  for (int o = 0; o < kCornerOutcomeCount; ++o)
    EXPECT_EQ(to_string(static_cast<CornerOutcome>(o)), names[o]);
}

}  // namespace
}  // namespace mslsim
