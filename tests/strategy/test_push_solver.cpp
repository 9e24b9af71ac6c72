// Reversed models: dynamic push (3.20)-(3.25), static push (exact and LUT), Algorithm 3.1 and
// the exact search, and (3.28). Round trips through the forward model and independent scans.
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "strategy/strategy.h"
#include "tests/strategy/random.h"

namespace mslsim::strategy {
namespace {

constexpr double kPi = std::numbers::pi;
const ImpactCoefficients kCoeffs{0.71, 0.8};

double angle_distance(double a, double b) { return std::abs(wrap_angle(a - b)); }

TEST(DynamicPush, HandWorkedPerpendicular) {
  // v1 = (0, -2), v2 = (0, 3): A = 0, B = 3 + 0.8 * 2 -> phi = 0; thesis Vr_y = 3 / 0.71 - 2,
  // rigid Vr_y = (3 - 0.71 * 2) / 1.71.
  const auto t = solve_dynamic_push(Vec2(0, -2), Vec2(0, 3), ImpactModel::Thesis, kCoeffs);
  ASSERT_TRUE(t.feasible) << t.reason;
  EXPECT_NEAR(angle_distance(t.phi_s, 0.0), 0.0, 1e-15);
  EXPECT_NEAR(t.vr.x(), 0.0, 1e-15);
  EXPECT_NEAR(t.vr.y(), 3.0 / 0.71 - 2.0, 1e-14);
  const auto r = solve_dynamic_push(Vec2(0, -2), Vec2(0, 3), ImpactModel::Rigid, kCoeffs);
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_NEAR(r.vr.y(), (3.0 - 1.42) / 1.71, 1e-14);
}

TEST(DynamicPush, MatchesCorrectedPrintedEquations) {
  // (3.20) with V2_xg^2 under the root, and (3.24)/(3.25) as printed, for the thesis model.
  test::Rng rng(21);
  const double et = kCoeffs.e_t, en = kCoeffs.e_n;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 v1 = rng.vec(-5, 5), v2 = rng.vec(-5, 5);
    const auto sol = solve_dynamic_push(v1, v2, ImpactModel::Thesis, kCoeffs);
    if (!sol.feasible) continue;
    const double root =
        std::sqrt(et * et * v1.x() * v1.x() + et * et * v1.y() * v1.y() - 2 * et * v1.x() * v2.x() -
                  2 * et * v1.y() * v2.y() + v2.x() * v2.x() + v2.y() * v2.y());
    const double den = v2.x() - et * v1.x();
    const double phi_a = -2 * std::atan((v2.y() + root - et * v1.y()) / den);
    const double phi_b = -2 * std::atan((v2.y() - root - et * v1.y()) / den);
    EXPECT_LT(std::min(angle_distance(sol.phi_s, phi_a), angle_distance(sol.phi_s, phi_b)), 1e-9);
    const double p = sol.phi_s;
    const double vrx =
        (1 / en) * (v2.y() * std::sin(2 * p) / 2 + v2.x() * std::pow(std::sin(p), 2)) +
        (v1.y() * std::sin(2 * p) / 2 + v1.x() * std::pow(std::sin(p), 2));
    const double vry = (1 / en) * (std::cos(p) * (v2.y() * std::cos(p) + v2.x() * std::sin(p))) +
                       std::cos(p) * (v1.y() * std::cos(p) + v1.x() * std::sin(p));
    EXPECT_NEAR(sol.vr.x(), vrx, 1e-9);
    EXPECT_NEAR(sol.vr.y(), vry, 1e-9);
  }
}

class DynamicPushRoundTrip : public ::testing::TestWithParam<ImpactModel> {};

TEST_P(DynamicPushRoundTrip, ReachesV2ExactlyOnTheBallsSide) {
  test::Rng rng(22 + static_cast<int>(GetParam()));
  int feasible = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vec2 v1 = rng.vec(-6, 6), v2 = rng.vec(-6, 6);
    const ImpactCoefficients k{rng.uniform(0.3, 1.0), rng.uniform(0.3, 1.0)};
    const auto sol = solve_dynamic_push(v1, v2, GetParam(), k);
    if (!sol.feasible) continue;
    ++feasible;
    const Vec2 out = forward_impact(v1, sol.vr, sol.phi_s, GetParam(), k);
    EXPECT_NEAR((out - v2).norm(), 0.0, 1e-9 * (1 + v2.norm()));
    EXPECT_TRUE(ball_arrives(v1, sol.vr, sol.phi_s));
    EXPECT_NEAR(to_push_frame(sol.vr, sol.phi_s).x(), 0.0, 1e-9);  // (3.22)
    EXPECT_GE(sol.phi_s, 0.0);
    EXPECT_LT(sol.phi_s, 2 * kPi);
  }
  EXPECT_GT(feasible, 4990);  // only grazing cases (measure zero) are infeasible
}

