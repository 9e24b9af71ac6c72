// Google Benchmark micro-benchmarks of the strategy library: the mu-field grid and
// line, the push solvers (Algorithm 3.1 against the exact search), the reversed models and the
// planners. Same scenes as `mslsim bench --only strategy` (strategy/bench_scenes.h).
#include <benchmark/benchmark.h>

#include "strategy/bench_scenes.h"
#include "strategy/strategy.h"

namespace st = mslsim::strategy;

namespace {

void BM_MuFieldGrid12Bells(benchmark::State& state) {
  const auto grid = st::bench::field_grid();
  const auto field = st::bench::twelve_bells(1);
  for (auto _ : state) benchmark::DoNotOptimize(st::evaluate_grid(field, grid));
  state.SetItemsProcessed(state.iterations() * grid.nx * grid.ny);
}
BENCHMARK(BM_MuFieldGrid12Bells)->Unit(benchmark::kMicrosecond);

void BM_MuFieldLine(benchmark::State& state) {
  const auto field = st::bench::twelve_bells(1);
  const auto line =
      st::line_points(st::Vec2(-3, 1), st::Vec2(0, 9), static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(st::evaluate_points(field, line));
}
BENCHMARK(BM_MuFieldLine)->Arg(25)->Arg(100)->Unit(benchmark::kMicrosecond);

void BM_PushAngle(benchmark::State& state, st::PushAngleMethod method) {
  const auto cases = st::bench::push_angle_cases(1, 1024, method);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(st::solve_push_angle(cases[k++ % cases.size()]));
}
BENCHMARK_CAPTURE(BM_PushAngle, brute_step_0_01, st::PushAngleMethod::Brute)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_PushAngle, search, st::PushAngleMethod::Search)->Unit(benchmark::kNanosecond);

void BM_ReversedDynamic(benchmark::State& state) {
  const auto cases = st::bench::dynamic_cases(1, 1024);
  const st::ImpactCoefficients k;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& c = cases[i++ % cases.size()];
    benchmark::DoNotOptimize(st::solve_dynamic_push(c.v1, c.v2, c.model, k));
  }
}
BENCHMARK(BM_ReversedDynamic);

void BM_ReversedStatic(benchmark::State& state) {
  const auto cases = st::bench::dynamic_cases(1, 1024);
  const st::ImpactCoefficients k;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& c = cases[i++ % cases.size()];
    benchmark::DoNotOptimize(st::solve_static_push(c.v1, c.v2, k));
  }
}
BENCHMARK(BM_ReversedStatic);

void BM_PlanTrajectory(benchmark::State& state, bool timed) {
  const auto cases = st::bench::trajectory_cases(1, 64, timed);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(st::plan_trajectory(cases[i++ % cases.size()]));
}
BENCHMARK_CAPTURE(BM_PlanTrajectory, fastest, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_PlanTrajectory, at_time, true)->Unit(benchmark::kMicrosecond);

void BM_MinTime1D(benchmark::State& state) {
  const auto cases = st::bench::trajectory_cases(1, 64, false);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& c = cases[i++ % cases.size()];
    benchmark::DoNotOptimize(st::min_time_1d(c.from.pos.x(), c.from.vel.x(), c.to.pos.x(),
                                             c.to.vel.x(), {c.vmax, c.amax}));
  }
}
BENCHMARK(BM_MinTime1D);

}  // namespace

BENCHMARK_MAIN();
