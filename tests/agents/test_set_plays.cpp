#include <gtest/gtest.h>

#include <array>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "agents/set_plays.h"
#include "corner_world.h"
#include "matches/config/agent_params.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {
// The rulebook distances (MSL Rules & Regulations, docs/design.md §3b), m.
constexpr double kOpponentDistance = 3.0;
constexpr double kTeammateDistance = 2.0;
constexpr double kDroppedBallDistance = 1.0;
}  // namespace

namespace {

struct Fixture {
  AgentParams p = agent_params(Config::defaults());
  FieldGeometry f = kFieldMsl2024;
  Scene s;
  explicit Fixture(test::Noise& n) {
    s.field = &f;
    s.params = &p;
    s.self_id = 1;
    s.bdf = p.model.bdf;
    for (int i = 0; i < kRobotsPerTeam; ++i) s.mates[i].id = i + 1;
    for (int o = 0; o < kRobotsPerTeam; ++o)
      s.opponents.push_back({V2(n.uniform(-6.5, 6.5), n.uniform(-10.5, 10.5)), p.robot.radius});
  }
};

constexpr Role kRoles[] = {Role::Goalkeeper,   Role::AttackerMain,   Role::AttackerAssist,
                           Role::DefenderMain, Role::DefenderAssist, Role::DefenderAssist2};

}  // namespace

TEST(SetPlays, PassiveRobotsKeepThreeMetresFromTheBall) {
  test::Noise n(31);
  for (int k = 0; k < 500; ++k) {
    Fixture fx(n);
    SetPiece sp;
    sp.kind = k % 2 ? RefboxCommandKind::Corner : RefboxCommandKind::Freekick;
    sp.ours = false;
    // Their corner in our half (team frame y < 0), or a free kick anywhere.
    sp.ball = sp.kind == RefboxCommandKind::Corner ? V2(k % 4 < 2 ? 6.5 : -6.5, -10.5)
                                                   : V2(n.uniform(-6, 6), n.uniform(-10, 10));
    for (Role r : kRoles) {
      const auto pose = set_play_pose(r, sp, fx.s, V2(0, 5));
      // The rule distance (docs/design.md §3b), the margin kept as well.
      EXPECT_GE((pose.pos - sp.ball).norm(),
                kOpponentDistance + fx.p.set_play.distance_margin - 1e-9)
          << to_string(r) << " at " << pose.pos.transpose() << " ball " << sp.ball.transpose();
    }
  }
}

TEST(SetPlays, TeamMatesOfTheTakerKeepTwoMetresAndTheTakerFacesItsAim) {
  test::Noise n(32);
  for (int k = 0; k < 500; ++k) {
    Fixture fx(n);
    SetPiece sp;
    sp.kind = RefboxCommandKind::Corner;
    sp.ours = true;
    sp.ball = V2(k % 2 ? 6.5 : -6.5, 10.5);
    for (Role r : kRoles) {
      const auto pose = set_play_pose(r, sp, fx.s, V2(1, 6));
      if (r == Role::AttackerMain) {
        const V2 aim = taker_aim(sp, fx.s, V2(1, 6));
        const V2 to_ball = sp.ball - pose.pos;
        EXPECT_NEAR(std::atan2(to_ball.y(), to_ball.x()), pose.heading, 1e-9);  // ball ahead
        const V2 to_aim = aim - sp.ball;
        EXPECT_NEAR(std::atan2(to_aim.y(), to_aim.x()), pose.heading, 1e-9);  // aim beyond it
        continue;
      }
      EXPECT_GE((pose.pos - sp.ball).norm(),
                kTeammateDistance + fx.p.set_play.distance_margin - 1e-9);
    }
    // The corner receiver / pusher waits before the goal (thesis Fig. 3.1).
    const V2 spot = set_play_pose(Role::AttackerAssist, sp, fx.s, V2(1, 6)).pos;
    EXPECT_NEAR(spot.y(), fx.f.half_length() - fx.p.set_play.corner_receiver_dist, 1e-9);
    EXPECT_GT(spot.x() * sp.ball.x(), 0.0);  // on the corner's side
  }
}

