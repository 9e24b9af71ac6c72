// `mslsim bench --only strategy` (docs/design.md §5, mslsim.bench/1): the mu-field over the field
// and on a line, the push solvers and the planners, each against a baseline measured here (the
// naive mu-field loop, Algorithm 3.1). Wall-clock time is used here and only here.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "strategy/bench_scenes.h"
#include "strategy/strategy.h"
#include "tools/bench.h"

namespace mslsim::tools {
namespace {

namespace st = mslsim::strategy;

// Wall time of one call of `body`: the fastest of five batches, each repeated for a fifth of
// min_time_s (at least once), so that a batch preempted by other processes does not count.
template <class F>
double mean_seconds(double min_time_s, F&& body) {
  using clock = std::chrono::steady_clock;
  double best = 1e300;
  for (int batch = 0; batch < 5; ++batch) {
    long calls = 0;
    const auto start = clock::now();
    double elapsed = 0.0;
    do {
      body();
      ++calls;
      elapsed = std::chrono::duration<double>(clock::now() - start).count();
    } while (elapsed < min_time_s / 5.0);
    best = std::min(best, elapsed / static_cast<double>(calls));
  }
  return best;
}

volatile double g_sink = 0.0;

// The naive evaluation: every bell at every cell (docs/design.md §6's naive baseline).
Eigen::ArrayXXd naive_grid(const st::MuField& field, const st::FieldGrid& grid) {
  Eigen::ArrayXXd v = Eigen::ArrayXXd::Zero(grid.nx, grid.ny);
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i)
      for (const auto& f : field.sub_fields) v(i, j) += st::mu_value(f, grid.cell(i, j));
  return v;
}

}  // namespace

nlohmann::json bench_strategy(const BenchOptions& o) {
  const double t = o.min_time_s;
  nlohmann::json r;

  const st::FieldGrid grid = st::bench::field_grid();
  const st::MuField bells = st::bench::twelve_bells(o.seed);
  const double grid_s =
      mean_seconds(t, [&] { g_sink = g_sink + st::evaluate_grid(bells, grid)(7, 9); });
  const double naive_s = mean_seconds(t, [&] { g_sink = g_sink + naive_grid(bells, grid)(7, 9); });
  r["mufield_grid_cells"] = grid.nx * grid.ny;
  r["mufield_grid_sub_fields"] = bells.sub_fields.size();
  r["mufield_grid_us"] = grid_s * 1e6;
  r["mufield_grid_naive_us"] = naive_s * 1e6;
  r["mufield_grid_speedup"] = naive_s / grid_s;
  const auto line = st::line_points(st::Vec2(-3, 1), st::Vec2(0, 9), 100);
  r["mufield_line_points"] = line.size();
  r["mufield_line_us"] =
      1e6 * mean_seconds(t, [&] { g_sink = g_sink + st::evaluate_points(bells, line)(3); });

  const int n = o.quick ? 200 : 2000;
  const auto brute_cases = st::bench::push_angle_cases(o.seed, n, st::PushAngleMethod::Brute);
  const auto search_cases = st::bench::push_angle_cases(o.seed, n, st::PushAngleMethod::Search);
  double brute_err = 0.0, search_err = 0.0;
  for (int i = 0; i < n; ++i) {
    brute_err = std::max(brute_err, st::solve_push_angle(brute_cases[i]).direction_error);
    search_err = std::max(search_err, st::solve_push_angle(search_cases[i]).direction_error);
  }
  std::size_t k = 0;
  const double brute_s =
      mean_seconds(t, [&] { g_sink = g_sink + st::solve_push_angle(brute_cases[k++ % n]).phi_s; });
  k = 0;
  const double search_s =
      mean_seconds(t, [&] { g_sink = g_sink + st::solve_push_angle(search_cases[k++ % n]).phi_s; });
  r["push_angle_cases"] = n;
  r["push_angle_brute_step_rad"] = 0.01;
  r["push_angle_brute_us"] = brute_s * 1e6;
  r["push_angle_search_us"] = search_s * 1e6;
  r["push_angle_speedup"] = brute_s / search_s;
  r["push_angle_brute_max_error_rad"] = brute_err;
  r["push_angle_search_max_error_rad"] = search_err;
  r["push_angle_accuracy_ratio"] = brute_err / std::max(search_err, 1e-300);

  const auto dyn = st::bench::dynamic_cases(o.seed, 1024);
  const st::ImpactCoefficients coeffs;
  k = 0;
  r["reversed_dynamic_ns"] =
      1e9 * mean_seconds(t, [&] {
        const auto& c = dyn[k++ % dyn.size()];
        g_sink = g_sink + st::solve_dynamic_push(c.v1, c.v2, c.model, coeffs).phi_s;
      });
  k = 0;
  r["reversed_static_ns"] = 1e9 * mean_seconds(t, [&] {
                              const auto& c = dyn[k++ % dyn.size()];
                              g_sink = g_sink + st::solve_static_push(c.v1, c.v2, coeffs).phi_s;
                            });
  k = 0;
  r["forward_impact_ns"] = 1e9 * mean_seconds(t, [&] {
                             const auto& c = dyn[k++ % dyn.size()];
                             g_sink =
                                 g_sink + st::forward_impact(c.v1, c.v2, 0.3, c.model, coeffs).x();
                           });

  const int m = o.quick ? 20 : 200;
  const auto fastest = st::bench::trajectory_cases(o.seed, m, false);
  const auto timed = st::bench::trajectory_cases(o.seed + 1, m, true);
  k = 0;
  r["planner_fastest_us"] = 1e6 * mean_seconds(t, [&] {
                              g_sink = g_sink + st::plan_trajectory(fastest[k++ % m]).duration;
                            });
  k = 0;
  r["planner_timed_us"] = 1e6 * mean_seconds(t, [&] {
                            g_sink = g_sink + st::plan_trajectory(timed[k++ % m]).duration;
                          });
  k = 0;
  r["planner_min_time_1d_ns"] =
      1e9 * mean_seconds(t, [&] {
        const auto& c = fastest[k++ % m];
        g_sink = g_sink + st::min_time_1d(c.from.pos.x(), c.from.vel.x(), c.to.pos.x(),
                                          c.to.vel.x(), {c.vmax, c.amax});
      });
  int feasible = 0;
  for (const auto& c : timed) feasible += st::plan_trajectory(c).feasible ? 1 : 0;
  r["planner_timed_feasible_fraction"] = static_cast<double>(feasible) / m;
  return r;
}

}  // namespace mslsim::tools
