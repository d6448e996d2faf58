// Basin memory: the first block of points of grids up to each axis's limit (10^4 x 10^4 =
// 10^8 points), stopped after one block. A streamed run holds one block of results
// whatever the grid (held_bytes), and the process's peak RSS (VmHWM, reset before each
// run through /proc/self/clear_refs) stays flat from 10^4 to 10^8 points; results kept for
// the whole grid would take 16 bytes a point, 1.6 GB at the limit, before the first point.

#include <benchmark/benchmark.h>

#include <atomic>
#include <fstream>
#include <string>

#include "gaitcycle/basin.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/walkers/builtin_models.hpp"

namespace {

// The process's peak resident set since the last reset, in bytes (0 if unreadable).
double peak_rss_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return 1024.0 * std::stod(line.substr(6));  // kB
  return 0.0;
}

void reset_peak_rss() { std::ofstream("/proc/self/clear_refs") << "5"; }

void BM_BasinFirstBlock(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const auto model = gaitcycle::walkers::builtin_registry().create("simplest");
  const Eigen::VectorXd p = Eigen::VectorXd::Constant(1, 0.009);
  Eigen::VectorXd guess(4);
  guess << 0.2, 0.4, -0.2, -0.015;
  const gaitcycle::IntegratorOptions integrator;
  const auto gait = gaitcycle::find_fixed_point_newton(*model, guess, p, {}, integrator);
  gaitcycle::BasinSpec spec;  // the slice at side x side points
  spec.first = {0, 0.15, 0.25, side};
  spec.second = {2, -0.30, -0.10, side};
  gaitcycle::BasinRunOptions options;
  options.threads = 1;
  std::atomic<long> done{0};
  options.points_done = &done;
  const long block = options.block_points;
  options.should_stop = [&done, block] { return done.load(std::memory_order_relaxed) >= block; };
  double peak = 0.0, held = 0.0;
  long streamed = 0;
  for (auto _ : state) {
    done = 0;
    streamed = 0;
    reset_peak_rss();
    const auto run = gaitcycle::stream_basin(*model, p, gait.x, spec, integrator, options,
                                             [&](long, const gaitcycle::BasinPoint*, long count) {
                                               streamed += count;
                                             });
    peak = std::max(peak, peak_rss_bytes());
    held = static_cast<double>(run.points_held) * sizeof(gaitcycle::BasinPoint);
    benchmark::DoNotOptimize(streamed);
  }
  state.counters["grid_points"] = static_cast<double>(spec.point_count());
  state.counters["held_bytes"] = held;
  state.counters["peak_rss_MB"] = peak / (1 << 20);
  state.counters["points_streamed"] = static_cast<double>(streamed);
  state.SetLabel(std::to_string(side) + "x" + std::to_string(side));
}
BENCHMARK(BM_BasinFirstBlock)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(gaitcycle::BasinAxis::kMaxCount)
    ->ArgName("side")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
BENCHMARK_MAIN();
