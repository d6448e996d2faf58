// Newton fixed point plus eigenvalues from a guess 1e-2 away from the gait.

#include <benchmark/benchmark.h>

#include "builtin_models.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/stability.hpp"

namespace {

void BM_NewtonFixedPointAndEigenvalues(benchmark::State& state) {
  const auto model = gaitcycle::walkers::builtin_registry().create("simplest");
  const Eigen::VectorXd p = Eigen::VectorXd::Constant(1, 0.009);
  Eigen::VectorXd guess(4);
  guess << 0.20031090055 + 1e-2, 0.40062180110 + 2e-2, -0.19983247301 - 1e-2, -0.01582299995;
  const gaitcycle::NewtonOptions newton;
  const gaitcycle::IntegratorOptions integrator;
  for (auto _ : state) {
    const auto fp = gaitcycle::find_fixed_point_newton(*model, guess, p, newton, integrator);
    if (!fp.converged()) state.SkipWithError(fp.message.c_str());
    const auto s = gaitcycle::analyze_stability(*model, fp.x, p, fp.dP_dx);
    benchmark::DoNotOptimize(s.max_abs_multiplier);
  }
}
BENCHMARK(BM_NewtonFixedPointAndEigenvalues)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
