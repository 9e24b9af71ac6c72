// Fast positioning (matches/corners/corner_fast_positioning.h): the robots are put where their
// agents want them, never onto one another, within the configured rounds, and START comes sooner
// than after the walk.
#include <gtest/gtest.h>

#include <cmath>

#include "matches/corners/corner_fast_positioning.h"
#include "matches/corners/corner_setup.h"
#include "matches/config/team_file.h"

namespace mslsim {
namespace {

struct Corner {
  explicit Corner(const Config& c, int episode)
      : loop(MatchSpec{c, 6, static_cast<std::uint64_t>(episode), load_team("thesis2013", c),
                       load_team("thesis2013", c)}),
        judge(c.integer("referee.goalkeeper_id"), c.number("corner.duration")) {
    set_up_corner(loop, corner_situation(c, 6, episode), agents::CornerStrategy::Auto,
                  c.integer("corner.defenders"));
  }
  MatchLoop loop;
  CornerJudge judge;
};

TEST(CornerFastPositioning, ReadsItsKeys) {
  Config c = Config::defaults();
  c.set("corner.fast_positioning_rounds=7");
  c.set("corner.fast_positioning_look=0.2");
  c.set("corner.fast_positioning_settled=0.05");
  c.set("corner.fast_positioning_gap=0.01");
  const FastPositioning p = fast_positioning(c);
  EXPECT_EQ(p.rounds, 7);
  EXPECT_DOUBLE_EQ(p.look, 0.2);
  EXPECT_DOUBLE_EQ(p.settled, 0.05);
  EXPECT_DOUBLE_EQ(p.gap, 0.01);
}

// Within its rounds (each one look long), no two housings overlap afterwards, and without START
// every robot with a role stands within `settled` of its target or is held off by another robot.
TEST(CornerFastPositioning, PlacesWithinItsRoundsAndNeverOntoARobot) {
  const Config c = Config::defaults();
  const FastPositioning p = fast_positioning(c);
  const double dt = c.number("sim.dt");
  for (int k = 0; k < 6; ++k) {
    Corner corner(c, k);
    const double t0 = corner.loop.time();
    const int rounds = fast_position(corner.loop, p, corner.judge);
    EXPECT_GE(rounds, 1);
    EXPECT_LE(rounds, p.rounds);
    EXPECT_LE(corner.loop.time() - t0, rounds * (p.look + dt) + 1e-9) << k;
    for (Team t : {Team::Home, Team::Away})
      for (int id = 1; id <= kRobotsPerTeam; ++id) {
        const auto& r = corner.loop.world().robot(t, id);
        if (!r.active) continue;
        EXPECT_GT(corner.loop.world().robot_clearance(t, id, {r.x, r.y, r.theta}), 0.0)
            << k << " " << id;
        const agents::RobotStatus st = corner.loop.team(t).status(id);
        if (corner.judge.start() || !st.role) continue;
        // No tick since the last round: its target is where it was put, unless a robot was there.
        const Pose target{st.target.x, st.target.y, st.target_heading};
        const bool placed = std::hypot(r.x - target.x, r.y - target.y) < 1e-6;
        EXPECT_TRUE(placed || corner.loop.world().robot_clearance(t, id, target) < p.gap)
            << k << " " << id;
      }
  }
}

// The point of it: START (all robots placed and still) comes well before it would after the walk.
TEST(CornerFastPositioning, StartComesSoonerThanAfterTheWalk) {
  const Config c = Config::defaults();
  const auto time_to_start = [&](int k, bool fast) {
    Corner corner(c, k);
    if (fast) fast_position(corner.loop, fast_positioning(c), corner.judge);
    while (!corner.judge.start() && corner.loop.time() < 30.0) {
      corner.loop.tick();
      corner.judge.watch_start(corner.loop.referee_events());
    }
    EXPECT_TRUE(corner.judge.start()) << k;
    return corner.judge.start().value_or(30.0);
  };
  double fast = 0.0, walk = 0.0;
  for (int k = 0; k < 3; ++k) {
    fast += time_to_start(k, true);
    walk += time_to_start(k, false);
  }
  EXPECT_LT(fast, walk) << "fast " << fast << " s, walk " << walk << " s over 3 corners";
}

}  // namespace
}  // namespace mslsim