TEST(SetPlays, KickoffEveryoneInTheOwnHalf) {
  test::Noise n(33);
  for (bool ours : {true, false}) {
    Fixture fx(n);
    SetPiece sp;
    sp.kind = RefboxCommandKind::Kickoff;
    sp.ours = ours;
    sp.ball = V2::Zero();
    for (Role r : kRoles) {
      const auto pose = set_play_pose(r, sp, fx.s, V2(2, 6));
      EXPECT_LT(pose.pos.y(), 0.0) << to_string(r);
      if (!(ours && r == Role::AttackerMain)) {
        EXPECT_GE(pose.pos.norm(), (ours ? kTeammateDistance : kOpponentDistance) - 1e-9)
            << to_string(r);
      }
    }
  }
}

TEST(SetPlays, DroppedBallOneMetre) {
  test::Noise n(34);
  Fixture fx(n);
  SetPiece sp;
  sp.kind = RefboxCommandKind::DropBall;
  sp.ball = V2(1, 1);
  for (Role r : kRoles)
    EXPECT_GE((set_play_pose(r, sp, fx.s, V2(1, 1.5)).pos - sp.ball).norm(),
              kDroppedBallDistance - 1e-9);
}

TEST(SetPlays, KeepClearMovesRadially) {
  const V2 out = keep_clear(V2(1, 0), V2(0, 0), 3.0);
  EXPECT_NEAR(out.x(), 3.0, 1e-12);
  EXPECT_NEAR(out.y(), 0.0, 1e-12);
  EXPECT_EQ(keep_clear(V2(5, 0), V2(0, 0), 3.0), V2(5, 0));
}

// The lazy attacker-assist spot: where set_play_pose / taker_aim say they do not read it, two
// very different assist spots give the same pose (second method: perturbation); where they say
// they do, some role and set piece shows it matters.
TEST(SetPlays, PosesThatDoNotUseTheAssistSpotIgnoreIt) {
  test::Noise n(47);
  constexpr RefboxCommandKind kKinds[] = {RefboxCommandKind::Kickoff,  RefboxCommandKind::Freekick,
                                          RefboxCommandKind::Goalkick, RefboxCommandKind::Throwin,
                                          RefboxCommandKind::Corner,   RefboxCommandKind::Penalty,
                                          RefboxCommandKind::DropBall};
  int used_and_mattered = 0;
  for (int k = 0; k < 300; ++k) {
    Fixture fx(n);
    for (const RefboxCommandKind kind : kKinds) {
      for (const bool ours : {false, true}) {
        SetPiece sp;
        sp.kind = kind;
        sp.ours = ours;
        sp.ball = V2(n.uniform(-6, 6), n.uniform(-10, 10));
        const V2 a1(n.uniform(-6, 6), n.uniform(0, 8)), a2(n.uniform(-6, 6), n.uniform(0, 8));
        if (!taker_aim_uses_assist(sp)) {
          EXPECT_EQ(taker_aim(sp, fx.s, a1), taker_aim(sp, fx.s, a2));
        }
        for (Role r : kRoles) {
          const auto p1 = set_play_pose(r, sp, fx.s, a1), p2 = set_play_pose(r, sp, fx.s, a2);
          if (!set_play_pose_uses_assist(r, sp)) {
            EXPECT_EQ(p1.pos, p2.pos) << to_string(r) << " " << to_string(kind) << " ours " << ours;
            EXPECT_EQ(p1.heading, p2.heading);
          } else if (p1.pos != p2.pos) {
            ++used_and_mattered;
          }
        }
      }
    }
  }
  EXPECT_GT(used_and_mattered, 100);
}

