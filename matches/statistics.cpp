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
    const double term = std::lgamma(static_cast<double>(n) + 1) - std::lgamma(static_cast<double>(i) + 1) -
                        std::lgamma(static_cast<double>(n - i) + 1) + log_half_n;
    const double hi = std::max(log_sum, term);
    log_sum = hi + std::log(std::exp(log_sum - hi) + std::exp(term - hi));
  }
  return std::min(1.0, 2.0 * std::exp(log_sum));
}

Interval paired_difference_interval(std::int64_t both, std::int64_t a_only, std::int64_t b_only, std::int64_t neither) {
  const std::int64_t n = both + a_only + b_only + neither;
  if (n <= 0) return {-1.0, 1.0};
  const double nn = static_cast<double>(n);
  const double p1 = static_cast<double>(both + a_only) / nn, p2 = static_cast<double>(both + b_only) / nn;
  const Interval w1 = wilson_interval(both + a_only, n), w2 = wilson_interval(both + b_only, n);
  // The correlation of the two outcomes, its numerator shrunk by n / 2 towards 0 when positive
  // (Newcombe's continuity adjustment of phi); 0 when a margin is empty.
  const double margins = static_cast<double>(both + a_only) * static_cast<double>(b_only + neither) *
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
