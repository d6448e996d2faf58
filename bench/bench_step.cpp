// One step of each model with event location (simulate_step, tolerances 1e-10), without
// and with the sensitivity matrices, and the hand-written floor of floor_step.hpp in the
// same run: `step/simplest` and `step_dPdx/simplest` (issue 16's names) are the simplest
// walker at its long gait (slope 0.009); `step/<model>`, `step_dPdx/<model>` and
// `step_dPdx_dPdp/<model>` the others. The set-up counts the model's right-hand-side
// evaluations (counter evals: flow and flow_tangent calls), outside the timed loop. After
// the results (in any --benchmark_format, and --benchmark_out as usual) the program prints
// each simplest-walker step's median CPU time over the floor's (hand-written odeint
// dopri5, std::array state), from the same run.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

#include "floor_step.hpp"
#include "gaitcycle/simulation.hpp"
#include "gaitcycle/walkers/builtin_models.hpp"

namespace {

using gaitcycle::Sensitivity;

struct Case {
  const char* model;
  Eigen::VectorXd x0, p;
};

Case make_case(int which) {
  Eigen::VectorXd x(4);
  if (which == 0) {
    x << 0.20031090055, 0.40062180110, -0.19983247301, -0.01582299995;
    return {"simplest", x, Eigen::VectorXd::Constant(1, 0.009)};
  }
  if (which == 1) {
    Eigen::VectorXd p(3);
    p << 0.0523598775598299, 0.5, 0.5;
    x << 0.27102868050, 0.54205736100, -0.34877123865, -0.22828500942;
    return {"compass", x, p};
  }
  if (which == 2) {  // Table I curved feet, long gait
    Eigen::VectorXd p(4);
    p << 0.009, 0.0, 0.0, 0.05;
    x << 0.210248546594, 0.420497093189, -0.205493821217, -0.016986943138;
    return {"curved", x, p};
  }
  Eigen::VectorXd p(5);  // Table I flat feet, long gait (two phases)
  p << 0.001, 0.0, 0.0, 1e-4, 1e-4;
  x << 0.097024643710, 0.194049287420, -0.100271819182, -0.001880023831;
  return {"flat", x, p};
}

// A model that forwards to another and counts its flow evaluations (set-up only).
class CountingModel final : public gaitcycle::HybridModel {
 public:
  explicit CountingModel(const HybridModel& base) : base_(base) {}
  const gaitcycle::ModelInfo& info() const override { return base_.info(); }
  void flow(int k, const double* x, const double* p, double* dx, double* A,
            double* B) const override {
    ++evaluations;
    base_.flow(k, x, p, dx, A, B);
  }
  void flow_tangent(int k, const double* x, const double* p, const double* Phi,
                    const double* Phip, double* dx, double* dPhi, double* dPhip) const override {
    ++evaluations;
    base_.flow_tangent(k, x, p, Phi, Phip, dx, dPhi, dPhip);
  }
  double guard(int k, const double* x, const double* p, double* gx, double* gp) const override {
    return base_.guard(k, x, p, gx, gp);
  }
  gaitcycle::GuardDirection guard_direction(int k) const override {
    return base_.guard_direction(k);
  }
  bool event_admissible(int k, const double* x, const double* p) const override {
    return base_.event_admissible(k, x, p);
  }
  void reset(int k, const double* x, const double* p, double* xp, double* Rx,
             double* Rp) const override {
    base_.reset(k, x, p, xp, Rx, Rp);
  }
  void enter(const double* x, const double* p, double* z, double* dzdx,
             double* dzdp) const override {
    base_.enter(x, p, z, dzdx, dzdp);
  }
  gaitcycle::FallKind check_fall(int k, const double* x, const double* p) const override {
    return base_.check_fall(k, x, p);
  }
  mutable long evaluations = 0;

 private:
  const HybridModel& base_;
};

void BM_Step(benchmark::State& state, int which, Sensitivity sensitivity) {
  const Case c = make_case(which);
  const auto model = gaitcycle::walkers::builtin_registry().create(c.model);
  const gaitcycle::IntegratorOptions options;  // 1e-10 / 1e-10
  {
    const CountingModel counting(*model);
    const auto step = gaitcycle::simulate_step(counting, c.x0, c.p, options, sensitivity);
    if (!step.completed()) {
      state.SkipWithError(step.message.c_str());
      return;
    }
    state.counters["evals"] = static_cast<double>(counting.evaluations);
  }
  for (auto _ : state) {
    auto step = gaitcycle::simulate_step(*model, c.x0, c.p, options, sensitivity);
    benchmark::DoNotOptimize(step.x_end.data());
  }
}

const bool kRegistered = [] {
  const char* kinds[] = {"step", "step_dPdx", "step_dPdx_dPdp"};
  const Sensitivity sensitivities[] = {Sensitivity::kNone, Sensitivity::kState,
                                       Sensitivity::kStateAndParameters};
  for (int s = 0; s < 3; ++s)
    for (int which = 0; which < 4; ++which) {
      const std::string name = std::string(kinds[s]) + "/" + make_case(which).model;
      benchmark::RegisterBenchmark(name.c_str(), BM_Step, which, sensitivities[s])
          ->Unit(benchmark::kMicrosecond);
    }
  return true;
}();

// The display that --benchmark_format asks for (console, json or csv), fed every report
// unchanged, and each run's median CPU time (or its only run's) kept for the ratios.
class RatioReporter : public benchmark::BenchmarkReporter {
 public:
  // After benchmark::Initialize(): the display follows the flags it parsed.
  RatioReporter() : display_(benchmark::CreateDefaultDisplayReporter()) {}

  bool ReportContext(const Context& context) override { return display_->ReportContext(context); }
  void ReportRuns(const std::vector<Run>& runs) override {
    display_->ReportRuns(runs);
    for (const Run& run : runs) {
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (median || (run.run_type == Run::RT_Iteration && !medians_.count(run.run_name.str())))
        cpu_[run.run_name.str()] = run.GetAdjustedCPUTime();
      if (median) medians_[run.run_name.str()] = true;
    }
  }
  void Finalize() override { display_->Finalize(); }

  // After the console table on standard output; on standard error when standard output
  // is JSON or CSV, so that it stays parseable.
  void PrintRatios() const {
    FILE* out = dynamic_cast<benchmark::ConsoleReporter*>(display_) ? stdout : stderr;
    const std::pair<const char*, const char*> pairs[] = {
        {"step/simplest", "floor/dopri5_step/simplest"},
        {"step_dPdx/simplest", "floor/dopri5_step_dPdx/simplest"},
        {"step/simplest", "floor/dop853_step/simplest"},
        {"step_dPdx/simplest", "floor/dop853_step_dPdx/simplest"}};
    std::fflush(stdout);
    for (const auto& [ours, floor] : pairs) {
      const auto a = cpu_.find(ours), b = cpu_.find(floor);
      if (a == cpu_.end() || b == cpu_.end()) continue;
      std::fprintf(out, "ratio %-20s / %-34s %6.3f  (CPU %s, same run)\n", ours, floor,
                   a->second / b->second, medians_.count(ours) ? "medians" : "times");
    }
  }

 private:
  BenchmarkReporter* display_;  // Google Benchmark's own, never freed by its callers
  std::map<std::string, double> cpu_;
  std::map<std::string, bool> medians_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios();
  benchmark::Shutdown();
  return 0;
}