// separate_targets' shortcut on the keep-distance circle (an approximate place first, the exact
// one only when it may be free) changes nothing: the definition — the candidates in growing
// steps, either side, each placed by its own cosine and sine — moves every target to the same
// place, bit for bit, over many random crowded set plays (second method, no shortcut).
TEST(SetPlays, SeparateTargetsIsTheCandidateScansChoice) {
  test::Noise n(808);
  const V2 bounds(6.7, 10.7);
  int moved = 0;
  for (int k = 0; k < 2000; ++k) {
    const V2 ball(n.uniform(-6.5, 6.5), n.uniform(-10.5, 10.5));
    const double keep = n.uniform() < 0.5 ? 2.3 : 3.3;
    const double separation = 0.7;
    std::vector<V2> targets;
    std::vector<char> movable;
    for (int i = 0; i < 5; ++i) {
      // Mostly on the keep circle near one another, some anywhere.
      const double a = n.uniform(-0.6, 0.6) + (k % 7);
      targets.push_back(n.uniform() < 0.8 ? V2(ball + keep * V2(std::cos(a), std::sin(a)))
                                          : V2(n.uniform(-6.5, 6.5), n.uniform(-10.5, 10.5)));
      movable.push_back(i > 0 && n.uniform() < 0.9);
    }
    std::vector<V2> want = targets;
    for (std::size_t i = 1; i < want.size(); ++i) {
      const auto free_at = [&](const V2& q) {
        if (std::abs(q.x()) > bounds.x() || std::abs(q.y()) > bounds.y()) return false;
        for (std::size_t j = 0; j < i; ++j)
          if ((want[j] - q).norm() < separation) return false;
        return true;
      };
      if (!movable[i] || free_at(want[i])) continue;
      const V2 from_ball = want[i] - ball;
      const bool on_circle = std::abs(from_ball.norm() - keep) < 0.5 * separation;
      const double step = 0.1 * separation;
      bool placed = false;
      for (int s = 1; s <= 60 && !placed; ++s)
        for (const double side : {1.0, -1.0}) {
          V2 q;
          if (on_circle) {
            const double a = std::atan2(from_ball.y(), from_ball.x()) + side * s * step / keep;
            q = ball + keep * V2(std::cos(a), std::sin(a));
          } else {
            const V2 dir = from_ball.norm() > 0.0 ? V2(from_ball.normalized()) : V2(1.0, 0.0);
            q = want[i] + side * s * step * V2(-dir.y(), dir.x());
          }
          if (free_at(q)) {
            want[i] = q;
            placed = true;
            break;
          }
        }
    }
    std::array<bool, 5> mov{};
    for (int i = 0; i < 5; ++i) mov[i] = movable[i] != 0;
    std::vector<V2> got = targets;
    separate_targets(got, mov, ball, keep, separation, bounds);
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i], want[i]) << "case " << k << " target " << i;
      moved += got[i] != targets[i] ? 1 : 0;
    }
  }
  EXPECT_GT(moved, 500);
}

TEST(SetPlays, PoseFromAChangeableSceneIsTheSameAndLeavesTheSceneAsItWas) {
  // The pose from a scene the roles may change (the placed ball put into it for the question,
  // its own ball back afterwards) is the pose from a const scene, bit for bit, and the scene's
  // ball is unchanged after it: own and placed, moving and still, ours and theirs.
  test::Noise n(32);
  for (int k = 0; k < 500; ++k) {
    Fixture fx(n);
    fx.s.ball.valid = k % 3 != 0;
    fx.s.ball.own = k % 2 == 0;
    fx.s.ball.pos = V2(n.uniform(-6, 6), n.uniform(-10, 10));
    fx.s.ball.vel = V2(n.uniform(-3, 3), n.uniform(-3, 3));
    fx.s.ball.sigma = n.uniform(0.0, 0.1);
    const BallBelief before = fx.s.ball;
    SetPiece sp;
    sp.kind = k % 4 == 0 ? RefboxCommandKind::Freekick : RefboxCommandKind::Corner;
    sp.ours = k % 5 < 2;
    sp.ball = V2(k % 2 ? 6.5 : -6.5, k % 8 < 4 ? -10.5 : 10.5);
    for (Role r : kRoles) {
      const Scene& as_const = fx.s;
      const auto want = set_play_pose(r, sp, as_const, V2(1, 5));
      const auto got = set_play_pose(r, sp, fx.s, V2(1, 5));
      EXPECT_EQ(got.pos, want.pos) << to_string(r) << " " << k;
      EXPECT_EQ(got.heading, want.heading) << to_string(r) << " " << k;
      EXPECT_EQ(fx.s.ball.valid, before.valid);
      EXPECT_EQ(fx.s.ball.own, before.own);
      EXPECT_EQ(fx.s.ball.pos, before.pos);
      EXPECT_EQ(fx.s.ball.vel, before.vel);
      EXPECT_EQ(fx.s.ball.sigma, before.sigma);
    }
  }
}

