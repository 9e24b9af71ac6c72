// Ball-housing impacts (engine/ball_impacts.cpp): the outgoing ball velocity against the
// rigid-body restitution law on the velocity relative to the surface at the contact point,
// v2 = v_s - e_n u_n n + e_t u_t with u = v1 - (v_r + omega x r), over random cases; a ball
// pinned against the barrier, a net or a post stays on its side; noise spreads e_n and e_t.
#include <gtest/gtest.h>

#include <cstdio>

#include "engine/housing_contact.h"
#include "engine/random_stream.h"
#include "engine_test_support.h"

namespace mslsim::engine::testing {
namespace {

Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
double dotp(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
Vec2 rot(Vec2 a, double t) {
  return {std::cos(t) * a.x - std::sin(t) * a.y, std::sin(t) * a.x + std::cos(t) * a.y};
}
Vec2 face_normal(int f) {
  const Vec2 a = kHousingOutline[f], b = kHousingOutline[(f + 1) % kHousingFaces];
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  return {(b.y - a.y) / len, -(b.x - a.x) / len};
}

TEST(Impact, OutgoingVelocityFollowsTheRigidBodyLawOverRandomCases) {
  RandomStream rng(2026);
  int impacts = 0, pushes = 0;
  for (int c = 0; c < 400; ++c) {
    EngineParams p = quiet_params();
    p.ball.bdf = -1e-6;  // no rolling loss during the step of the impact
    p.impact.e_n = 0.4 + 0.6 * rng.uniform();
    p.impact.e_t = 0.3 + 0.7 * rng.uniform();
    World w(p, 7);
    clear_robots(w);
    const double theta = 2.0 * kPi * rng.uniform();
    const Vec2 v_r = {4.0 * rng.uniform() - 2.0, 4.0 * rng.uniform() - 2.0};
    const double omega = 4.0 * rng.uniform() - 2.0;
    add_robot(w, Team::Home, 1, {1.0, 2.0, theta}, v_r, omega);
    DriveCommand off;
    off.handler_on = false;
    off.vx = 0.0;
    w.command(Team::Home, 1, off);
    const int face = static_cast<int>(rng.uniform() * kHousingFaces);
    const Vec2 a = kHousingOutline[face], b = kHousingOutline[(face + 1) % kHousingFaces];
    const double s = 0.35 + 0.3 * rng.uniform();
    const Vec2 n_local = face_normal(face);
    const Vec2 on_face = {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)};
    const double r = p.ball.radius;
    const Vec2 centre_local = {on_face.x + (r - 0.001) * n_local.x,
                               on_face.y + (r - 0.001) * n_local.y};
    const Vec2 centre = {1.0 + rot(centre_local, theta).x, 2.0 + rot(centre_local, theta).y};
    // Ball velocity relative to the surface: into the face at up to 60 deg off the normal.
    const Vec2 n = rot(n_local, theta);
    const Vec2 t = {-n.y, n.x};
    const double speed = 0.5 + 7.5 * rng.uniform();
    const double phi = (rng.uniform() - 0.5) * 2.0 * kPi / 3.0;
    const Vec2 arm = sub(centre, {1.0, 2.0});
    const Vec2 v_s0 = {v_r.x - omega * arm.y, v_r.y + omega * arm.x};
    const Vec2 v1 = {v_s0.x + speed * (-std::cos(phi) * n.x + std::sin(phi) * t.x),
                     v_s0.y + speed * (-std::cos(phi) * n.y + std::sin(phi) * t.y)};
    w.place_ball(centre.x, centre.y, 0.0, v1.x, v1.y);
    w.step();
    const Event* ev = find_event(w, EventKind::Impact);
    if (!ev) continue;  // the step carried the ball off the face region (rare)
    ++impacts;
    EXPECT_EQ(ev->face, face) << "case " << c;
    // Expectation from the truth after the step: the robot's motion and the pushed-out ball.
    const RobotState& rs = w.robot(Team::Home, 1);
    const Vec2 n2 = rot(n_local, rs.theta);
    const BallState& bs = w.state().ball;
    const Vec2 cp = {bs.x - r * n2.x, bs.y - r * n2.y};
    const Vec2 arm2 = sub(cp, {rs.x, rs.y});
    const Vec2 v_s = {rs.vx - rs.omega * arm2.y, rs.vy + rs.omega * arm2.x};
    const Vec2 u = sub(v1, v_s);
    const double u_n = dotp(u, n2);
    ASSERT_LT(u_n, 0.0);
    const Vec2 u_t = {u.x - u_n * n2.x, u.y - u_n * n2.y};
    const Vec2 v2 = {v_s.x - p.impact.e_n * u_n * n2.x + p.impact.e_t * u_t.x,
                     v_s.y - p.impact.e_n * u_n * n2.y + p.impact.e_t * u_t.y};
    EXPECT_NEAR(bs.vx, v2.x, 2e-3) << "case " << c;
    EXPECT_NEAR(bs.vy, v2.y, 2e-3) << "case " << c;
    // The ball is outside the housing after the impact.
    const Vec2 local = rot(sub({bs.x, bs.y}, {rs.x, rs.y}), -rs.theta);
    EXPECT_FALSE(housing_contact(local, r - 1e-5)) << "case " << c;
    // Touch: push when the surface moved into the ball, else bounce.
    const Event* touch = find_event(w, EventKind::Touch);
    ASSERT_TRUE(touch);
    const bool push = dotp(v_s, n2) >= p.impact.push_speed;
    EXPECT_EQ(touch->how, push ? TouchHow::Push : TouchHow::Bounce) << "case " << c;
    pushes += push;
    // One impact per approach: the separating ball is not hit again.
    for (int k = 0; k < 10; ++k) {
      w.step();
      EXPECT_FALSE(has_event(w, EventKind::Impact)) << "case " << c << " step " << k;
    }
  }
  EXPECT_GT(impacts, 380);
  EXPECT_GT(pushes, 50);
  EXPECT_LT(pushes, impacts - 50);
}

TEST(Impact, ABallPinnedAgainstTheBarrierStaysInside) {
  EngineParams p = quiet_params();
  World w(p, 1);
  clear_robots(w);
  const double barrier = p.field.half_width() + p.field.border;
  add_robot(w, Team::Home, 1, {barrier - 1.0, 0.0, kPi});
  DriveCommand back;  // backwards, the flat back first, towards the barrier
  back.vx = -1.0;
  back.handler_on = false;
  w.command(Team::Home, 1, back);
  w.place_ball(barrier - 0.5, 0.0);
  for (int k = 0; k < 1000; ++k) {
    w.step();
    ASSERT_LE(w.state().ball.x, barrier - p.ball.radius + 1e-6) << "step " << k;
  }
}

TEST(Impact, ABallPinnedAgainstTheOutsideOfANetDoesNotGoIn) {
  EngineParams p = quiet_params();
  World w(p, 1);
  clear_robots(w);
  const double net_x = 0.5 * p.field.goal_width + p.field.goal_post_radius;
  const double y = p.field.half_length() + 0.3;
  add_robot(w, Team::Home, 1, {net_x + 1.0, y, 0.0});
  DriveCommand back;  // backwards, the flat back first, towards the side net
  back.vx = -1.0;
  back.handler_on = false;
  w.command(Team::Home, 1, back);
  w.place_ball(net_x + 0.5, y);
  double min_x = 1e9;
  for (int k = 0; k < 1000; ++k) {
    w.step();
    min_x = std::min(min_x, w.state().ball.x);
    ASSERT_FALSE(has_event(w, EventKind::GoalEntered));
  }
  // Squeezed, the ball may be pressed into the net a little, but never through it.
  EXPECT_GT(min_x, net_x);
  EXPECT_GT(w.state().ball.x, net_x);
  std::printf("min overlap with the net: %.4f m\n", net_x + p.ball.radius - min_x);
}

TEST(Impact, ABallPinnedAgainstAPostStaysOnItsSide) {
  EngineParams p = quiet_params();
  World w(p, 1);
  clear_robots(w);
  const double post_x = 0.5 * p.field.goal_width + p.field.goal_post_radius;
  const double post_y = p.field.half_length() - 0.5 * p.field.line_width;
  add_robot(w, Team::Home, 1, {post_x, post_y - 1.0, -kPi / 2});
  DriveCommand back;  // backwards, the flat back first, towards the post
  back.vx = -1.0;
  back.handler_on = false;
  w.command(Team::Home, 1, back);
  w.place_ball(post_x, post_y - 0.5);
  double max_y = -1e9;
  for (int k = 0; k < 1000; ++k) {
    w.step();
    max_y = std::max(max_y, w.state().ball.y);
    ASSERT_FALSE(has_event(w, EventKind::GoalEntered));
  }
  EXPECT_LT(max_y, post_y);  // never past the post's centre
}

TEST(Impact, NoiseSpreadsTheCoefficients) {
  RandomStream rng(5);
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int c = 0; c < 300; ++c) {
    EngineParams p = quiet_params();
    p.ball.bdf = -1e-6;
    p.impact.noise = 0.05;
    World w(p, 100 + c);
    clear_robots(w);
    add_robot(w, Team::Home, 1, {0.0, 0.0, 0.0});
    // Ball at the back face, perpendicular.
    w.place_ball(-0.259 - 0.109, 0.0, 0.0, 2.0, 0.0);
    w.step();
    const Event* ev = find_event(w, EventKind::Impact);
    ASSERT_TRUE(ev);
    const double e = -ev->v_after.x / ev->v_before.x;
    sum += e;
    sum2 += e * e;
    ++n;
  }
  (void)rng;
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.71, 0.012);
  EXPECT_NEAR(sd, 0.05, 0.01);
}

}  // namespace
}  // namespace mslsim::engine::testing
