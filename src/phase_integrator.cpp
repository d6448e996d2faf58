#include "phase_integrator.hpp"

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "format.hpp"

namespace gaitcycle::detail {
namespace {

namespace odeint = boost::numeric::odeint;
using Buffer = std::vector<double>;

// x' = f(x, p) with, optionally, Phi' = A Phi and Phip' = A Phip + B, where A = df/dx and
// B = df/dp. Layout of the augmented state: [x (n) | Phi (n*n) | Phip (n*m)], column-major.
class AugmentedFlow {
 public:
  AugmentedFlow(const HybridModel& model, int phase, const double* p, int n, int m,
                Sensitivity sensitivity)
      : model_(model), phase_(phase), p_(p), n_(n), m_(m), sensitivity_(sensitivity),
        A_(sensitivity == Sensitivity::kNone ? 0 : n * n),
        B_(sensitivity == Sensitivity::kStateAndParameters ? n * m : 0) {}

  void operator()(const Buffer& z, Buffer& dz, double /*t*/) const {
    const bool with_p = sensitivity_ == Sensitivity::kStateAndParameters;
    if (sensitivity_ == Sensitivity::kNone) {
      model_.flow(phase_, z.data(), p_, dz.data(), nullptr, nullptr);
      return;
    }
    model_.flow(phase_, z.data(), p_, dz.data(), A_.data(), with_p ? B_.data() : nullptr);
    using MapM = Eigen::Map<Eigen::MatrixXd>;
    using MapC = Eigen::Map<const Eigen::MatrixXd>;
    MapC A(A_.data(), n_, n_);
    MapM(dz.data() + n_, n_, n_).noalias() = A * MapC(z.data() + n_, n_, n_);
    if (with_p) {
      const int off = n_ + n_ * n_;
      MapM dPhip(dz.data() + off, n_, m_);
      dPhip.noalias() = A * MapC(z.data() + off, n_, m_);
      dPhip += MapC(B_.data(), n_, m_);
    }
  }

 private:
  const HybridModel& model_;
  int phase_;
  const double* p_;
  int n_, m_;
  Sensitivity sensitivity_;
  mutable Buffer A_, B_;
};

// The guard with its sign normalised so that an event is always "> 0, then <= 0".
class NormalisedGuard {
 public:
  NormalisedGuard(const HybridModel& model, int phase, const double* p, int n)
      : model_(model), phase_(phase), p_(p),
        sign_(model.guard_direction(phase) == GuardDirection::kDecreasing ? 1.0 : -1.0),
        dgdx_(n), f_(n) {}

  double value(const double* x) const {
    return sign_ * model_.guard(phase_, x, p_, nullptr, nullptr);
  }
  /// d/dt of the normalised guard along the flow at x.
  double rate(const double* x) const {
    model_.guard(phase_, x, p_, dgdx_.data(), nullptr);
    model_.flow(phase_, x, p_, f_.data(), nullptr, nullptr);
    double s = 0.0;
    for (std::size_t i = 0; i < f_.size(); ++i) s += dgdx_[i] * f_[i];
    return sign_ * s;
  }

