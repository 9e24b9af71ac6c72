// Statistics of the corner benchmark (docs/design.md §5, mslsim.corners/1): Wilson score intervals
// of success rates, the exact two-sided McNemar test of paired outcomes, and Newcombe's interval of
// a paired difference; and of the tournament's pairings (mslsim.tournament/1): Student's t interval
// of a mean.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace mslsim {

struct Interval {
  double lo = 0.0;
  double hi = 1.0;
};

// Wilson score interval of k successes in n trials at 95% (z = 1.96); n = 0 gives [0, 1].
Interval wilson_interval(std::int64_t successes, std::int64_t trials);

// Exact two-sided McNemar p-value from the discordant pair counts (a only, b only): the
// binomial test of min(b, c) against Binomial(b + c, 1/2), doubled and capped at 1.
double mcnemar_exact_p(std::int64_t a_only, std::int64_t b_only);

// Newcombe's interval (1998, method 10, the "square-and-add" of two Wilson intervals with the
// correlation of paired data) at 95% for the difference of two paired success rates,
// (a_only - b_only) / n: `both`, `a_only`, `b_only`, `neither` are the four cells of the paired
// table. n = 0 gives [-1, 1].
Interval paired_difference_interval(std::int64_t both, std::int64_t a_only, std::int64_t b_only,
                                    std::int64_t neither);

// The four cells of a paired table: two plays' successes over the same episodes, one add() an
// episode; its McNemar p, its difference of rates (a - b) / n and Newcombe's interval of it.
struct PairedTable {
  std::int64_t both = 0, a_only = 0, b_only = 0, neither = 0;
  void add(bool a, bool b) { (a && b ? both : a ? a_only : b ? b_only : neither) += 1; }
  std::int64_t n() const { return both + a_only + b_only + neither; }
  double mcnemar_p() const { return mcnemar_exact_p(a_only, b_only); }
  double difference() const {
    return n() ? static_cast<double>(a_only - b_only) / static_cast<double>(n()) : 0.0;
  }
  Interval difference_ci95() const {
    return paired_difference_interval(both, a_only, b_only, neither);
  }
};

// The two-sided 95% quantile of Student's t with df >= 1 degrees of freedom (t_{0.975, df}):
// 12.706 for df = 1, 2.228 for df = 10, 1.960 as df grows. From the regularized incomplete
// beta function, P(|T| > t) = I_{df / (df + t^2)}(df / 2, 1 / 2), solved by bisection.
double student_t_975(double df);

// The mean of the values with its 95% t interval (mean -+ t_{0.975, n-1} s / sqrt(n)); no
// interval (nullopt) for fewer than two values.
struct MeanInterval {
  double mean = 0.0;
  std::optional<Interval> ci;
};
MeanInterval mean_t_interval(const std::vector<double>& values);

double mean(const std::vector<double>& values);  // 0 when empty
double median(std::vector<double> values);       // 0 when empty

// The logistic function 1 / (1 + e^-x), in the form that cannot overflow for either sign of x.
inline double sigmoid(double x) {
  return x >= 0.0 ? 1.0 / (1.0 + std::exp(-x)) : std::exp(x) / (1.0 + std::exp(x));
}

}  // namespace mslsim
