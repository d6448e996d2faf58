#include "gaitcycle/continuation.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <boost/math/tools/roots.hpp>
#include <chrono>
#include <cmath>
#include <limits>

#include "format.hpp"
#include <stdexcept>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/repeated_step_model.hpp"
#include "gaitcycle/stability.hpp"
#include "limits.hpp"

namespace gaitcycle {
namespace {

// A bifurcation that could not be pinned down (its corrector failed): the branch goes on.
// Its own type, so that a model's exception is never mistaken for it.
struct LocateFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A branch point from a completed step from x (with dP/dx).
BranchPoint branch_point_from_step(const HybridModel& model, const Eigen::VectorXd& x,
                                   const Eigen::VectorXd& /*p*/, double parameter,
                                   const StepResult& step) {
  BranchPoint b;
  b.parameter = parameter;
  b.x = x;
  b.period = step.period;
  const auto* repeated = dynamic_cast<const RepeatedStepModel*>(&model);
  double start = 0.0;
  for (std::size_t e = 0; e < step.events.size(); ++e) {
    if (repeated && !repeated->ends_step(step.events[e].phase)) continue;
    b.step_periods.push_back(step.events[e].time - start);
    start = step.events[e].time;
  }
  if (step.completed()) {
    const Stability s = analyze_stability_on_section(step.dP_dx, step.section_basis);
    b.multipliers = s.section_multipliers;
    b.max_abs_multiplier = s.max_abs_multiplier;
    b.stable = s.stable;
    b.eigenvectors = s.section_eigenvectors;
  }
  return b;
}

// The branch in y = (x, lambda): F(y) = P(x; lambda) - x with J = [DP - I, dP/dlambda].
class Branch {
 public:
  Branch(const HybridModel& model, Eigen::VectorXd p, int index, const IntegratorOptions& integrator)
      : model_(model), p_(std::move(p)), index_(index), integrator_(integrator),
        n_(model.info().state_dim()) {}

  int n() const { return n_; }

  // The last successful evaluation is kept: the corrector ends with one at the converged
  // point, which the tangent and the branch point then reuse instead of simulating again.
  bool evaluate(const Eigen::VectorXd& y, Eigen::VectorXd& F, Eigen::MatrixXd& J) const {
    if (!(cached_ && y == cached_y_)) {
      cached_ = false;
      const ModelInfo& info = model_.info();
      if (!info.parameters[index_].accepts(y[n_])) return false;
      const Eigen::VectorXd p = params(y[n_]);
      if (!model_.parameter_conflict(p.data()).empty()) return false;
      StepResult step = simulate_step(model_, y.head(n_), p, integrator_,
                                      Sensitivity::kStateAndParameters);
      if (!step.completed()) return false;
      cached_F_ = step.x_end - y.head(n_);
      cached_J_.resize(n_, n_ + 1);
      cached_J_.leftCols(n_) = step.dP_dx - Eigen::MatrixXd::Identity(n_, n_);
      cached_J_.col(n_) = step.dP_dp.col(index_);
      if (!(cached_F_.allFinite() && cached_J_.allFinite())) return false;
      cached_step_ = std::move(step);
      cached_y_ = y;
      cached_ = true;
    }
    F = cached_F_;
    J = cached_J_;
    return true;
  }

  /// The branch point at y (simulated unless y was the last point evaluated).
  BranchPoint point(const Eigen::VectorXd& y) const {
    Eigen::VectorXd F;
    Eigen::MatrixXd J;
    if (evaluate(y, F, J))
      return branch_point_from_step(model_, y.head(n_), params(y[n_]), y[n_], cached_step_);
    return make_branch_point(model_, y.head(n_), params(y[n_]), y[n_], integrator_);
  }

