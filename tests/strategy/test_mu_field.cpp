// Mu-fields (§2.2.4): sub-functions by hand, the separable grid against per-cell evaluation,
// and maxima against a dense scan.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "strategy/strategy.h"
#include "tests/strategy/random.h"

namespace mslsim::strategy {
namespace {

TEST(MuField, SubFunctionsHandWorked) {
  MuFunction bell{MuKind::GaussianBell, 2.0, Vec2(1, 1), Vec2::Zero(), 0.5, 0, 1, {}};
  EXPECT_NEAR(mu_value(bell, Vec2(1.5, 1)), 2.0 * std::exp(-0.25 / 0.5), 1e-15);
  MuFunction near{MuKind::RampNear, 0.8, Vec2(0, 0), Vec2::Zero(), 1, 1.0, 3.0, {}};
  EXPECT_DOUBLE_EQ(mu_value(near, Vec2(0.5, 0)), 0.8);
  EXPECT_NEAR(mu_value(near, Vec2(2, 0)), 0.4, 1e-15);
  EXPECT_DOUBLE_EQ(mu_value(near, Vec2(4, 0)), 0.0);
  MuFunction far = near;
  far.kind = MuKind::RampFar;
  EXPECT_NEAR(mu_value(far, Vec2(2.5, 0)), 0.6, 1e-15);
  MuFunction line{MuKind::LineDistance, 1.0, Vec2(0, 0), Vec2(4, 0), 1, 0.0, 2.0, {}};
  EXPECT_NEAR(mu_value(line, Vec2(2, 1)), 0.5, 1e-15);
  EXPECT_NEAR(mu_value(line, Vec2(5, 0)), 0.5, 1e-15);  // beyond the end: distance to b
  MuFunction sight{MuKind::LineOfSight,        1.0, Vec2(0, 5), Vec2::Zero(), 1, 0, 1,
                   {Circle{Vec2(0, 2.5), 0.3}}};
  EXPECT_DOUBLE_EQ(mu_value(sight, Vec2(0, 0)), 0.0);
  EXPECT_DOUBLE_EQ(mu_value(sight, Vec2(1, 0)), 1.0);
  MuFunction region{MuKind::Region, 0.5, Vec2(0, 0), Vec2(6, 9), 1, 1.0, 1, {}};
  EXPECT_DOUBLE_EQ(mu_value(region, Vec2(3, 3)), 0.5);
  EXPECT_NEAR(mu_value(region, Vec2(3, -0.5)), 0.25, 1e-15);
}

MuField random_field(test::Rng& rng, bool mixed) {
  MuField f;
  for (int k = 0; k < 12; ++k) {
    MuFunction m;
    m.kind = mixed && k % 3 == 2 ? MuKind::RampNear : MuKind::GaussianBell;
    m.beta = rng.uniform(-1, 1);
    m.a = Vec2(rng.uniform(-6, 6), rng.uniform(-9, 9));
    m.sigma = rng.uniform(0.4, 2);
    m.r0 = 0.5;
    m.r1 = 2.5;
    f.sub_fields.push_back(m);
  }
  return f;
}

TEST(MuField, GridEqualsSumOfSubFunctionsAtEveryCell) {
  test::Rng rng(71);
  const FieldGrid grid;
  for (int trial = 0; trial < 3; ++trial) {
    const MuField f = random_field(rng, trial > 0);
    const Eigen::ArrayXXd v = evaluate_grid(f, grid);
    ASSERT_EQ(v.rows(), grid.nx);
    ASSERT_EQ(v.cols(), grid.ny);
    double worst = 0.0;
    for (int j = 0; j < grid.ny; ++j) {
      for (int i = 0; i < grid.nx; ++i) {
        double sum = 0.0;
        for (const auto& m : f.sub_fields) sum += mu_value(m, grid.cell(i, j));
        worst = std::max(worst, std::abs(sum - v(i, j)));
      }
    }
    EXPECT_LT(worst, 1e-12);
  }
}

TEST(MuField, PointsAndGridAgree) {
  test::Rng rng(72);
  const MuField f = random_field(rng, true);
  const FieldGrid grid;
  const std::vector<Vec2> pts{grid.cell(3, 4), grid.cell(100, 170), grid.cell(60, 90)};
  const Eigen::ArrayXd p = evaluate_points(f, pts);
  const Eigen::ArrayXXd g = evaluate_grid(f, grid);
  EXPECT_NEAR(p(0), g(3, 4), 1e-12);
  EXPECT_NEAR(p(1), g(100, 170), 1e-12);
  EXPECT_NEAR(p(2), g(60, 90), 1e-12);
  EXPECT_EQ(line_points(Vec2(0, 0), Vec2(1, 1), 5).size(), 5u);
  EXPECT_EQ(square_points(Vec2(0, 0), Vec2(1, 1), 4, 3).size(), 12u);
}

TEST(MuField, MaximaAgainstDenseScan) {
  test::Rng rng(73);
  const FieldGrid grid;
  for (int trial = 0; trial < 20; ++trial) {
    const MuField f = random_field(rng, trial % 2 == 1);
    const Eigen::ArrayXXd v = evaluate_grid(f, grid);
    const auto top = grid_maxima(v, grid, 5);
    ASSERT_FALSE(top.empty());
    // The best local maximum is the global maximum of a dense scan by mu_value.
    double best = -1e300;
    for (int j = 0; j < grid.ny; ++j) {
      for (int i = 0; i < grid.nx; ++i) {
        double s = 0.0;
        for (const auto& m : f.sub_fields) s += mu_value(m, grid.cell(i, j));
        best = std::max(best, s);
      }
    }
    EXPECT_NEAR(top.front().value, best, 1e-12);
    for (std::size_t k = 0; k < top.size(); ++k) {
      if (k > 0) {
        EXPECT_LE(top[k].value, top[k - 1].value);
      }
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int i = top[k].i + di, j = top[k].j + dj;
          if (i < 0 || j < 0 || i >= grid.nx || j >= grid.ny) continue;
          EXPECT_LE(v(i, j), top[k].value);
        }
      }
    }
  }
}

