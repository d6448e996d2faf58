// The global search for every period-one gait of the simplest walker, per algorithm and
// slope, with the number of gaits found (2 expected at every slope here) as a counter; the
// multistart on 1 and 2 threads (the starts run on SearchOptions::threads), the others on 1.

#include <benchmark/benchmark.h>

#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/walkers/builtin_models.hpp"

namespace {

void BM_FindAllGaits(benchmark::State& state) {
  const auto model = gaitcycle::walkers::builtin_registry().create("simplest");
  const double slopes[] = {0.004, 0.009, 0.015};
  const Eigen::VectorXd p = Eigen::VectorXd::Constant(1, slopes[state.range(1)]);
  gaitcycle::SearchOptions options;
  options.algorithm = static_cast<gaitcycle::SearchAlgorithm>(state.range(0));
  options.threads = static_cast<int>(state.range(2));
  double found = 0, evaluations = 0;
  for (auto _ : state) {
    const auto r = gaitcycle::find_all_gaits(*model, p, options, {}, {});
    found = static_cast<double>(r.gaits.size());
    evaluations = r.map_evaluations;
  }
  state.counters["gaits_found"] = found;
  state.counters["step_evaluations"] = evaluations;
  state.SetLabel(std::string(gaitcycle::to_string(options.algorithm)) + " slope " +
                 std::to_string(slopes[state.range(1)]).substr(0, 5));
}
BENCHMARK(BM_FindAllGaits)
    ->ArgsProduct({{0, 1}, {0, 1, 2}, {1, 2}})
    ->ArgsProduct({{2, 3}, {0, 1, 2}, {1}})
    ->ArgNames({"algorithm", "slope", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