  /// Newton on F = 0 with the parameter fixed (natural), or on [F; t.(y - y_pred)] = 0.
  bool correct(Eigen::VectorXd& y, const Eigen::VectorXd* tangent, int max_iterations,
               double tolerance, int* iterations) const {
    const Eigen::VectorXd y_pred = y;
    Eigen::VectorXd F;
    Eigen::MatrixXd J;
    for (int it = 0; it <= max_iterations; ++it) {
      if (!evaluate(y, F, J)) return false;
      const double gap = tangent ? std::abs(tangent->dot(y - y_pred)) : 0.0;
      if (F.lpNorm<Eigen::Infinity>() <= tolerance && gap <= tolerance) {
        if (iterations) *iterations = it;
        return true;
      }
      if (it == max_iterations) break;
      if (tangent) {
        Eigen::MatrixXd A(n_ + 1, n_ + 1);
        A.topRows(n_) = J;
        A.row(n_) = tangent->transpose();
        Eigen::VectorXd rhs(n_ + 1);
        rhs << -F, -tangent->dot(y - y_pred);
        const Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
        if (!lu.isInvertible()) return false;
        y += lu.solve(rhs);
      } else {
        const Eigen::FullPivLU<Eigen::MatrixXd> lu(J.leftCols(n_));
        if (!lu.isInvertible()) return false;
        y.head(n_) += lu.solve(-F);
      }
    }
    return false;
  }

  /// Unit null vector of J at y, oriented along `previous` (or with d lambda of `sign`).
  bool tangent(const Eigen::VectorXd& y, const Eigen::VectorXd* previous, double sign,
               Eigen::VectorXd& t) const {
    Eigen::VectorXd F;
    Eigen::MatrixXd J;
    if (!evaluate(y, F, J)) return false;
    // The right singular vector of the smallest singular value: well defined even where
    // J is close to losing rank (next to a branch point), unlike an LU kernel.
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
    t = svd.matrixV().col(n_).normalized();
    const double orientation = previous ? t.dot(*previous) : t[n_] * sign;
    if (orientation < 0) t = -t;
    return true;
  }

  Eigen::VectorXd params(double lambda) const {
    Eigen::VectorXd p = p_;
    p[index_] = lambda;
    return p;
  }

