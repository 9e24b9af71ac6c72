#include "matches/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mslsim {

namespace {
constexpr double kZ95 = 1.959963984540054;  // standard normal 97.5% quantile
}

Interval wilson_interval(std::int64_t k, std::int64_t n) {
  if (n <= 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2 = kZ95 * kZ95;
  const double denom = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denom;
  const double half = kZ95 / denom * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double mcnemar_exact_p(std::int64_t b, std::int64_t c) {
  const std::int64_t n = b + c;
  if (n == 0) return 1.0;
  const std::int64_t k = std::min(b, c);
  // P(X <= k) for X ~ Binomial(n, 1/2), summed in log space (0.5^n underflows for large n).
  const double log_half_n = static_cast<double>(n) * std::log(0.5);
  double log_sum = -INFINITY;
  for (std::int64_t i = 0; i <= k; ++i) {
    const double term = std::lgamma(static_cast<double>(n) + 1) -
                        std::lgamma(static_cast<double>(i) + 1) -
                        std::lgamma(static_cast<double>(n - i) + 1) + log_half_n;
    const double hi = std::max(log_sum, term);
    log_sum = hi + std::log(std::exp(log_sum - hi) + std::exp(term - hi));
  }
  return std::min(1.0, 2.0 * std::exp(log_sum));
}

Interval paired_difference_interval(std::int64_t both, std::int64_t a_only, std::int64_t b_only,
                                    std::int64_t neither) {
  const std::int64_t n = both + a_only + b_only + neither;
  if (n <= 0) return {-1.0, 1.0};
  const double nn = static_cast<double>(n);
  const double p1 = static_cast<double>(both + a_only) / nn,
               p2 = static_cast<double>(both + b_only) / nn;
  const Interval w1 = wilson_interval(both + a_only, n), w2 = wilson_interval(both + b_only, n);
  // The correlation of the two outcomes, its numerator shrunk by n / 2 towards 0 when positive
  // (Newcombe's continuity adjustment of phi); 0 when a margin is empty.
  const double margins = static_cast<double>(both + a_only) *
                         static_cast<double>(b_only + neither) *
                         static_cast<double>(both + b_only) * static_cast<double>(a_only + neither);
  double cross = static_cast<double>(both) * static_cast<double>(neither) -
                 static_cast<double>(a_only) * static_cast<double>(b_only);
  cross = cross > nn / 2.0 ? cross - nn / 2.0 : std::min(cross, 0.0);
  const double phi = margins > 0.0 ? cross / std::sqrt(margins) : 0.0;
  const double d = p1 - p2;
  const double dl1 = p1 - w1.lo, du1 = w1.hi - p1, dl2 = p2 - w2.lo, du2 = w2.hi - p2;
  const double lo = d - std::sqrt(std::max(0.0, dl1 * dl1 - 2.0 * phi * dl1 * du2 + du2 * du2));
  const double hi = d + std::sqrt(std::max(0.0, dl2 * dl2 - 2.0 * phi * dl2 * du1 + du1 * du1));
  return {std::max(-1.0, lo), std::min(1.0, hi)};
}

namespace {

// The continued fraction of the regularized incomplete beta function (modified Lentz).
double beta_continued_fraction(double a, double b, double x) {
  constexpr int kMaxTerms = 300;
  constexpr double kEpsilon = 1e-15, kTiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= kMaxTerms; ++m) {
    const double mm = static_cast<double>(m);
    for (const double num : {mm * (b - mm) * x / ((a + 2 * mm - 1) * (a + 2 * mm)),
                             -(a + mm) * (a + b + mm) * x / ((a + 2 * mm) * (a + 2 * mm + 1))}) {
      d = 1.0 + num * d;
      if (std::abs(d) < kTiny) d = kTiny;
      c = 1.0 + num / c;
      if (std::abs(c) < kTiny) c = kTiny;
      d = 1.0 / d;
      h *= d * c;
    }
    if (std::abs(d * c - 1.0) < kEpsilon) break;
  }
  return h;
}

// I_x(a, b).
double regularized_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
  return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

}  // namespace

double student_t_975(double df) {
  const auto two_sided_tail = [df](double t) {
    return regularized_beta(0.5 * df, 0.5, df / (df + t * t));
  };
  double lo = 0.0, hi = 1.0;
  while (two_sided_tail(hi) > 0.05) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (two_sided_tail(mid) > 0.05 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

MeanInterval mean_t_interval(const std::vector<double>& v) {
  MeanInterval out{mean(v), std::nullopt};
  if (v.size() < 2) return out;
  double ss = 0.0;
  for (double x : v) ss += (x - out.mean) * (x - out.mean);
  const double n = static_cast<double>(v.size());
  const double half = student_t_975(n - 1.0) * std::sqrt(ss / (n - 1.0) / n);
  out.ci = Interval{out.mean - half, out.mean + half};
  return out;
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace mslsim
