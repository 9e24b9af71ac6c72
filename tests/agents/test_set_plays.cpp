#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "agents/set_plays.h"
#include "matches/agent_params.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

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

constexpr Role kRoles[] = {Role::Goalkeeper, Role::AttackerMain, Role::AttackerAssist,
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
      // The rule distance (DESIGN §3b), the margin kept as well.
      EXPECT_GE((pose.pos - sp.ball).norm(), kOpponentDistance + fx.p.set_play.distance_margin - 1e-9)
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
        EXPECT_NEAR(std::atan2(to_aim.y(), to_aim.x()), pose.heading, 1e-9);    // aim beyond it
        continue;
      }
      EXPECT_GE((pose.pos - sp.ball).norm(), kTeammateDistance + fx.p.set_play.distance_margin - 1e-9);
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
        EXPECT_GE(pose.pos.norm(), (ours ? kTeammateDistance : kOpponentDistance) - 1e-9) << to_string(r);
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
    EXPECT_GE((set_play_pose(r, sp, fx.s, V2(1, 1.5)).pos - sp.ball).norm(), kDroppedBallDistance - 1e-9);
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
  constexpr RefboxCommandKind kKinds[] = {RefboxCommandKind::Kickoff, RefboxCommandKind::Freekick,
                                          RefboxCommandKind::Goalkick, RefboxCommandKind::Throwin,
                                          RefboxCommandKind::Corner, RefboxCommandKind::Penalty,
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