 private:
  const HybridModel& model_;
  Eigen::VectorXd p_;
  int index_;
  const IntegratorOptions& integrator_;
  int n_;
  mutable bool cached_ = false;
  mutable Eigen::VectorXd cached_y_, cached_F_;
  mutable Eigen::MatrixXd cached_J_;
  mutable StepResult cached_step_;
};

// The three test functions of a branch point's section multipliers.
std::array<double, 3> test_functions(const Eigen::VectorXcd& mu) {
  std::complex<double> fold = 1.0, doubling = 1.0, torus = 1.0;
  for (Eigen::Index i = 0; i < mu.size(); ++i) {
    fold *= mu[i] - 1.0;
    doubling *= mu[i] + 1.0;
    for (Eigen::Index j = i + 1; j < mu.size(); ++j) torus *= mu[i] * mu[j] - 1.0;
  }
  return {fold.real(), doubling.real(), torus.real()};
}

// Whether a located zero of test function `kind` is that bifurcation (see the header).
bool confirms(int kind, const Eigen::VectorXcd& mu) {
  for (Eigen::Index i = 0; i < mu.size(); ++i) {
    const bool real = std::abs(mu[i].imag()) < 1e-6;
    if (kind == 0 && real && std::abs(mu[i].real() - 1.0) < 1e-3) return true;
    if (kind == 1 && real && std::abs(mu[i].real() + 1.0) < 1e-3) return true;
    if (kind == 2 && !real && std::abs(std::abs(mu[i]) - 1.0) < 1e-3) return true;
  }
  return false;
}

}  // namespace

const char* to_string(BifurcationType type) {
  switch (type) {
    case BifurcationType::kFold: return "fold";
    case BifurcationType::kPeriodDoubling: return "period_doubling";
    case BifurcationType::kNeimarkSacker: return "neimark_sacker";
  }
  return "unknown";
}

const char* to_string(ContinuationStatus status) {
  switch (status) {
    case ContinuationStatus::kReachedEnd: return "reached_end";
    case ContinuationStatus::kLeftRange: return "left_range";
    case ContinuationStatus::kStepTooSmall: return "step_too_small";
    case ContinuationStatus::kMaxPoints: return "max_points";
    case ContinuationStatus::kStartFailed: return "start_failed";
    case ContinuationStatus::kInterrupted: return "interrupted";
    case ContinuationStatus::kTimeLimit: return "time_limit";
  }
  return "unknown";
}

void ContinuationOptions::validate() const {
  using schema::check;
  check("continuation.from", from, schema::RealRule{});
  check("continuation.to", to, schema::RealRule{});
  if (from == to)
    schema::reject("continuation.to", format_number(to),
                   "different from continuation.from (" + format_number(from) + ")");
  check("continuation.step", step, limits::kContinuationStep);
  check("continuation.min_step", min_step, limits::kContinuationStep);
  check("continuation.max_step", max_step, limits::kContinuationStep);
  if (min_step > step)
    schema::reject("continuation.min_step", format_number(min_step),
                   "<= continuation.step (" + format_number(step) + ")");
  if (step > max_step)
    schema::reject("continuation.step", format_number(step),
                   "<= continuation.max_step (" + format_number(max_step) + ")");
  check("continuation.max_points", std::int64_t{max_points}, limits::kMaxPoints);
  check("continuation.corrector_iterations", std::int64_t{corrector_iterations},
        limits::kCorrectorIterations);
  check("continuation.tolerance", tolerance, limits::kContinuationTolerance);
  check("continuation.cycle_steps", std::int64_t{cycle_steps}, limits::kCycleSteps);
  check("continuation.max_seconds", max_seconds, limits::kMaxSeconds);
}

BranchPoint make_branch_point(const HybridModel& model, const Eigen::VectorXd& x,
                              const Eigen::VectorXd& p, double parameter,
                              const IntegratorOptions& integrator) {
  return branch_point_from_step(model, x, p, parameter,
                                simulate_step(model, x, p, integrator, Sensitivity::kState));
}

ContinuationResult continue_gait(std::shared_ptr<const HybridModel> base,
                                 const Eigen::VectorXd& guess, const Eigen::VectorXd& p0,
                                 const ContinuationOptions& options,
                                 const IntegratorOptions& integrator) {
  options.validate();
  integrator.validate();
  const auto start_clock = std::chrono::steady_clock::now();
  const std::shared_ptr<const HybridModel> model =
      options.cycle_steps > 1 ? std::make_shared<RepeatedStepModel>(base, options.cycle_steps) : base;
  const ModelInfo& info = model->info();
  const int index = parameter_index(info.parameters, options.parameter, info.name);
  validate_parameter(info.parameters[index], options.from, info.name);
  validate_parameter(info.parameters[index], options.to, info.name);
  check_dimensions(*model, guess, p0, "start guess");
  const Branch branch(*model, p0, index, integrator);
  const int n = branch.n();
  const double sign = options.to > options.from ? 1.0 : -1.0;
  const double lo = std::min(options.from, options.to), hi = std::max(options.from, options.to);
  ContinuationResult result;
  auto done = [&](ContinuationStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message) + " (" + std::to_string(result.points.size()) + " points, " +
                     std::to_string(result.bifurcations.size()) + " bifurcations)";
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_clock).count();
    return result;
  };
  // A point as reported: with its feasibility when asked (a bifurcation's too).
  auto reported = [&](const Eigen::VectorXd& y) {
    BranchPoint b = branch.point(y);
    if (options.assess_feasibility) {
      b.feasibility = assess_feasibility(*model, b.x, branch.params(b.parameter), b.period, integrator);
      b.measures = measure_gait(*model, b.x, branch.params(b.parameter), b.period, integrator);
    }
    return b;
  };
  auto record = [&](const Eigen::VectorXd& y) { result.points.push_back(reported(y)); };

  Eigen::VectorXd y(n + 1);
  y << guess, options.from;
  if (!branch.correct(y, nullptr, 30, options.tolerance, nullptr))
    return done(ContinuationStatus::kStartFailed,
                "no gait at " + options.parameter + " = " + format_number(options.from) +
                    " near the start guess");
  record(y);
  Eigen::VectorXd t;
  if (!branch.tangent(y, nullptr, sign, t))
    return done(ContinuationStatus::kStartFailed, "no tangent at the start point");
  if (options.away_from.size() == n + 1 && t.dot(y - options.away_from) < 0) t = -t;

  auto locate = [&](int kind, const Eigen::VectorXd& ya, const Eigen::VectorXd& ta, double s_end) {
    // The point on the branch at arclength s along the secant direction ta from ya.
    auto point_at = [&](double s, Eigen::VectorXd& ys) {
      ys = ya + s * ta;
      return branch.correct(ys, &ta, options.corrector_iterations + 4, options.tolerance, nullptr);
    };
    auto tau = [&](double s) {
      if (options.should_stop && options.should_stop()) throw std::runtime_error("stopped");
      Eigen::VectorXd ys;
      if (!point_at(s, ys)) throw LocateFailed("corrector failed while locating");
      return test_functions(branch.point(ys).multipliers)[kind];
    };
    std::uintmax_t iterations = 60;
    const auto bracket = boost::math::tools::toms748_solve(
        tau, 0.0, s_end, [](double a, double b) { return std::abs(b - a) <= 1e-9; }, iterations);
    Eigen::VectorXd ys;
    if (!point_at(0.5 * (bracket.first + bracket.second), ys)) return false;
    const BranchPoint b = reported(ys);
    if (!confirms(kind, b.multipliers)) return false;
    result.bifurcations.push_back({kind == 0   ? BifurcationType::kFold
                                   : kind == 1 ? BifurcationType::kPeriodDoubling
                                               : BifurcationType::kNeimarkSacker,
                                   b});
    return true;
  };

  double h = options.step;
  Eigen::VectorXd y_prev = y;
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_clock).count();
  };
  while (static_cast<int>(result.points.size()) < options.max_points) {
    if (options.should_stop && options.should_stop())
      return done(ContinuationStatus::kInterrupted,
                  "interrupted at " + options.parameter + " = " + format_number(y[n]));
    if (elapsed() > options.max_seconds)
      return done(ContinuationStatus::kTimeLimit,
                  "stopped at the time limit (continuation.max_seconds = " +
                      format_number(options.max_seconds) + ") at " + options.parameter + " = " +
                      format_number(y[n]));
    // Predictor and corrector.
    Eigen::VectorXd y_new;
    int iterations = 0;
    bool ok = false;
    if (options.method == ContinuationMethod::kArclength) {
      y_new = y + h * t;
      ok = branch.correct(y_new, &t, options.corrector_iterations, options.tolerance, &iterations);
    } else {
      // Secant predictor in x, a step h in lambda; the last step lands on `to` exactly.
      const double dl = sign * std::min(h, std::abs(options.to - y[n]));
      y_new = y;
      if (result.points.size() > 1 && y[n] != y_prev[n])
        y_new.head(n) += (y.head(n) - y_prev.head(n)) * (dl / (y[n] - y_prev[n]));
      y_new[n] = y[n] + dl;
      ok = branch.correct(y_new, nullptr, options.corrector_iterations, options.tolerance, &iterations);
    }
    // A period-k branch must not slide onto a period-d one (d | k) traversed k/d times: next
    // to a period doubling the two lie close together.
    if (ok && options.cycle_steps > 1)
      ok = minimal_period(*base, y_new.head(n), branch.params(y_new[n]), options.cycle_steps,
                          1e-7, integrator) == options.cycle_steps;
    Eigen::VectorXd t_new;
    if (ok) ok = branch.tangent(y_new, &t, sign, t_new);
    if (!ok) {
      ++result.corrector_failures;
      h *= 0.5;
      if (h < options.min_step)
        return done(ContinuationStatus::kStepTooSmall,
                    "the corrector failed down to the minimum step at " + options.parameter + " = " +
                        format_number(y[n]) + " (the gait ends, or falls, there)");
      continue;
    }
    // Past `to`: land exactly on it with the parameter fixed, and stop.
    const bool passed = sign * (y_new[n] - options.to) > 0;
    if (passed && options.method == ContinuationMethod::kArclength) {
      Eigen::VectorXd y_end = y + (y_new - y) * ((options.to - y[n]) / (y_new[n] - y[n]));
      y_end[n] = options.to;
      if (branch.correct(y_end, nullptr, options.corrector_iterations + 4, options.tolerance, nullptr))
        y_new = y_end;
    }
    // Copied, not referenced: record() may reallocate result.points.
    const Eigen::VectorXcd last_multipliers = result.points.back().multipliers;
    record(y_new);
    const Eigen::VectorXcd& now_multipliers = result.points.back().multipliers;
    if (options.locate_bifurcations && last_multipliers.size() && now_multipliers.size()) {
      const auto a = test_functions(last_multipliers), b = test_functions(now_multipliers);
      for (int kind = 0; kind < 3; ++kind) {
        if ((a[kind] > 0) == (b[kind] > 0)) continue;
        const Eigen::VectorXd secant = (y_new - y).normalized();
        try {
          locate(kind, y, secant, (y_new - y).norm());
        } catch (const LocateFailed&) {
          // Not located: the branch points on both sides are still reported.
        }
      }
      std::stable_sort(result.bifurcations.begin(), result.bifurcations.end(),
                       [&](const Bifurcation& u, const Bifurcation& v) {
                         return sign * u.point.parameter < sign * v.point.parameter;
                       });
    }
    y_prev = y;
    y = y_new;
    t = t_new;
    if (options.method == ContinuationMethod::kNatural ? y[n] == options.to : passed)
      return done(ContinuationStatus::kReachedEnd, "reached " + options.parameter + " = " +
                                                       format_number(options.to));
    if (y[n] < lo - 1e-12 || y[n] > hi + 1e-12)
      return done(ContinuationStatus::kLeftRange,
                  "the branch turned back (fold) and left the range at " + options.parameter +
                      " = " + format_number(y[n]));
    // Step size: grow on easy corrections, shrink on laborious ones.
    if (iterations <= 2)
      h = std::min(options.max_step, 1.5 * h);
    else if (iterations >= 5)
      h = std::max(options.min_step, 0.6 * h);
  }
  return done(ContinuationStatus::kMaxPoints,
              "stopped at continuation.max_points = " + std::to_string(options.max_points));
}

