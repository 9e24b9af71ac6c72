// Mu-fields (§2.2.4) and their evaluation over the field grid and point lists (§3.3.1.1).
// Gaussian bells are separable, exp(-dx^2/2s^2) exp(-dy^2/2s^2), so a bell over the grid is one
// rank-1 update of two short vectors (docs/design.md §6; `mslsim bench --only strategy` measures
// it).
#include <algorithm>
#include <cmath>

#include "strategy/strategy.h"

namespace mslsim::strategy {
namespace {

// 1 up to r0, linear to 0 at r1: the fuzzy "close to" of §2.2.4.
double ramp_down(double d, double r0, double r1) {
  if (d <= r0) return 1.0;
  if (d >= r1) return 0.0;
  return (r1 - d) / (r1 - r0);
}

// The squared distance from p to the segment a-b; its root is the distance (Eigen's norm is
// the root of the same squared norm).
double segment_distance_sq(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).squaredNorm();
}

// Squared distances this far beyond a bound (relative) have roots beyond it whatever the
// rounding (~1e-16): the comparisons below skip the root there and take it only near a bound.
constexpr double kSquaredAbove = 1.0 + 1e-9, kSquaredBelow = 1.0 - 1e-9;

// ramp_down(sqrt(d2), r0, r1), the root taken only on the ramp itself.
double ramp_down_sq(double d2, double r0, double r1) {
  if (0.0 <= r0 && r0 < r1) {
    if (d2 > r1 * r1 * kSquaredAbove) return 0.0;
    if (d2 < r0 * r0 * kSquaredBelow) return 1.0;
  }
  return ramp_down(std::sqrt(d2), r0, r1);
}

// sqrt(d2) <= r, the root taken only near r.
bool within_sq(double d2, double r) {
  if (r > 0.0) {
    if (d2 > r * r * kSquaredAbove) return false;
    if (d2 < r * r * kSquaredBelow) return true;
  }
  return std::sqrt(d2) <= r;
}

bool segment_blocked(const Vec2& p, const Vec2& q, const std::vector<Circle>& blockers) {
  // A blocker whose centre lies beyond the segment's bounding box grown by its radius (and a
  // margin far above the rounding) is farther than its radius from the segment: not looked at.
  constexpr double kBoxMargin = 1e-9;  // m
  const double x_lo = std::min(p.x(), q.x()) - kBoxMargin,
               x_hi = std::max(p.x(), q.x()) + kBoxMargin;
  const double y_lo = std::min(p.y(), q.y()) - kBoxMargin,
               y_hi = std::max(p.y(), q.y()) + kBoxMargin;
  for (const Circle& c : blockers) {
    const double r = c.radius;
    if (r >= 0.0 && (c.centre.x() < x_lo - r || c.centre.x() > x_hi + r ||
                     c.centre.y() < y_lo - r || c.centre.y() > y_hi + r))
      continue;
    if (within_sq(segment_distance_sq(c.centre, p, q), r)) return true;
  }
  return false;
}

double rectangle_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
  const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
  return std::hypot(dx, dy);
}

}  // namespace

double mu_value(const MuFunction& f, const Vec2& p) {
  switch (f.kind) {
    case MuKind::GaussianBell:
      return f.beta * std::exp(-(p - f.a).squaredNorm() / (2.0 * f.sigma * f.sigma));
    case MuKind::RampNear: return f.beta * ramp_down_sq((p - f.a).squaredNorm(), f.r0, f.r1);
    case MuKind::RampFar: return f.beta * (1.0 - ramp_down_sq((p - f.a).squaredNorm(), f.r0, f.r1));
    case MuKind::LineDistance:
      return f.beta * ramp_down_sq(segment_distance_sq(p, f.a, f.b), f.r0, f.r1);
    case MuKind::LineOfSight: return segment_blocked(p, f.a, f.blockers) ? 0.0 : f.beta;
    case MuKind::Region: {
      const double d = rectangle_distance(p, f.a, f.b);
      if (d <= 0.0) return f.beta;
      return f.r0 > 0.0 ? f.beta * ramp_down(d, 0.0, f.r0) : 0.0;
    }
  }
  return 0.0;
}