TEST(MuField, GridOfEveryNonBellKindEqualsSubFunctions) {
  // Ramps, a line, a line of sight with blockers and a region: each cell of the grid is the sum
  // of mu_value over the sub-fields at that cell.
  test::Rng rng(74);
  const FieldGrid grid;
  for (int trial = 0; trial < 3; ++trial) {
    MuField f;
    const auto point = [&] { return Vec2(rng.uniform(-6, 6), rng.uniform(-9, 9)); };
    f.sub_fields.push_back(
        {MuKind::RampNear, rng.uniform(-1, 1), point(), Vec2::Zero(), 1, 0.5, 4.0, {}});
    f.sub_fields.push_back(
        {MuKind::RampFar, rng.uniform(-1, 1), point(), Vec2::Zero(), 1, 1.0, 3.0, {}});
    f.sub_fields.push_back(
        {MuKind::LineDistance, rng.uniform(-1, 1), point(), point(), 1, 0.3, 1.5, {}});
    f.sub_fields.push_back({MuKind::LineOfSight,
                            rng.uniform(-1, 1),
                            point(),
                            Vec2::Zero(),
                            1,
                            0,
                            1,
                            {Circle{point(), 0.3}, Circle{point(), 0.5}, Circle{point(), 0.26}}});
    f.sub_fields.push_back({MuKind::Region, rng.uniform(-1, 1), point(), point(), 1, 1.0, 1, {}});
    const Eigen::ArrayXXd v = evaluate_grid(f, grid);
    double worst = 0.0;
    for (int j = 0; j < grid.ny; ++j) {
      for (int i = 0; i < grid.nx; ++i) {
        double sum = 0.0;
        for (const auto& m : f.sub_fields) sum += mu_value(m, grid.cell(i, j));
        worst = std::max(worst, std::abs(sum - v(i, j)));
      }
    }
    EXPECT_LT(worst, 1e-12);
  }
}