int minimal_period(const HybridModel& base, const Eigen::VectorXd& x, const Eigen::VectorXd& p,
                   int k, double tolerance, const IntegratorOptions& integrator) {
  Eigen::VectorXd xi = x;
  for (int d = 1; d < k; ++d) {
    const StepResult step = simulate_step(base, xi, p, integrator);
    if (!step.completed()) return k;
    xi = step.x_end;
    if (k % d == 0 && (xi - x).lpNorm<Eigen::Infinity>() <= tolerance) return d;
  }
  return k;
}

namespace {

// Of the section states of the orbit through x (a fixed point of the `steps`-step map),
// the one nearest `target`: each is a fixed point too, with the same multipliers.
Eigen::VectorXd nearest_orbit_point(const HybridModel& base, const Eigen::VectorXd& x,
                                    const Eigen::VectorXd& p, int steps, const Eigen::VectorXd& target,
                                    const IntegratorOptions& integrator) {
  Eigen::VectorXd best = x, xi = x;
  for (int s = 1; s < steps; ++s) {
    const StepResult step = simulate_step(base, xi, p, integrator);
    if (!step.completed()) break;
    xi = step.x_end;
    if ((xi - target).lpNorm<Eigen::Infinity>() < (best - target).lpNorm<Eigen::Infinity>()) best = xi;
  }
  return best;
}

// Real eigenvector of the multiplier of DP nearest -1.
bool flip_direction(const Eigen::MatrixXd& DP, Eigen::VectorXd& v, double& mu) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(DP);
  Eigen::Index best = -1;
  for (Eigen::Index i = 0; i < DP.rows(); ++i) {
    if (std::abs(es.eigenvalues()[i].imag()) > 1e-8) continue;
    if (best < 0 || std::abs(es.eigenvalues()[i].real() + 1) < std::abs(es.eigenvalues()[best].real() + 1))
      best = i;
  }
  if (best < 0) return false;
  mu = es.eigenvalues()[best].real();
  if (std::abs(mu + 1.0) > 0.5) return false;  // no multiplier near -1: nothing flips
  v = es.eigenvectors().col(best).real().normalized();
  return true;
}

}  // namespace

