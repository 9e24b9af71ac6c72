// Properties of the referee over many seeded random games (random robots, ball and engine
// events, hand-built truth): the RefBox command sequence keeps its grammar (docs/design.md §3b:
// STOP, set-piece command with the placed ball, positioning, START), every decision stops play,
// placements lie inside the field, positioning lasts between its limits, and the score is the
// count of valid goal events — whatever happens on the field.
#include <algorithm>
#include <cmath>
#include <random>

#include "tests/referee/referee_test_util.h"

namespace mslsim::referee::test {
namespace {

using K = RefboxCommandKind;
using E = RefereeEventKind;

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}
int pick(std::mt19937_64& rng, int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); }

bool is_set_piece(K k) {
  return k == K::Kickoff || k == K::Freekick || k == K::Goalkick || k == K::Throwin ||
         k == K::Corner || k == K::Penalty || k == K::DropBall;
}

TEST(RefereeProperties, RandomGamesKeepTheCommandGrammarAndTheScore) {
  const auto& f = kFieldMsl2024;
  RefereeParams p = rule_params();
  p.half_duration = 60.0;
  p.stuck_time = 3.0;
  const double dt = 0.01;
  std::mt19937_64 rng(424242);
  int decisions = 0, goals_seen = 0;
  for (int game = 0; game < 40; ++game) {
    Referee ref(p, f, kBallRadius);
    auto robots = spread_robots(Side{});
    engine::WorldState s = state(0.0, {0.0, 0.0}, robots);
    std::vector<RefereeEvent> all;
    auto take = [&](std::span<const RefereeEvent> out) {
      for (const auto& e : out) {
        if (e.kind == E::Refbox && e.places_ball) {
          s.ball.x = e.command.ball.x;
          s.ball.y = e.command.ball.y;
        }
        all.push_back(e);
      }
    };
    take(ref.begin_match(s));
    std::vector<std::size_t> tick_start;  // index of each tick's first event in `all`
    while (ref.play_mode() != PlayMode::Ended && s.t < 200.0) {
      s.t += dt;
      // Robots wander (sometimes into areas), the ball drifts; now and then an engine event.
      for (auto& r : s.robots) {
        r.x = std::clamp(r.x + uniform(rng, -0.05, 0.05), -f.half_width() - 0.5,
                         f.half_width() + 0.5);
        r.y = std::clamp(r.y + uniform(rng, -0.05, 0.05), -f.half_length() - 0.5,
                         f.half_length() + 0.5);
        r.vx = uniform(rng, -2.0, 2.0);
        r.vy = uniform(rng, -2.0, 2.0);
        r.theta = uniform(rng, -3.14, 3.14);
        r.has_ball = false;
      }
      s.ball.x = std::clamp(s.ball.x + uniform(rng, -0.04, 0.04), -f.half_width(), f.half_width());
      s.ball.y =
          std::clamp(s.ball.y + uniform(rng, -0.04, 0.04), -f.half_length(), f.half_length());
      std::vector<engine::Event> evs;
      const int what = pick(rng, 200);
      const Team team = pick(rng, 2) ? Team::Home : Team::Away;
      const int id = 1 + pick(rng, 5);
      if (what < 6) {
        evs.push_back(touch(s.t, team, id, {s.ball.x, s.ball.y}));
      } else if (what == 6) {
        const double side = pick(rng, 2) ? 1.0 : -1.0;
        evs.push_back(line_crossed(s.t, engine::Line::Touch,
                                   {side * (f.half_width() + 0.12), uniform(rng, -11.0, 11.0)}));
      } else if (what == 7) {
        const double end = pick(rng, 2) ? 1.0 : -1.0;
        evs.push_back(line_crossed(s.t, engine::Line::Goal,
                                   {uniform(rng, -7.0, 7.0), end * (f.half_length() + 0.12)}));
      } else if (what == 8) {
        const double end = pick(rng, 2) ? 1.0 : -1.0;
        const Vec2 at{uniform(rng, -1.0, 1.0), end * (f.half_length() + 0.12)};
        evs.push_back(line_crossed(s.t, engine::Line::Goal, at));
        evs.push_back(goal_entered(s.t, at, pick(rng, 4) == 0 ? 0.85 : 0.0));
      } else if (what == 9) {
        evs.push_back(
            contact(s.t, team, id, other(team), 1 + pick(rng, 5), uniform(rng, 0.0, 3.0)));
      } else if (what == 10) {
        s.robots[pick(rng, 10)].has_ball = true;
      }
      tick_start.push_back(all.size());
      ASSERT_NO_THROW(take(ref.update(s, evs)));
    }
    ASSERT_EQ(ref.play_mode(), PlayMode::Ended) << "game " << game;

    // The grammar of the command sequence, and the timing of positioning.
    std::optional<RefereeEvent> prev;
    double set_piece_t = 0.0;
    Score counted;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const RefereeEvent& e = all[i];
      if (e.kind == E::Goal && e.valid) (*e.team == Team::Home ? counted.home : counted.away) += 1;
      if (e.kind == E::Out || e.kind == E::Goal || e.kind == E::Foul) {
        ++decisions;
        goals_seen += e.kind == E::Goal;
        // A decision stops play at once: the next command is STOP, in the same tick.
        std::size_t j = i + 1;
        while (j < all.size() && all[j].kind != E::Refbox) ++j;
        ASSERT_LT(j, all.size());
        EXPECT_EQ(all[j].command.kind, K::Stop);
        EXPECT_EQ(all[j].t, e.t);
      }
      if (e.kind != E::Refbox) continue;
      const K k = e.command.kind;
      if (is_set_piece(k)) {
        EXPECT_TRUE(e.places_ball);
        EXPECT_TRUE(in_field(f, e.command.ball)) << to_string(k);
        EXPECT_EQ(e.command.team.has_value(), k != K::DropBall);
        set_piece_t = e.t;
        if (prev) {
          const K pk = prev->command.kind;
          EXPECT_TRUE(pk == K::Stop || pk == K::Goal || pk == K::FirstHalf || pk == K::SecondHalf)
              << to_string(pk) << " before " << to_string(k);
        }
      } else if (k == K::Start) {
        ASSERT_TRUE(prev.has_value());
        EXPECT_TRUE(is_set_piece(prev->command.kind)) << to_string(prev->command.kind);
        EXPECT_GE(e.t - set_piece_t, p.positioning_min_time - 1e-9);
        EXPECT_LE(e.t - set_piece_t, p.positioning_time + dt + 1e-9);
      } else if (k == K::Goal) {
        ASSERT_TRUE(prev.has_value());
        EXPECT_EQ(prev->command.kind, K::Stop);
      } else if (k == K::HalfTime || k == K::EndGame) {
        ASSERT_TRUE(prev.has_value());
        EXPECT_EQ(prev->command.kind, K::Stop);
      } else if (k == K::SecondHalf) {
        ASSERT_TRUE(prev.has_value());
        EXPECT_EQ(prev->command.kind, K::HalfTime);
      }
      prev = e;
    }
    EXPECT_EQ(ref.score(), counted) << "game " << game;
    ASSERT_TRUE(prev.has_value());
    EXPECT_EQ(prev->command.kind, K::EndGame);
  }
  // The random games did exercise the decisions.
  EXPECT_GT(decisions, 200);
  EXPECT_GT(goals_seen, 10);
}

}  // namespace
}  // namespace mslsim::referee::test