Vec2 FieldGrid::cell(int i, int j) const {
  return {x_min + (i + 0.5) * (x_max - x_min) / nx, y_min + (j + 0.5) * (y_max - y_min) / ny};
}

Eigen::ArrayXXd evaluate_grid(const MuField& field, const FieldGrid& grid) {
  Eigen::ArrayXXd values = Eigen::ArrayXXd::Zero(grid.nx, grid.ny);
  const double hx = (grid.x_max - grid.x_min) / grid.nx, hy = (grid.y_max - grid.y_min) / grid.ny;
  const Eigen::ArrayXd xs =
      grid.x_min + hx * (Eigen::ArrayXd::LinSpaced(grid.nx, 0, grid.nx - 1) + 0.5);
  const Eigen::ArrayXd ys =
      grid.y_min + hy * (Eigen::ArrayXd::LinSpaced(grid.ny, 0, grid.ny - 1) + 0.5);
  // All bells at once: values += Gx * Gy^T with one column per bell (beta folded into Gx),
  // a single small matrix product instead of one pass over the grid per bell.
  const auto bells =
      std::count_if(field.sub_fields.begin(), field.sub_fields.end(),
                    [](const MuFunction& f) { return f.kind == MuKind::GaussianBell; });
  if (bells > 0) {
    Eigen::MatrixXd gx(grid.nx, bells), gy(grid.ny, bells);
    Eigen::Index b = 0;
    for (const MuFunction& f : field.sub_fields) {
      if (f.kind != MuKind::GaussianBell) continue;
      const double k = -1.0 / (2.0 * f.sigma * f.sigma);
      gx.col(b) = (f.beta * ((xs - f.a.x()).square() * k).exp()).matrix();
      gy.col(b) = ((ys - f.a.y()).square() * k).exp().matrix();
      ++b;
    }
    values.matrix().noalias() += gx * gy.transpose();
  }
  // The other sub-fields cell by cell, with the kind chosen once per sub-field (the same
  // expressions as mu_value, so the same values).
  const auto add_cells = [&](auto&& value) {
    for (int j = 0; j < grid.ny; ++j) {
      for (int i = 0; i < grid.nx; ++i) values(i, j) += value(Vec2(xs(i), ys(j)));
    }
  };
  for (const MuFunction& f : field.sub_fields) {
    switch (f.kind) {
      case MuKind::GaussianBell: break;
      case MuKind::RampNear:
        add_cells([&](const Vec2& p) {
          return f.beta * ramp_down_sq((p - f.a).squaredNorm(), f.r0, f.r1);
        });
        break;
      case MuKind::RampFar:
        add_cells([&](const Vec2& p) {
          return f.beta * (1.0 - ramp_down_sq((p - f.a).squaredNorm(), f.r0, f.r1));
        });
        break;
      case MuKind::LineDistance:
        add_cells([&](const Vec2& p) {
          return f.beta * ramp_down_sq(segment_distance_sq(p, f.a, f.b), f.r0, f.r1);
        });
        break;
      case MuKind::LineOfSight:
        add_cells(
            [&](const Vec2& p) { return segment_blocked(p, f.a, f.blockers) ? 0.0 : f.beta; });
        break;
      case MuKind::Region: add_cells([&](const Vec2& p) { return mu_value(f, p); }); break;
    }
  }
  return values;
}