BranchSwitch switch_at_period_doubling(std::shared_ptr<const HybridModel> base,
                                       const Bifurcation& pd, const Eigen::VectorXd& p0,
                                       int index, int k, double direction,
                                       const IntegratorOptions& integrator, double nudge) {
  BranchSwitch out;
  out.cycle_steps = 2 * k;
  const auto k_model = k > 1 ? std::make_shared<RepeatedStepModel>(base, k) : base;
  const auto doubled = std::make_shared<RepeatedStepModel>(base, 2 * k);
  Eigen::VectorXd p = p0;
  p[index] = pd.point.parameter;
  const StepResult step = simulate_step(*k_model, pd.point.x, p, integrator, Sensitivity::kState);
  Eigen::VectorXd v;
  double mu = 0.0;
  if (!step.completed() || !flip_direction(step.dP_dx, v, mu)) {
    out.message = "no real multiplier near -1 at the period doubling";
    return out;
  }
  // The doubled cycle's amplitude grows like sqrt(|lambda - lambda*|): small nudges of the
  // parameter with perturbations of matching size, on the continuation's side first.
  double best = std::numeric_limits<double>::infinity();
  for (double dl : {nudge, 3 * nudge, -nudge, -3 * nudge}) {
    if (out.ok) break;  // a side that works is kept
    for (double eps : {3e-3, -3e-3, 1e-2, -1e-2, 3e-2, -3e-2}) {
      Eigen::VectorXd q = p;
      q[index] = pd.point.parameter + direction * dl;
      const Eigen::VectorXd guess = pd.point.x + eps * v;
      const auto fp = find_fixed_point_newton(*doubled, guess, q, NewtonOptions{}, integrator);
      if (!fp.converged()) continue;
      if (minimal_period(*base, fp.x, q, 2 * k, 1e-7, integrator) != 2 * k) continue;
      const Stability s = analyze_stability_on_section(fp.dP_dx, fp.section_basis);
      double distance = std::numeric_limits<double>::infinity();
      for (Eigen::Index i = 0; i < s.section_multipliers.size(); ++i)
        distance = std::min(distance, std::abs(s.section_multipliers[i] - 1.0));
      if (distance >= best) continue;
      best = distance;
      out.ok = true;
      // Newton may land on any point of the doubled orbit; the one next to the doubling
      // continues from there (and orients the branch's first step away from it).
      out.x = nearest_orbit_point(*base, fp.x, q, 2 * k, pd.point.x, integrator);
      out.parameter = q[index];
      out.message = "period-" + std::to_string(2 * k) + " gait at " + format_number(q[index]) +
                    " (flip multiplier at the doubling " + format_number(mu) +
                    "; its multiplier nearest +1 is " + format_number(1.0 - distance) + " away)";
    }
  }
  if (out.ok) return out;
  out.message = "no period-" + std::to_string(2 * k) + " gait found next to the period doubling";
  return out;
}

