// Forward impact models (3.7)-(3.14) and the rigid-body law of docs/design.md §4, against
// hand-worked numbers.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "strategy/push_internal.h"
#include "strategy/strategy.h"
#include "tests/strategy/random.h"

namespace mslsim::strategy {
namespace {

constexpr double kPi = std::numbers::pi;
const ImpactCoefficients kCoeffs{0.71, 0.8};

TEST(ImpactModel, PushFrameFollowsEquations37To312) {
  // phi_s = pi/2: (1, 0) -> (cos*1 - sin*0, cos*0 + sin*1) = (0, 1).
  const Vec2 p = to_push_frame(Vec2(1.0, 0.0), kPi / 2);
  EXPECT_NEAR(p.x(), 0.0, 1e-15);
  EXPECT_NEAR(p.y(), 1.0, 1e-15);
  // phi_s = 0.3 on (2, -1): (cos .3 * 2 + sin .3, -cos .3 + sin .3 * 2) = (2.20655, -0.36431).
  const Vec2 q = to_push_frame(Vec2(2.0, -1.0), 0.3);
  EXPECT_NEAR(q.x(), 2.0 * std::cos(0.3) + std::sin(0.3), 1e-15);
  EXPECT_NEAR(q.y(), -std::cos(0.3) + 2.0 * std::sin(0.3), 1e-15);
  const Vec2 back = from_push_frame(q, 0.3);
  EXPECT_NEAR(back.x(), 2.0, 1e-14);
  EXPECT_NEAR(back.y(), -1.0, 1e-14);
}

// The solvers' (cos, sin) forms are the angle forms bit for bit, given the angle's own cosine
// and sine: forward_impact_cs is forward_impact (both models), push_frame_y is to_push_frame's y
// and ball_arrives its difference, over random velocities and angles.
TEST(ImpactModel, CosSinFormsAreTheAngleFormsBitForBit) {
  test::Rng rng(20261223);
  for (int k = 0; k < 20000; ++k) {
    const Vec2 v1 = rng.vec(-8.0, 8.0), vr = k % 3 == 0 ? Vec2(Vec2::Zero()) : rng.vec(-3.0, 3.0);
    const double phi = rng.uniform(-7.0, 7.0);
    const double c = std::cos(phi), s = std::sin(phi);
    for (const ImpactModel model : {ImpactModel::Thesis, ImpactModel::Rigid}) {
      const Vec2 a = forward_impact(v1, vr, phi, model, kCoeffs);
      const Vec2 b = detail::forward_impact_cs(v1, vr, c, s, model, kCoeffs);
      ASSERT_EQ(a.x(), b.x()) << k;
      ASSERT_EQ(a.y(), b.y()) << k;
      ASSERT_EQ(std::signbit(a.x()), std::signbit(b.x())) << k;
      ASSERT_EQ(std::signbit(a.y()), std::signbit(b.y())) << k;
    }
    const double y = to_push_frame(v1, phi).y();
    ASSERT_EQ(y, detail::push_frame_y(v1, c, s)) << k;
    ASSERT_EQ(std::signbit(y), std::signbit(detail::push_frame_y(v1, c, s))) << k;
    ASSERT_EQ(ball_arrives(v1, vr, phi), detail::ball_arrives_cs(v1, vr, c, s)) << k;
  }
}

TEST(ImpactModel, ThesisModelHandWorked) {
  // phi_s = 0: V2x = 0.8 * 1, V2y = 0.71 * (1 - (-2)) = 2.13 (3.13), (3.14).
  const Vec2 v2 =
      forward_impact(Vec2(1.0, -2.0), Vec2(0.5, 1.0), 0.0, ImpactModel::Thesis, kCoeffs);
  EXPECT_NEAR(v2.x(), 0.8, 1e-15);
  EXPECT_NEAR(v2.y(), 2.13, 1e-15);
}

TEST(ImpactModel, RigidModelHandWorked) {
  // V2xp = 0.5 + 0.8 (1 - 0.5) = 0.9; V2yp = 1 - 0.71 (-2 - 1) = 3.13.
  const Vec2 v2 = forward_impact(Vec2(1.0, -2.0), Vec2(0.5, 1.0), 0.0, ImpactModel::Rigid, kCoeffs);
  EXPECT_NEAR(v2.x(), 0.9, 1e-15);
  EXPECT_NEAR(v2.y(), 3.13, 1e-15);
  // A ball at rest struck by a surface at 1 m/s along its normal leaves at (1 + e_n).
  const Vec2 w = forward_impact(Vec2::Zero(), Vec2(0.0, 1.0), 0.0, ImpactModel::Rigid, kCoeffs);
  EXPECT_NEAR(w.y(), 1.71, 1e-15);
}

TEST(ImpactModel, RotatedSurfaceBouncesBack) {
  // Normal (sin, cos)(pi/2) = +x; a ball moving along -x comes back at e_n times its speed.
  const Vec2 v2 =
      forward_impact(Vec2(-2.0, 0.0), Vec2::Zero(), kPi / 2, ImpactModel::Thesis, kCoeffs);
  EXPECT_NEAR(v2.x(), 1.42, 1e-14);
  EXPECT_NEAR(v2.y(), 0.0, 1e-14);
  EXPECT_TRUE(ball_arrives(Vec2(-2.0, 0.0), Vec2::Zero(), kPi / 2));
  EXPECT_FALSE(ball_arrives(Vec2(2.0, 0.0), Vec2::Zero(), kPi / 2));
}

TEST(ImpactModel, ModelsAgreeForStaticAndDifferByVrForDynamic) {
  test::Rng rng(11);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 v1 = rng.vec(-5, 5);
    const double phi = rng.uniform(0, 2 * kPi);
    const Vec2 a = forward_impact(v1, Vec2::Zero(), phi, ImpactModel::Thesis, kCoeffs);
    const Vec2 b = forward_impact(v1, Vec2::Zero(), phi, ImpactModel::Rigid, kCoeffs);
    EXPECT_NEAR((a - b).norm(), 0.0, 1e-12);
    // With a robot velocity along the normal only, docs/design.md §4: they differ by exactly Vr_yp.
    const double vn = rng.uniform(-3, 3);
    const Vec2 vr = from_push_frame(Vec2(0.0, vn), phi);
    const Vec2 ta = to_push_frame(forward_impact(v1, vr, phi, ImpactModel::Thesis, kCoeffs), phi);
    const Vec2 tb = to_push_frame(forward_impact(v1, vr, phi, ImpactModel::Rigid, kCoeffs), phi);
    EXPECT_NEAR(tb.y() - ta.y(), vn, 1e-12);
    EXPECT_NEAR(tb.x() - ta.x(), 0.0, 1e-12);
  }
}

TEST(ImpactModel, RigidNeverGainsRelativeSpeed) {
  test::Rng rng(12);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 v1 = rng.vec(-5, 5), vr = rng.vec(-3, 3);
    const double phi = rng.uniform(0, 2 * kPi);
    const Vec2 v2 = forward_impact(v1, vr, phi, ImpactModel::Rigid, kCoeffs);
    EXPECT_LE((v2 - vr).norm(), (v1 - vr).norm() + 1e-12);
  }
}

}  // namespace
}  // namespace mslsim::strategy