Eigen::ArrayXd evaluate_points(const MuField& field, std::span<const Vec2> points) {
  const auto n = static_cast<Eigen::Index>(points.size());
  Eigen::ArrayXd values = Eigen::ArrayXd::Zero(n), px(n), py(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    px(k) = points[static_cast<std::size_t>(k)].x();
    py(k) = points[static_cast<std::size_t>(k)].y();
  }
  for (const MuFunction& f : field.sub_fields) {
    if (f.kind == MuKind::GaussianBell) {  // vectorised over the points
      const double c = -1.0 / (2.0 * f.sigma * f.sigma);
      values += f.beta * (((px - f.a.x()).square() + (py - f.a.y()).square()) * c).exp();
      continue;
    }
    for (Eigen::Index k = 0; k < n; ++k)
      values(k) += mu_value(f, points[static_cast<std::size_t>(k)]);
  }
  return values;
}

std::vector<Vec2> line_points(const Vec2& a, const Vec2& b, int n) {
  std::vector<Vec2> out;
  const int m = std::max(n, 2);
  for (int k = 0; k < m; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / (m - 1)));
  return out;
}

std::vector<Vec2> square_points(const Vec2& corner, const Vec2& size, int n, int m) {
  std::vector<Vec2> out;
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) {
      const double fx = n > 1 ? static_cast<double>(i) / (n - 1) : 0.5;
      const double fy = m > 1 ? static_cast<double>(j) / (m - 1) : 0.5;
      out.push_back(corner + Vec2(size.x() * fx, size.y() * fy));
    }
  }
  return out;
}

namespace {
void keep_best(std::vector<MuMaximum>& maxima, int top_n) {
  std::stable_sort(maxima.begin(), maxima.end(),
                   [](const MuMaximum& a, const MuMaximum& b) { return a.value > b.value; });
  if (top_n > 0 && maxima.size() > static_cast<std::size_t>(top_n))
    maxima.resize(static_cast<std::size_t>(top_n));
}
}  // namespace

std::vector<MuMaximum> grid_maxima(const Eigen::ArrayXXd& values, const FieldGrid& grid,
                                   int top_n) {
  std::vector<MuMaximum> out;
  const auto nx = static_cast<int>(values.rows()), ny = static_cast<int>(values.cols());
  if (top_n == 1 && nx > 0 && ny > 0) {
    // The best one only: the first cell in index order that holds the greatest value is a
    // local maximum (no neighbour is greater, none before it equal) and the sort puts it first.
    // Without a NaN, that is the same answer as the full search below.
    int bi = 0, bj = 0;
    double best = values(0, 0);
    bool no_nan = true;
    for (int j = 0; j < ny && no_nan; ++j) {
      for (int i = 0; i < nx; ++i) {
        const double v = values(i, j);
        if (std::isnan(v)) {
          no_nan = false;
          break;
        }
        if (v > best) {
          best = v;
          bi = i;
          bj = j;
        }
      }
    }
    if (no_nan) {
      out.push_back({grid.cell(bi, bj), best, bi, bj});
      return out;
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double v = values(i, j);
      bool is_max = true;
      for (int dj = -1; dj <= 1 && is_max; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          if (di == 0 && dj == 0) continue;
          const int ii = i + di, jj = j + dj;
          if (ii < 0 || jj < 0 || ii >= nx || jj >= ny) continue;
          const double w = values(ii, jj);
          // A plateau counts once, at its first cell in index order.
          const bool earlier = jj < j || (jj == j && ii < i);
          if (w > v || (earlier && w == v)) {
            is_max = false;
            break;
          }
        }
      }
      if (is_max) out.push_back({grid.cell(i, j), v, i, j});
    }
  }
  keep_best(out, top_n);
  return out;
}

std::vector<MuMaximum> line_maxima(const Eigen::ArrayXd& values, std::span<const Vec2> points,
                                   int top_n) {
  std::vector<MuMaximum> out;
  const auto n = static_cast<int>(values.size());
  for (int k = 0; k < n; ++k) {
    const double v = values(k);
    if (k > 0 && values(k - 1) >= v) continue;
    if (k + 1 < n && values(k + 1) > v) continue;
    out.push_back({points[static_cast<std::size_t>(k)], v, k, 0});
  }
  keep_best(out, top_n);
  return out;
}

}  // namespace mslsim::strategy