FixedPointResult find_period_k_gait(std::shared_ptr<const HybridModel> base,
                                    const Eigen::VectorXd& guess, const Eigen::VectorXd& p, int k,
                                    const NewtonOptions& newton, const IntegratorOptions& integrator) {
  const auto model = k > 1 ? std::make_shared<RepeatedStepModel>(base, k) : base;
  FixedPointResult fp = find_fixed_point_newton(*model, guess, p, newton, integrator);
  if (!fp.converged() || k == 1) return fp;
  const int d = minimal_period(*base, fp.x, p, k, 1e-7, integrator);
  if (d == k) return fp;
  // A period-d gait traversed k/d times: restart along its flip direction.
  const auto d_model = d > 1 ? std::make_shared<RepeatedStepModel>(base, d) : base;
  const StepResult step = simulate_step(*d_model, fp.x, p, integrator, Sensitivity::kState);
  Eigen::VectorXd v;
  double mu = 0.0;
  const bool flipped = step.completed() && flip_direction(step.dP_dx, v, mu);
  if (flipped) {
    for (double eps : {1e-2, -1e-2, 3e-2, -3e-2, 1e-1, -1e-1}) {
      FixedPointResult retry = find_fixed_point_newton(*model, fp.x + eps * v, p, newton, integrator);
      if (retry.converged() && minimal_period(*base, retry.x, p, k, 1e-7, integrator) == k) {
        retry.message += "; the first solve gave a period-" + std::to_string(d) +
                         " gait; restarted along its multiplier " + format_number(mu);
        return retry;
      }
    }
  }
  fp.status = SolveStatus::kGuessFailed;
  fp.message = "the " + std::to_string(k) + "-step solve converged to a period-" +
               std::to_string(d) + " gait traversed " + std::to_string(k / d) + " times, and " +
               (flipped ? "none was found along its flip direction (multiplier " + format_number(mu) + ")"
                        : std::string("that gait has no multiplier near -1 to leave it by"));
  return fp;
}

}  // namespace gaitcycle