 private:
  const HybridModel& model_;
  int phase_;
  const double* p_;
  double sign_;
  mutable Buffer dgdx_, f_;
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

bool all_finite(const Buffer& z) {
  for (double v : z)
    if (!std::isfinite(v)) return false;
  return true;
}

std::string at_time(int phase, double t) {
  return "in phase " + std::to_string(phase) + " at t = " + format_number(t);
}

}  // namespace

PhaseRun integrate_phase(const HybridModel& model, const Eigen::VectorXd& x0,
                         const Eigen::VectorXd& p, const PhaseRequest& request,
                         const IntegratorOptions& options) {
  const ModelInfo& info = model.info();
  const int n = info.phase_dim(request.phase);
  const int m = info.parameter_count();
  const int phase = request.phase;
  const bool with_x = request.sensitivity != Sensitivity::kNone;
  const bool with_p = request.sensitivity == Sensitivity::kStateAndParameters;
  const bool fixed = request.fixed_duration >= 0.0;

  // Augmented initial state: Phi(0) = I, Phip(0) = 0.
  const int size = n + (with_x ? n * n : 0) + (with_p ? n * m : 0);
  Buffer z(size, 0.0);
  for (int i = 0; i < n; ++i) z[i] = x0[i];
  if (with_x)
    for (int i = 0; i < n; ++i) z[n + i * n + i] = 1.0;

  AugmentedFlow system(model, phase, p.data(), n, m, request.sensitivity);
  NormalisedGuard guard(model, phase, p.data(), n);

  using Stepper = odeint::runge_kutta_dopri5<Buffer>;
  auto dense = options.max_dt > 0.0
                   ? odeint::make_dense_output(options.abs_tol, options.rel_tol, options.max_dt,
                                               Stepper())
                   : odeint::make_dense_output(options.abs_tol, options.rel_tol, Stepper());
  const double dt0 = fixed ? std::min(options.initial_dt, std::max(request.fixed_duration, 1e-12))
                           : options.initial_dt;
  dense.initialize(z, 0.0, dt0);

  PhaseRun run;
  auto finish = [&](StepStatus status, double t, const Buffer& zt, std::string message) {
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
  Buffer zs(size);
  // Emits recorder samples in (t0, t_end] of the current step.
  auto record_step = [&](double t0, double t_end) {
    if (!request.recorder) return;
    if (options.output_dt > 0.0) {
      for (double k = std::floor(t0 / options.output_dt) + 1; k * options.output_dt < t_end; ++k) {
        dense.calc_state(k * options.output_dt, zs);
        record(k * options.output_dt, zs.data());
      }
    }
    dense.calc_state(t_end, zs);
    record(t_end, zs.data());
  };

  record(0.0, z.data());
  if (fixed && request.fixed_duration == 0.0)
    return finish(StepStatus::kCompleted, 0.0, z, "zero duration");

  // s = normalised guard: an event is s going from > 0 to <= 0. A start on the guard
  // (|s| tiny, as at every step start on the heel-strike section) is the zero being left.
  constexpr double kStartOnGuard = 1e-12;
  double s_prev = fixed ? 0.0 : guard.value(z.data());
  if (std::abs(s_prev) <= kStartOnGuard) s_prev = 0.0;
  double rate_prev = fixed ? 0.0 : guard.rate(z.data());

  auto s_at = [&](double t) {
    dense.calc_state(t, zs);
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
    const Buffer& z1 = dense.current_state();
    if (!(t1 > t0))  // the step size fell below the time's own rounding
      return finish(StepStatus::kIntegrationFailed, t1, z1,
                    "integrator step size underflow " + at_time(phase, t1) +
                        " (the error tolerance cannot be met in double arithmetic here)");
    if (!all_finite(z1))
      return finish(StepStatus::kNonFinite, t1, z1,
                    "state became non-finite " + at_time(phase, t1));

    if (fixed) {
      if (t1 >= request.fixed_duration) {
        record_step(t0, request.fixed_duration);
        dense.calc_state(request.fixed_duration, zs);
        return finish(StepStatus::kCompleted, request.fixed_duration, zs, "duration reached");
      }
      record_step(t0, t1);
      continue;
    }

    const double s1 = guard.value(z1.data());
    const double rate1 = guard.rate(z1.data());
    // The first zero in the step; past an inadmissible one (a scuff), the rest of the step
    // is sampled for another (its sign changes between eight points, then refined).
    double te = first_decreasing_zero(s_at, t0, t1, s_prev, s1, rate_prev, rate1);
    while (!std::isnan(te)) {
      dense.calc_state(te, zs);
      if (model.event_admissible(phase, zs.data(), p.data())) {
        record_step(t0, te);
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

    record_step(t0, t1);
    switch (model.check_fall(phase, z1.data(), p.data())) {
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

}  // namespace gaitcycle::detail
