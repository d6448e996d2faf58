// Basin throughput: points per second per thread on the slice of the simplest
// walker's basin (theta_st in [0.15, 0.25], theta_st_dot in [-0.30, -0.10], K = 30,
// tolerance 1e-6, integrator 1e-10), on a coarser grid over the same slice so that one
// iteration is short. The slice's mix of outcomes (about 3% converge, after ~20 steps;
// nearly all others fall within the first step) is what sets the cost per point.

#include <benchmark/benchmark.h>

#include "gaitcycle/basin.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/walkers/builtin_models.hpp"

namespace {

void BM_BasinSlice(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const auto model = gaitcycle::walkers::builtin_registry().create("simplest");
  const Eigen::VectorXd p = Eigen::VectorXd::Constant(1, 0.009);
  Eigen::VectorXd guess(4);
  guess << 0.2, 0.4, -0.2, -0.015;
  const gaitcycle::IntegratorOptions integrator;  // the default 1e-10
  const auto gait = gaitcycle::find_fixed_point_newton(*model, guess, p, {}, integrator);
  gaitcycle::BasinSpec spec;
  spec.first = {0, 0.15, 0.25, side};
  spec.second = {2, -0.30, -0.10, side};
  gaitcycle::BasinRunOptions options;
  options.threads = threads;
  for (auto _ : state) {
    const auto run = gaitcycle::compute_basin(*model, p, gait.x, spec, integrator, options);
    benchmark::DoNotOptimize(run.points.data());
  }
  const double points = static_cast<double>(state.iterations()) * spec.point_count();
  state.SetItemsProcessed(static_cast<int64_t>(points));
  state.counters["points_per_s_per_thread"] =
      benchmark::Counter(points / threads, benchmark::Counter::kIsRate);
  state.SetLabel(std::to_string(side) + "x" + std::to_string(side) + ", " +
                 std::to_string(threads) + " thread(s)");
}
BENCHMARK(BM_BasinSlice)
    ->ArgsProduct({{100}, {1, 2}})
    ->ArgNames({"side", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
BENCHMARK_MAIN();
