#include "phase_integrator.hpp"

#include <array>
#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

#include "dop853_stepper.hpp"
#include "format.hpp"

namespace gaitcycle::detail {
namespace {

// A vector of at most Capacity doubles kept inline (no heap), for the stepper's state and
// stages: what a phase with its sensitivities needs, in three sizes (see integrate_phase).
template <std::size_t Capacity>
class InlineVector {
 public:
  std::size_t size() const { return size_; }
  void resize(std::size_t n) {
    if (n > Capacity) throw std::logic_error("InlineVector: size above its capacity");
    size_ = n;
  }
  double& operator[](std::size_t i) { return data_[i]; }
  const double& operator[](std::size_t i) const { return data_[i]; }
  double* data() { return data_.data(); }
  const double* data() const { return data_.data(); }

 private:
  std::array<double, Capacity> data_{};
  std::size_t size_ = 0;
};

// x' = f(x, p) with, optionally, Phi' = A Phi and Phip' = A Phip + B, where A = df/dx and
// B = df/dp, from HybridModel::flow_tangent (AutoDiffModel: tangent-linear AutoDiff).
// Layout of the augmented state: [x (n) | Phi (n*n) | Phip (n*m)], column-major.
class AugmentedFlow {
 public:
  AugmentedFlow(const HybridModel& model, int phase, const double* p, int n, Sensitivity sensitivity)
      : model_(model), phase_(phase), p_(p), n_(n), sensitivity_(sensitivity) {}

  template <class State>
  void operator()(const State& z, State& dz, double /*t*/) const {
    if (sensitivity_ == Sensitivity::kNone) {
      model_.flow(phase_, z.data(), p_, dz.data(), nullptr, nullptr);
      return;
    }
    const bool with_p = sensitivity_ == Sensitivity::kStateAndParameters;
    const int off = n_ + n_ * n_;
    model_.flow_tangent(phase_, z.data(), p_, z.data() + n_, with_p ? z.data() + off : nullptr,
                        dz.data(), dz.data() + n_, with_p ? dz.data() + off : nullptr);
  }

 private:
  const HybridModel& model_;
  int phase_;
  const double* p_;
  int n_;
  Sensitivity sensitivity_;
};

// The guard with its sign normalised so that an event is always "> 0, then <= 0".
class NormalisedGuard {
 public:
  NormalisedGuard(const HybridModel& model, int phase, const double* p)
      : model_(model), phase_(phase), p_(p),
        sign_(model.guard_direction(phase) == GuardDirection::kDecreasing ? 1.0 : -1.0) {}

  double value(const double* x) const {
    return sign_ * model_.guard(phase_, x, p_, nullptr, nullptr);
  }
  /// The value at x, with the gradient of the normalised guard in dgdx[n].
  double value(const double* x, double* dgdx, int n) const {
    const double g = sign_ * model_.guard(phase_, x, p_, dgdx, nullptr);
    for (int i = 0; i < n; ++i) dgdx[i] *= sign_;
    return g;
  }