// ---- set_piece_mark_spot ---------------------------------------------------------------------

namespace {
SetPiece their_corner(double side = 1.0) {
  SetPiece sp;
  sp.kind = RefboxCommandKind::Corner;
  sp.ours = false;
  sp.ball = V2(side * 6.5, -10.5);
  return sp;
}
}  // namespace

TEST(SetPlays, SetPieceZoneMarkingCoversThePosts) {
  for (const double side : {1.0, -1.0}) {
    test::World w;
    w.p.defence.set_piece_man_marking = false;
    const SetPiece sp = their_corner(side);
    w.opponent(side * 6.8, -10.6);  // the taker
    w.opponent(1.0, -8.0);          // receivers near our goal: left free in zone marking
    w.opponent(-2.0, -6.0);
    // Near post (the ball's side) first, at the defender distance before the goal: y = -11 + 3.5.
    const V2 a = set_piece_mark_spot(w.s, sp, 0), b = set_piece_mark_spot(w.s, sp, 1);
    EXPECT_NEAR(a.x(), side * 1.2, 1e-12);
    EXPECT_NEAR(a.y(), -7.5, 1e-12);
    EXPECT_NEAR(b.x(), -side * 1.2, 1e-12);
    EXPECT_NEAR(b.y(), -7.5, 1e-12);
  }
}