TEST(MuField, RampsAndSightsBitForBitByTheirDistances) {
  // Ramps and lines of sight skip the square root where the ramp's ends decide: the values are
  // exactly those of the distance formulas, also at points placed on the ends themselves.
  const auto ramp = [](double d, double r0, double r1) {
    return d <= r0 ? 1.0 : d >= r1 ? 0.0 : (r1 - d) / (r1 - r0);
  };
  const auto seg = [](const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (p - (a + t * ab)).norm();
  };
  test::Rng rng(76);
  for (int k = 0; k < 5000; ++k) {
    const Vec2 a(rng.uniform(-6, 6), rng.uniform(-9, 9)), b(rng.uniform(-6, 6), rng.uniform(-9, 9));
    const double r0 = k % 4 == 0 ? 0.0 : rng.uniform(0.1, 2.0), r1 = r0 + rng.uniform(0.1, 3.0);
    const double beta = rng.uniform(-1, 1);
    // A random point, or one exactly at a ramp end along a random direction.
    const double ang = rng.uniform(-3.2, 3.2);
    const Vec2 p = k % 3 == 0 ? Vec2(a + (k % 2 ? r0 : r1) * Vec2(std::cos(ang), std::sin(ang)))
                              : Vec2(rng.uniform(-6, 6), rng.uniform(-9, 9));
    const MuFunction near{MuKind::RampNear, beta, a, b, 1, r0, r1, {}};
    const MuFunction far{MuKind::RampFar, beta, a, b, 1, r0, r1, {}};
    const MuFunction line{MuKind::LineDistance, beta, a, b, 1, r0, r1, {}};
    EXPECT_EQ(mu_value(near, p), beta * ramp((p - a).norm(), r0, r1)) << k;
    EXPECT_EQ(mu_value(far, p), beta * (1.0 - ramp((p - a).norm(), r0, r1))) << k;
    EXPECT_EQ(mu_value(line, p), beta * ramp(seg(p, a, b), r0, r1)) << k;
    const Circle c{Vec2(rng.uniform(-6, 6), rng.uniform(-9, 9)), rng.uniform(0.2, 0.6)};
    const MuFunction sight{MuKind::LineOfSight, beta, a, b, 1, 0, 1, {c}};
    EXPECT_EQ(mu_value(sight, p), seg(c.centre, p, a) <= c.radius ? 0.0 : beta) << k;
  }
}

TEST(MuField, BestMaximumIsTheFirstOfAllMaxima) {
  // The top-1 search answers exactly what the full list's first entry is, also on plateaus
  // (values rounded to a coarse step, so that many cells tie) and on a flat grid.
  test::Rng rng(75);
  FieldGrid grid;
  grid.nx = 30;
  grid.ny = 20;
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::ArrayXXd v = evaluate_grid(random_field(rng, trial % 2 == 1), grid);
    if (trial % 4 >= 2) v = (v * 4.0).round() / 4.0;
    if (trial == 39) v.setConstant(0.25);
    const auto all = grid_maxima(v, grid, 0);
    const auto top = grid_maxima(v, grid, 1);
    ASSERT_FALSE(all.empty());
    ASSERT_EQ(top.size(), 1u);
    EXPECT_EQ(top.front().i, all.front().i) << "trial " << trial;
    EXPECT_EQ(top.front().j, all.front().j) << "trial " << trial;
    EXPECT_EQ(top.front().value, all.front().value) << "trial " << trial;
    EXPECT_EQ(top.front().pos, all.front().pos) << "trial " << trial;
  }
}

TEST(MuField, LineMaxima) {
  const std::vector<Vec2> pts = line_points(Vec2(0, 0), Vec2(6, 0), 7);
  Eigen::ArrayXd v(7);
  v << 0.1, 0.5, 0.2, 0.2, 0.9, 0.3, 0.4;
  const auto m = line_maxima(v, pts, 0);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].i, 4);
  EXPECT_EQ(m[1].i, 1);
  EXPECT_EQ(m[2].i, 6);
  EXPECT_NEAR(m[0].pos.x(), 4.0, 1e-15);
}

}  // namespace
}  // namespace mslsim::strategy