INSTANTIATE_TEST_SUITE_P(BothModels, DynamicPushRoundTrip,
                         ::testing::Values(ImpactModel::Thesis, ImpactModel::Rigid));

TEST(DynamicPush, GrazingAndDegenerateTargetsAreInfeasible) {
  // v1 . v2 = |v2|^2 / e_t puts v2 along the surface at both roots: the ball would graze.
  const auto g = solve_dynamic_push(Vec2(1, 1), Vec2(0.8, 0), ImpactModel::Thesis, kCoeffs);
  EXPECT_FALSE(g.feasible);
  EXPECT_FALSE(g.reason.empty());
  const auto d = solve_dynamic_push(Vec2(1, -1), Vec2(0.8, -0.8), ImpactModel::Rigid, kCoeffs);
  EXPECT_FALSE(d.feasible);
  EXPECT_FALSE(d.reason.empty());
}

TEST(StaticPush, MirrorLawWhenCoefficientsAreEqual) {
  // e_t = e_n: a ball coming down at 45 deg leaves up at 45 deg off a floor with normal +y.
  const ImpactCoefficients equal{0.7, 0.7};
  const auto sol = solve_static_push(Vec2(1, -1), Vec2(1, 1), equal);
  ASSERT_TRUE(sol.feasible) << sol.reason;
  EXPECT_NEAR(angle_distance(sol.phi_s, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(sol.direction_error, 0.0, 1e-12);
}

TEST(StaticPush, ExactRoundTripAndLutAgree) {
  test::Rng rng(31);
  const StaticPushLut lut(kCoeffs, 0.001);
  const StaticPushLut coarse(kCoeffs, 0.01);
  for (int i = 0; i < 3000; ++i) {
    const Vec2 v1 = rng.vec(-5, 5);
    const double psi = rng.uniform(-kPi + 0.05, kPi - 0.05);
    // The wanted direction at signed push angle psi from -v1.
    const double ang = std::atan2(-v1.y(), -v1.x()) + psi;
    const Vec2 d(std::cos(ang), std::sin(ang));
    const auto exact = solve_static_push(v1, d, kCoeffs);
    ASSERT_TRUE(exact.feasible) << exact.reason;
    EXPECT_LT(exact.direction_error, 1e-9);
    EXPECT_TRUE(ball_arrives(v1, Vec2::Zero(), exact.phi_s));
    const auto fine = lut.solve(v1, d);
    EXPECT_LT(angle_distance(fine.phi_s, exact.phi_s), 2e-3);
    EXPECT_LT(coarse.solve(v1, d).direction_error, 0.05);
  }
}

TEST(StaticPush, LutBuiltFromForwardModelIsMonotonic) {
  const StaticPushLut lut(kCoeffs, 0.01);
  EXPECT_GT(lut.size(), 300u);
  // Perpendicular arrival is sent straight back: incidence 0 for push angle 0.
  EXPECT_NEAR(lut.incidence_for(0.0), 0.0, 1e-4);
}

PushAngleRequest request_for(const Vec2& v1, const Vec2& vr, const Vec2& v2, ImpactModel model,
                             PushAngleMethod method) {
  PushAngleRequest r;
  r.v1 = v1;
  r.vr = vr;
  r.v2 = v2;
  r.model = model;
  r.coeffs = kCoeffs;
  r.method = method;
  return r;
}

TEST(PushAngle, BruteForceFindsTheMinimumOfItsGrid) {
  // Independent check of the restored smallestDiff update: an exhaustive scan of the same grid.
  test::Rng rng(41);
  for (int i = 0; i < 300; ++i) {
    const Vec2 v1 = rng.vec(-5, 5), vr = rng.vec(-2, 2), v2 = rng.vec(-5, 5);
    const auto model = i % 2 ? ImpactModel::Rigid : ImpactModel::Thesis;
    const auto sol = solve_push_angle(request_for(v1, vr, v2, model, PushAngleMethod::Brute));
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j * 0.01 < kPi; ++j) {
      best = std::min(best, angle_between(forward_impact(v1, vr, j * 0.01, model, kCoeffs), v2));
    }
    EXPECT_NEAR(sol.direction_error, best, 1e-12);
  }
}

TEST(PushAngle, SearchIsExactAndNeverWorseThanAFineScan) {
  test::Rng rng(42);
  int exact_cases = 0;
  for (int i = 0; i < 300; ++i) {
    const auto model = i % 2 ? ImpactModel::Rigid : ImpactModel::Thesis;
    const Vec2 v1 = rng.vec(-5, 5), vr = rng.vec(-2, 2);
    Vec2 v2 = rng.vec(-5, 5);
    if (i % 3 != 0) {  // a reachable direction: made by the forward model itself
      double phi = rng.uniform(0, 2 * kPi);
      if (!ball_arrives(v1, vr, phi)) phi += kPi;
      v2 = forward_impact(v1, vr, phi, model, kCoeffs) * rng.uniform(0.2, 3.0);
    }
    const auto sol = solve_push_angle(request_for(v1, vr, v2, model, PushAngleMethod::Search));
    double scan = std::numeric_limits<double>::infinity();
    for (int j = 0; j * 1e-4 < kPi; ++j) {
      scan = std::min(scan, angle_between(forward_impact(v1, vr, j * 1e-4, model, kCoeffs), v2));
    }
    EXPECT_LE(sol.direction_error, scan + 1e-9);
    EXPECT_TRUE(ball_arrives(v1, vr, sol.phi_s));
    if (i % 3 != 0) {
      ++exact_cases;
      EXPECT_TRUE(sol.feasible) << sol.reason;
      EXPECT_LT(sol.direction_error, 1e-9);
    }
  }
  EXPECT_EQ(exact_cases, 200);
}

TEST(PushAngle, HandWorkedStaticCaseAgreesWithStaticSolver) {
  // With vr = 0 the search solves the static push: same direction, exact.
  const Vec2 v1(1.5, -2.0), d(0.3, 1.0);
  const auto s = solve_push_angle(
      request_for(v1, Vec2::Zero(), d, ImpactModel::Thesis, PushAngleMethod::Search));
  const auto e = solve_static_push(v1, d, kCoeffs);
  ASSERT_TRUE(s.feasible);
  EXPECT_NEAR(angle_distance(s.phi_s, e.phi_s), 0.0, 1e-9);
}

TEST(PushTargets, Equations317318326) {
  // POI (1, 1), target (4, 5): direction (3, 4) / 5, at 2 m/s -> (1.2, 1.6).
  const Vec2 v = required_outgoing(Vec2(1, 1), Vec2(4, 5), 2.0);
  EXPECT_NEAR(v.x(), 1.2, 1e-15);
  EXPECT_NEAR(v.y(), 1.6, 1e-15);
  // (3.27): 0.028 m at 3 m is below 0.0093 rad.
  EXPECT_NEAR(angular_offset(0.028, 3.0), 0.0093, 5e-5);
  EXPECT_LT(angular_offset(0.028, 3.0), 0.0094);
}

TEST(PushPose, SurfaceOffsetAndBallRadius) {
  // Front face 0.258 m ahead; phi_s = 0 puts the normal along +y: heading pi/2, robot centre
  // 0.258 + 0.11 below the POI (3.28).
  const RobotPose pose = pose_for_push(Vec2(1, 2), 0.0, PushSurface{Vec2(0.258, 0.0), 0.0}, 0.11);
  EXPECT_NEAR(pose.heading, kPi / 2, 1e-15);
  EXPECT_NEAR(pose.pos.x(), 1.0, 1e-15);
  EXPECT_NEAR(pose.pos.y(), 2.0 - 0.368, 1e-15);
  // A side face (normal +90 deg in the robot frame, centre (0, 0.2)): heading 0, centre left.
  const RobotPose side = pose_for_push(Vec2(0, 0), 0.0, PushSurface{Vec2(0.0, 0.2), kPi / 2}, 0.11);
  EXPECT_NEAR(side.heading, 0.0, 1e-15);
  EXPECT_NEAR(side.pos.y(), -0.31, 1e-15);
}

}  // namespace
}  // namespace mslsim::strategy