 private:
  const HybridModel& model_;
  int phase_;
  const double* p_;
  double sign_;
};

// The first decreasing zero of the normalised guard s inside one accepted step [t0, t1],
// from its values (s0, s1) and rates (r0, r1) at the ends, on the dense output s_at:
//  - a sign change (s0 > 0 >= s1): the crossing; if the guard turns back up before t1
//    (r1 > 0), the first zero lies before its minimum;
//  - both ends above zero, the guard turning up inside (r0 < 0 < r1): a dip through zero
//    and back (Brent's minimum);
//  - both ends at or below zero, the guard turning down inside (r0 > 0 > r1): a bump above
//    zero and back, the crossing after it (Brent's maximum). A swing foot below the slope
//    after mid-stance rises to strike and would otherwise be missed inside one step.
// Refined with TOMS 748 to a few ulps; returns the end past the crossing (s <= 0 there),
// or NaN if there is none.
template <class SAt>
double first_decreasing_zero(const SAt& s_at, double t0, double t1, double s0,
                                            double s1, double r0, double r1) {
  constexpr int kBits = std::numeric_limits<double>::digits / 2;  // Brent's precision
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  double a = t0, b = t1, sa = s0, sb = s1;
  if (s0 > 0.0 && s1 <= 0.0) {
    if (r1 > 0.0) {
      const auto minimum = boost::math::tools::brent_find_minima(s_at, t0, t1, kBits);
      if (minimum.second < s1) b = minimum.first, sb = minimum.second;
    }
  } else if (s0 > 0.0 && s1 > 0.0 && r0 < 0.0 && r1 > 0.0) {
    const auto minimum = boost::math::tools::brent_find_minima(s_at, t0, t1, kBits);
    if (minimum.second > 0.0) return kNone;
    b = minimum.first, sb = minimum.second;
  } else if (s0 <= 0.0 && s1 <= 0.0 && r0 > 0.0 && r1 < 0.0) {
    const auto maximum = boost::math::tools::brent_find_minima(
        [&](double t) { return -s_at(t); }, t0, t1, kBits);
    if (-maximum.second <= 0.0) return kNone;
    a = maximum.first, sa = -maximum.second;
  } else {
    return kNone;
  }
  if (sb == 0.0) return b;
  std::uintmax_t iterations = 100;
  const auto root = boost::math::tools::toms748_solve(
      s_at, a, b, sa, sb,
      boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits - 3),
      iterations);
  return root.second;  // the end past the crossing: the event state is on or past the guard
}

template <class State>
bool all_finite(const State& z) {
  for (std::size_t i = 0; i < z.size(); ++i)
    if (!std::isfinite(z[i])) return false;
  return true;
}

std::string at_time(int phase, double t) {
  return "in phase " + std::to_string(phase) + " at t = " + format_number(t);
}

// integrate_phase on the stepper state State (an InlineVector of a capacity of at least
// `size`, or std::vector).
template <class State>
PhaseRun integrate(const HybridModel& model, const Eigen::VectorXd& x0, const Eigen::VectorXd& p,
                   const PhaseRequest& request, const IntegratorOptions& options, int n, int m) {
  const int phase = request.phase;
  const bool with_x = request.sensitivity != Sensitivity::kNone;
  const bool with_p = request.sensitivity == Sensitivity::kStateAndParameters;
  const bool fixed = request.fixed_duration >= 0.0;

  // Augmented initial state: Phi(0) = I, Phip(0) = 0.
  const int size = n + (with_x ? n * n : 0) + (with_p ? n * m : 0);
  State z;
  z.resize(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) z[i] = 0.0;
  for (int i = 0; i < n; ++i) z[i] = x0[i];
  if (with_x)
    for (int i = 0; i < n; ++i) z[n + i * n + i] = 1.0;

  AugmentedFlow system(model, phase, p.data(), n, request.sensitivity);
  NormalisedGuard guard(model, phase, p.data());

  // DOP853 (dop853_stepper.hpp). The error is controlled on the model's state only: the
  // accepted steps, event times and states are then the same, bit for bit, whether or not
  // dP/dx and dP/dp are carried, and the sensitivities are the exact derivatives of the
  // discrete flow along those steps (Bock's internal numerical differentiation), whose
  // truncation error is the derivative of the state's. Norm and tolerances: odeint's max
  // norm, at IntegratorOptions::kToleranceScale times the nominal tolerances (the
  // calibration that keeps the project's accuracies; see there).
  constexpr double kScale = IntegratorOptions::kToleranceScale;
  Dop853DenseOutput<State> dense(kScale * options.abs_tol, kScale * options.rel_tol,
                                 options.max_dt);
  dense.set_error_components(static_cast<std::size_t>(n));
  dense.set_max_norm(true);
  if (fixed) dense.set_end_time(request.fixed_duration);
  const double dt0 = fixed ? std::min(options.initial_dt, std::max(request.fixed_duration, 1e-12))
                           : options.initial_dt;
  dense.initialize(z, 0.0, dt0);

  PhaseRun run;
  auto finish = [&](StepStatus status, double t, const State& zt, std::string message) {
    run.status = status;
    run.duration = t;
    run.message = std::move(message);
    run.x = Eigen::Map<const Eigen::VectorXd>(zt.data(), n);
    if (with_x) run.Phi = Eigen::Map<const Eigen::MatrixXd>(zt.data() + n, n, n);
    if (with_p) run.Phip = Eigen::Map<const Eigen::MatrixXd>(zt.data() + n + n * n, n, m);
    return run;
  };
  auto record = [&](double t, const double* x) {
    if (request.recorder)
      (*request.recorder)({request.time_offset + t, request.step, phase, x, n});
  };
  State zs;
  zs.resize(static_cast<std::size_t>(size));
  const std::size_t n_state = static_cast<std::size_t>(n);
  // Emits the recorder samples of the current step up to t_end: without output_dt its end;
  // with it, the points k output_dt of the phase's time grid in the step (before t_end if
  // the phase ends there) and the phase's end, none of the integrator's own step ends: the
  // samples are then the same whatever steps the integrator takes.
  double next_sample = 1.0;  // index k of the next grid point
  auto record_step = [&](double t_end, bool phase_end) {
    if (!request.recorder) return;
    if (options.output_dt > 0.0) {
      for (; phase_end ? next_sample * options.output_dt < t_end
                       : next_sample * options.output_dt <= t_end;
           ++next_sample) {
        dense.calc_state(next_sample * options.output_dt, zs, n_state);
        record(next_sample * options.output_dt, zs.data());
      }
      if (!phase_end) return;
    }
    dense.calc_state(t_end, zs, n_state);
    record(t_end, zs.data());
  };

  record(0.0, z.data());
  if (fixed && request.fixed_duration == 0.0)
    return finish(StepStatus::kCompleted, 0.0, z, "zero duration");

  // s = normalised guard: an event is s going from > 0 to <= 0. A start on the guard
  // (|s| tiny, as at every step start on the heel-strike section) is the zero being left.
  // Its rate ds/dt = dg/dx f at a step's ends uses the stepper's own f there (stages 1
  // and 13 of the step, FSAL), not another evaluation of the flow.
  constexpr double kStartOnGuard = 1e-12;
  std::array<double, 16> dgdx_small{};
  std::vector<double> dgdx_large(n > 16 ? n : 0);
  double* dgdx = n > 16 ? dgdx_large.data() : dgdx_small.data();
  auto rate = [&](const State& f) {
    double r = 0.0;
    for (int i = 0; i < n; ++i) r += dgdx[i] * f[i];
    return r;
  };
  double s_prev = fixed ? 0.0 : guard.value(z.data(), dgdx, n);
  if (std::abs(s_prev) <= kStartOnGuard) s_prev = 0.0;
  double rate_prev = 0.0;
  bool first_step = true;

  auto s_at = [&](double t) {
    dense.calc_state(t, zs, n_state);
    return guard.value(zs.data());
  };

  for (int steps = 0;; ++steps) {
    // Bounded work: stiff dynamics (a leg mass next to the hip) or tolerances at the edge
    // of double arithmetic would otherwise crawl on for hours.
    if (steps == options.max_steps)
      return finish(StepStatus::kIntegrationFailed, dense.current_time(), dense.current_state(),
                    "integrator took max_steps = " + std::to_string(options.max_steps) +
                        " steps " + at_time(phase, dense.current_time()) +
                        " without ending the phase (integrator.max_steps; the dynamics are "
                        "this stiff, or the tolerances this fine)");
    try {
      dense.do_step(std::ref(system));
    } catch (const boost::numeric::odeint::odeint_error& e) {
      // The integrator's own failures (step size underflow, no progress) are a status; any
      // other exception is the model's (or a bug) and reaches the caller.
      return finish(StepStatus::kIntegrationFailed, dense.current_time(), dense.current_state(),
                    std::string("integrator failed ") + at_time(phase, dense.current_time()) +
                        ": " + e.what());
    }
    const double t0 = dense.previous_time();
    const double t1 = dense.current_time();
    const State& z1 = dense.current_state();
    if (!(t1 > t0))  // the step size fell below the time's own rounding
      return finish(StepStatus::kIntegrationFailed, t1, z1,
                    "integrator step size underflow " + at_time(phase, t1) +
                        " (the error tolerance cannot be met in double arithmetic here)");
    if (!all_finite(z1))
      return finish(StepStatus::kNonFinite, t1, z1,
                    "state became non-finite " + at_time(phase, t1));

    if (fixed) {
      const bool end = t1 >= request.fixed_duration;  // the stepper ends on it exactly
      record_step(t1, end);
      if (end) {
        finish(StepStatus::kCompleted, request.fixed_duration, z1, "duration reached");
        run.f = Eigen::Map<const Eigen::VectorXd>(dense.current_derivative().data(), n);
        return run;
      }
      continue;
    }

    if (first_step) rate_prev = rate(dense.previous_derivative());  // dgdx at x0
    first_step = false;
    const double s1 = guard.value(z1.data(), dgdx, n);
    const double rate1 = rate(dense.current_derivative());
    // The first zero in the step; past an inadmissible one (a scuff), the rest of the step
    // is sampled for another (its sign changes between eight points, then refined).
    double te = first_decreasing_zero(s_at, t0, t1, s_prev, s1, rate_prev, rate1);
    while (!std::isnan(te)) {
      dense.calc_state(te, zs);
      if (model.event_admissible(phase, zs.data(), p.data())) {
        record_step(te, true);
        dense.calc_state(te, zs);
        return finish(StepStatus::kCompleted, te, zs, "event");
      }
      const double from = te;
      te = std::numeric_limits<double>::quiet_NaN();
      constexpr int kSamples = 8;
      double ta = from, sa = s_at(from);
      for (int i = 1; i <= kSamples && std::isnan(te); ++i) {
        const double tb = from + (t1 - from) * i / kSamples, sb = s_at(tb);
        if (sa > 0.0 && sb <= 0.0) te = first_decreasing_zero(s_at, ta, tb, sa, sb, -1.0, -1.0);
        ta = tb, sa = sb;
      }
    }

    // A fall, no event or a failure ends the phase here: the last sample is this step's end.
    const FallKind fall = model.check_fall(phase, z1.data(), p.data());
    record_step(t1, fall != FallKind::kNone || t1 > options.max_phase_time);
    switch (fall) {
      case FallKind::kForward:
        return finish(StepStatus::kFellForward, t1, z1, "fell forward " + at_time(phase, t1));
      case FallKind::kBackward:
        return finish(StepStatus::kFellBackward, t1, z1, "fell backward " + at_time(phase, t1));
      case FallKind::kNone:
        break;
    }
    if (t1 > options.max_phase_time)
      return finish(StepStatus::kNoEvent, t1, z1,
                    "no event " + at_time(phase, t1) + " (max_phase_time = " +
                        format_number(options.max_phase_time) + ")");
    s_prev = s1;
    rate_prev = rate1;
  }
}

}  // namespace

PhaseRun integrate_phase(const HybridModel& model, const Eigen::VectorXd& x0,
                         const Eigen::VectorXd& p, const PhaseRequest& request,
                         const IntegratorOptions& options) {
  const ModelInfo& info = model.info();
  const int n = info.phase_dim(request.phase);
  const int m = info.parameter_count();
  const int size = n + (request.sensitivity != Sensitivity::kNone ? n * n : 0) +
                   (request.sensitivity == Sensitivity::kStateAndParameters ? n * m : 0);
  // The stepper keeps 27 vectors of the augmented state: inline for the sizes of the
  // walkers (4 states; with dP/dx 20; with dP/dp 20 + 4 m), on the heap above that.
  if (size <= 8) return integrate<InlineVector<8>>(model, x0, p, request, options, n, m);
  if (size <= 24) return integrate<InlineVector<24>>(model, x0, p, request, options, n, m);
  if (size <= 48) return integrate<InlineVector<48>>(model, x0, p, request, options, n, m);
  return integrate<std::vector<double>>(model, x0, p, request, options, n, m);
}

}  // namespace gaitcycle::detail
