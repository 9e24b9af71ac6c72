// Statistics of the corner benchmark (DESIGN §5, mslsim.corners/1): Wilson score intervals of
// success rates, the exact two-sided McNemar test of paired outcomes, and Newcombe's interval
// of a paired difference.
#pragma once

#include <array>
#include <cstdint>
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
Interval paired_difference_interval(std::int64_t both, std::int64_t a_only, std::int64_t b_only, std::int64_t neither);

double mean(const std::vector<double>& values);    // 0 when empty
double median(std::vector<double> values);         // 0 when empty

}  // namespace mslsim