TEST(SetPlays, SetPieceManMarkingGoesGoalSideOfTheNearestReceivers) {
  test::World w;
  w.p.defence.set_piece_man_marking = true;
  const SetPiece sp = their_corner();
  // Listed far ones first: the order of the list must not matter.
  w.opponent(0.0, 0.0);    // 11 m from our goal: beyond mark_zone, left free
  w.opponent(-2.0, -6.0);  // sqrt(29) = 5.385 m from the goal
  w.opponent(6.8, -10.6);  // the taker (nearest the ball) is kept away by the rule distance
  w.opponent(1.0, -8.0);   // sqrt(10) = 3.162 m
  // 1 m from the receiver towards the goal centre (0, -11).
  const V2 a = set_piece_mark_spot(w.s, sp, 0);
  EXPECT_NEAR(a.x(), 1.0 - 1.0 / std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(a.y(), -8.0 - 3.0 / std::sqrt(10.0), 1e-12);
  const V2 b = set_piece_mark_spot(w.s, sp, 1);
  EXPECT_NEAR(b.x(), -2.0 + 2.0 / std::sqrt(29.0), 1e-12);
  EXPECT_NEAR(b.y(), -6.0 - 5.0 / std::sqrt(29.0), 1e-12);
  // A receiver 0.5 m from the goal centre: halfway, not beyond the goal.
  test::World c;
  c.p.defence.set_piece_man_marking = true;
  c.opponent(6.8, -10.6);
  c.opponent(0.0, -10.5);
  const V2 q = set_piece_mark_spot(c.s, sp, 0);
  EXPECT_NEAR(q.x(), 0.0, 1e-12);
  EXPECT_NEAR(q.y(), -10.75, 1e-12);
  // Only one receiver: the second defender covers the far post.
  const V2 r = set_piece_mark_spot(c.s, sp, 1);
  EXPECT_NEAR(r.x(), -1.2, 1e-12);
  EXPECT_NEAR(r.y(), -7.5, 1e-12);
}

TEST(SetPlays, SetPieceManMarkingLeavesTheTakerAndFarOpponents) {
  test::World w;
  w.p.defence.set_piece_man_marking = true;
  const SetPiece sp = their_corner(-1.0);
  w.opponent(-6.8, -10.6);  // the taker, 6.8 m from our goal (inside mark_zone) but never marked
  w.opponent(3.0, -2.5);    // 9.0 m from the goal: outside the 8 m zone
  const V2 a = set_piece_mark_spot(w.s, sp, 0), b = set_piece_mark_spot(w.s, sp, 1);
  EXPECT_NEAR(a.x(), -1.2, 1e-12);  // the ball on the left: near post is x < 0
  EXPECT_NEAR(a.y(), -7.5, 1e-12);
  EXPECT_NEAR(b.x(), 1.2, 1e-12);
  EXPECT_NEAR(b.y(), -7.5, 1e-12);
}

TEST(SetPlays, SetPieceManMarkingRandomScenes) {
  // Against a brute-force reading of the rule: drop the opponent nearest the ball, keep those
  // within mark_zone of our goal, sort by distance to it; defender k marks the k-th.
  test::Noise n(105);
  for (int k = 0; k < 1000; ++k) {
    test::World w;
    w.p.defence.set_piece_man_marking = true;
    SetPiece sp;
    sp.kind = k % 2 ? RefboxCommandKind::Corner : RefboxCommandKind::Freekick;
    sp.ours = false;
    sp.ball = sp.kind == RefboxCommandKind::Corner ? V2(k % 4 < 2 ? 6.5 : -6.5, -10.5)
                                                   : V2(n.uniform(-6, 6), n.uniform(-10, 0));
    const int m = 1 + k % 5;
    for (int i = 0; i < m; ++i) w.opponent(n.uniform(-6.5, 6.5), n.uniform(-10.7, 0.0));
    const V2 goal(0, -11);
    std::size_t taker = 0;
    for (std::size_t i = 1; i < w.s.opponents.size(); ++i)
      if ((w.s.opponents[i].centre - sp.ball).norm() <
          (w.s.opponents[taker].centre - sp.ball).norm())
        taker = i;
    std::vector<double> dists;
    std::vector<V2> marked;
    for (std::size_t i = 0; i < w.s.opponents.size(); ++i)
      if (i != taker && (w.s.opponents[i].centre - goal).norm() <= 8.0)
        marked.push_back(w.s.opponents[i].centre);
    std::sort(marked.begin(), marked.end(),
              [&](const V2& a, const V2& b) { return (a - goal).norm() < (b - goal).norm(); });
    for (int d = 0; d < 2; ++d) {
      const V2 got = set_piece_mark_spot(w.s, sp, d);
      if (d < static_cast<int>(marked.size())) {
        const V2 o = marked[d];
        const double to_goal = (goal - o).norm();
        // On the segment opponent -> goal centre, min(1 m, half of it) from the opponent.
        EXPECT_NEAR((got - o).norm(), std::min(1.0, 0.5 * to_goal), 1e-9) << k;
        EXPECT_NEAR((got - o).norm() + (goal - got).norm(), to_goal, 1e-9) << k;
      } else {
        const double near_side = sp.ball.x() >= 0.0 ? 1.0 : -1.0;
        EXPECT_NEAR(got.x(), (d == 0 ? 1.0 : -1.0) * near_side * 1.2, 1e-12) << k;
        EXPECT_NEAR(got.y(), -7.5, 1e-12) << k;
      }
    }
  }
}

// ---- separate_targets ------------------------------------------------------------------------

TEST(SetPlays, SeparateTargetsHandWorkedCases) {
  const V2 ball(0, 0), bounds(7, 11);
  {
    // Both on the 3 m keep circle at the same spot: the second slides along the circle until
    // the chord is 1 m (angle 2 asin(1/6) = 0.3346 rad), to within a search step (0.1 m of arc).
    std::vector<V2> t{V2(3, 0), V2(3, 0)};
    const bool mv[] = {true, true};
    separate_targets(t, mv, ball, 3.0, 1.0, bounds);
    EXPECT_EQ(t[0], V2(3, 0));
    EXPECT_NEAR(t[1].norm(), 3.0, 1e-12);
    EXPECT_GE((t[1] - t[0]).norm(), 1.0);
    EXPECT_LT((t[1] - t[0]).norm(), 1.1);
  }
  {
    // Off the circle (6 m from the ball): sideways, perpendicular to the ball's direction
    // (here along x); |dx| >= sqrt(1 - 0.2^2) = 0.9798.
    std::vector<V2> t{V2(0, -6), V2(0, -6.2)};
    const bool mv[] = {true, true};
    separate_targets(t, mv, ball, 3.0, 1.0, bounds);
    EXPECT_EQ(t[0], V2(0, -6));
    EXPECT_NEAR(t[1].y(), -6.2, 1e-12);
    EXPECT_GE(std::abs(t[1].x()), 0.9798);
    EXPECT_LT(std::abs(t[1].x()), 0.9798 + 0.1);
  }
  {
    // Near the touch line |x| <= 1.5: the outward side is out of bounds, it goes inwards.
    std::vector<V2> t{V2(1.0, -6), V2(1.0, -6)};
    const bool mv[] = {true, true};
    separate_targets(t, mv, ball, 3.0, 1.0, V2(1.5, 11));
    EXPECT_LT(t[1].x(), 1.0);
    EXPECT_LE(std::abs(t[1].x()), 1.5);
    EXPECT_GE((t[1] - t[0]).norm(), 1.0);
  }
  {
    // Immovable targets stay where they are, even when crowded; the movable one gives way to
    // an earlier immovable one.
    std::vector<V2> t{V2(0, -6), V2(0.2, -6), V2(0.1, -6)};
    const bool mv[] = {true, false, true};
    separate_targets(t, mv, ball, 3.0, 1.0, bounds);
    EXPECT_EQ(t[1], V2(0.2, -6));
    EXPECT_GE((t[2] - t[0]).norm(), 1.0);
    EXPECT_GE((t[2] - t[1]).norm(), 1.0);
  }
  {
    // Already apart: nothing moves.
    std::vector<V2> t{V2(0, -6), V2(2, -6), V2(3, 0), V2(0, 3)};
    const std::vector<V2> before = t;
    const bool mv[] = {true, true, true, true};
    separate_targets(t, mv, ball, 3.0, 1.0, bounds);
    EXPECT_EQ(t, before);
  }
}

namespace {
bool free_point(const V2& q, const std::vector<V2>& earlier, double sep, const V2& bounds) {
  if (std::abs(q.x()) > bounds.x() || std::abs(q.y()) > bounds.y()) return false;
  for (const V2& e : earlier)
    if ((e - q).norm() < sep) return false;
  return true;
}
}  // namespace

TEST(SetPlays, SeparateTargetsRandomScenes) {
  // Up to four targets near the ball (at most three earlier ones, each blocking at most ~2.1
  // separations of the 12-separation search path: a free place exists unless the touch line
  // cuts the path), clustered so that they often collide.
  test::Noise n(106);
  const V2 bounds(7, 11);
  int moved_total = 0, unsolved = 0;
  for (int k = 0; k < 1000; ++k) {
    const V2 ball(n.uniform(-1, 1), n.uniform(-1, 1));
    const double keep = n.uniform(2.0, 3.5), sep = n.uniform(0.3, 0.8);
    const int m = 2 + k % 3;
    std::vector<V2> t;
    bool mv[4];
    for (int i = 0; i < m; ++i) {
      V2 q;
      const double r = n.uniform();
      if (i > 0 && r < 0.5) {
        q = t[static_cast<std::size_t>(n.uniform() * i)] +
            V2(n.uniform(-sep, sep), n.uniform(-sep, sep));
      } else if (r < 0.75) {
        const double a = n.uniform(-std::numbers::pi, std::numbers::pi);
        q = ball + keep * V2(std::cos(a), std::sin(a));
      } else {
        q = V2(n.uniform(-2, 2), n.uniform(-2, 2));
      }
      t.push_back(q);
      mv[i] = n.uniform() < 0.8;
    }
    const std::vector<V2> before = t;
    separate_targets(t, std::span<const bool>(mv, static_cast<std::size_t>(m)), ball, keep, sep,
                     bounds);
    EXPECT_EQ(t[0], before[0]) << k;
    for (int i = 1; i < m; ++i) {
      const std::vector<V2> earlier(t.begin(), t.begin() + i);
      if (!mv[i]) {
        EXPECT_EQ(t[i], before[i]) << k;
        continue;
      }
      if (free_point(before[i], earlier, sep, bounds)) {
        EXPECT_EQ(t[i], before[i]) << k << " " << i;  // already free: untouched
        continue;
      }
      // The search path on either side, every 1% of sep: along the keep circle when the
      // target was on it (within half a separation), else sideways.
      const V2 rel = before[i] - ball;
      const bool on_circle = std::abs(rel.norm() - keep) < 0.5 * sep;
      const double h = 0.01 * sep, step = 0.1 * sep;
      std::vector<V2> path_plus, path_minus;
      const double a0 = std::atan2(rel.y(), rel.x());
      const V2 dir = rel.normalized(), side(-dir.y(), dir.x());
      for (double s = h; s <= 6.0 * sep; s += h) {
        if (on_circle) {
          path_plus.push_back(ball + keep * V2(std::cos(a0 + s / keep), std::sin(a0 + s / keep)));
          path_minus.push_back(ball + keep * V2(std::cos(a0 - s / keep), std::sin(a0 - s / keep)));
        } else {
          path_plus.push_back(before[i] + s * side);
          path_minus.push_back(before[i] - s * side);
        }
      }
      // The longest free stretch of the path nearer than `upto`, on either side.
      const auto longest_free = [&](double upto) {
        double longest = 0.0;
        for (const auto* path : {&path_plus, &path_minus}) {
          int run = 0;
          for (std::size_t j = 0; j < path->size() && h * static_cast<double>(j + 1) <= upto; ++j) {
            run = free_point((*path)[j], earlier, sep, bounds) ? run + 1 : 0;
            longest = std::max(longest, (run - 1) * h);
          }
        }
        return longest;
      };
      if (t[i] == before[i]) {
        // Left in conflict: only when the whole search path has no free stretch a step wide.
        ++unsolved;
        EXPECT_LT(longest_free(test::kInf), step + h) << k << " " << i;
        continue;
      }
      ++moved_total;
      EXPECT_TRUE(free_point(t[i], earlier, sep, bounds)) << k << " " << i;
      double offset = 0.0;
      if (on_circle) {
        EXPECT_NEAR((t[i] - ball).norm(), keep, 1e-9) << k;
        const V2 now = t[i] - ball;
        offset = keep * std::abs(std::atan2(rel.x() * now.y() - rel.y() * now.x(), rel.dot(now)));
      } else {
        EXPECT_NEAR((t[i] - before[i]).dot(dir), 0.0, 1e-9) << k;
        offset = std::abs((t[i] - before[i]).dot(side));
      }
      EXPECT_LE(offset, 6.0 * sep + 1e-9) << k;
      // The nearest free place: no free stretch a search step wide lies entirely nearer than
      // the chosen place less a step, on either side (it would hold a nearer search point).
      EXPECT_LT(longest_free(offset - step), step + h) << k << " " << i << " moved " << offset;
    }
  }
  EXPECT_GT(moved_total, 200);            // the scenes do collide
  EXPECT_LT(unsolved, moved_total / 20);  // and nearly always a free place exists
  RecordProperty("moved", moved_total);
  RecordProperty("unsolved", unsolved);
}
