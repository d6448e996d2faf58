// libFuzzer target: one step of each built-in walker with fuzzed parameters (mostly inside
// their accepted ranges, some at or past the ends to exercise validation) and fuzzed
// states, with the exact Jacobian; plus the model's own flow, guard and reset at the
// state. Bad parameters and states must be InvalidInput; everything else a status.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/simulation.hpp"
#include "gaitcycle/walkers/builtin_models.hpp"

namespace {

// Reads the fuzzer's bytes as choices and numbers; zeros once they run out.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  double unit() {  // [0, 1]
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | byte();
    return v / 4294967295.0;
  }
  double raw() {  // any double, NaN and infinities included
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = (bits << 8) | byte();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

// A value for a parameter: in range (most of the time), at an end, or anything.
double parameter(Bytes& in, const gaitcycle::ParameterSpec& spec) {
  const std::uint8_t kind = in.byte();
  const double upper = std::isfinite(spec.upper) ? spec.upper : spec.lower + 10.0;
  if (kind < 200) return spec.lower + in.unit() * (upper - spec.lower);
  if (kind < 220) return spec.lower;
  if (kind < 240) return std::nextafter(upper, spec.lower);
  return in.raw();
}

// A state component: physical angles and rates (most of the time), or anything.
double component(Bytes& in) {
  const std::uint8_t kind = in.byte();
  if (kind < 230) return -2.0 + 4.0 * in.unit();
  return in.raw();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const gaitcycle::ModelRegistry registry = gaitcycle::walkers::builtin_registry();
  static const std::vector<std::string> names = registry.names();
  Bytes in(data, size);
  const auto model = registry.create(names[in.byte() % names.size()]);
  const gaitcycle::ModelInfo& info = model->info();
  Eigen::VectorXd p(info.parameter_count()), x(info.state_dim());
  bool valid = true;
  for (int i = 0; i < p.size(); ++i) {
    p[i] = parameter(in, info.parameters[i]);
    valid = valid && info.parameters[i].accepts(p[i]);
  }
  for (int i = 0; i < x.size(); ++i) x[i] = component(in);
  // Validation: an out-of-range parameter is InvalidInput, and only that.
  for (int i = 0; i < p.size(); ++i) {
    try {
      gaitcycle::validate_parameter(info.parameters[i], p[i], info.name);
    } catch (const gaitcycle::InvalidInput&) {
      if (info.parameters[i].accepts(p[i])) __builtin_trap();  // rejected an accepted value
    }
  }
  if (!valid) return 0;
  // Parameters that are each in range but invalid together (the kneed walker's segments
  // must add up to the leg) are InvalidInput for every solver: nothing to step.
  if (!model->parameter_conflict(p.data()).empty()) return 0;
  // The model's own pieces at a state of each phase (phases may have their own sizes).
  if (x.allFinite()) {
    const int m = info.parameter_count();
    for (int phase = 0; phase < info.phase_count(); ++phase) {
      const int n = info.phase_dim(phase);
      const int n_next = phase + 1 < info.phase_count() ? info.phase_dim(phase + 1) : info.state_dim();
      Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
      z.head(std::min<int>(n, int(x.size()))) = x.head(std::min<int>(n, int(x.size())));
      std::vector<double> f(n), A(n * n), B(n * m), gx(n), gp(m), xp(n_next), R(n_next * n), Rp(n_next * m);
      const double* xz = z.data();
      model->flow(phase, xz, p.data(), f.data(), A.data(), B.data());
      model->guard(phase, xz, p.data(), gx.data(), gp.data());
      model->reset(phase, xz, p.data(), xp.data(), R.data(), Rp.data());
    }
  }
  // One step with its exact Jacobian, bounded: a fuzzed state may neither fall nor land.
  // 2000 integrator steps reach every code path (events, saltation, the limits' statuses);
  // at 20000 a stiff flat-feet state took 0.3 s in Release, over libFuzzer's 10 s timeout
  // under the fuzz build's instrumentation (fuzz/regressions/walker_step/timeout-fd319a4b...).
  gaitcycle::IntegratorOptions options;
  options.max_phase_time = 5.0;
  options.max_steps = 2000;
  try {
    const gaitcycle::StepResult step =
        gaitcycle::simulate_step(*model, x, p, options, gaitcycle::Sensitivity::kStateAndParameters);
    if (step.completed() && !(step.period > 0.0)) __builtin_trap();  // a step takes time
  } catch (const gaitcycle::InvalidInput&) {
    if (x.allFinite()) __builtin_trap();  // only a non-finite state is invalid here
  }
  return 0;
}
