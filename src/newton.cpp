#include "gaitcycle/newton.hpp"

#include <Eigen/LU>
#include <chrono>
#include <cmath>

#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "limits.hpp"

namespace gaitcycle {

void NewtonOptions::validate() const {
  schema::check("newton.max_iterations", std::int64_t{max_iterations}, limits::kNewtonIterations);
  schema::check("newton.tolerance", tolerance, limits::kNewtonTolerance);
  schema::check("newton.max_halvings", std::int64_t{max_halvings}, limits::kNewtonHalvings);
}

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged: return "converged";
    case SolveStatus::kMaxIterations: return "max_iterations";
    case SolveStatus::kGuessFailed: return "guess_failed";
    case SolveStatus::kLineSearchFailed: return "line_search_failed";
    case SolveStatus::kSingular: return "singular";
  }
  return "unknown";
}

FixedPointResult find_fixed_point_newton(const HybridModel& model, const Eigen::VectorXd& guess,
                                         const Eigen::VectorXd& p, const NewtonOptions& options,
                                         const IntegratorOptions& integrator) {
  options.validate();
  integrator.validate();
  check_dimensions(model, guess, p, "guess state");
  const auto start = std::chrono::steady_clock::now();
  const Eigen::Index n = guess.size();
  FixedPointResult out;
  auto done = [&](SolveStatus status, std::string message) {
    out.status = status;
    out.message = std::move(message);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
  };

  Eigen::VectorXd x = guess;
  StepResult step = simulate_step(model, x, p, integrator, Sensitivity::kState);
  if (!step.completed())
    return done(SolveStatus::kGuessFailed, "the guess falls (its step does not complete): " + step.message);
  Eigen::VectorXd F = step.x_end - x;
  auto accept = [&](const Eigen::VectorXd& xi, const StepResult& si) {
    out.x = xi;
    out.period = si.period;
    out.residual = (si.x_end - xi).lpNorm<Eigen::Infinity>();
    out.dP_dx = si.dP_dx;
    out.section_basis = si.section_basis;
    out.residual_history.push_back(out.residual);
  };
  accept(x, step);

  for (int it = 0; it < options.max_iterations; ++it) {
    if (out.residual <= options.tolerance)
      return done(SolveStatus::kConverged, "converged: max |P(x) - x| = " +
                                               format_number(out.residual));
    const Eigen::MatrixXd J = step.dP_dx - Eigen::MatrixXd::Identity(n, n);
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(J);
    if (!lu.isInvertible())
      return done(SolveStatus::kSingular, "DP - I is singular at iteration " + std::to_string(it) +
                                              " (a multiplier at +1)");
    const Eigen::VectorXd dx = lu.solve(-F);
    double lambda = 1.0;
    bool improved = false;
    for (int h = 0; h <= options.max_halvings; ++h, lambda *= 0.5) {
      const Eigen::VectorXd trial = x + lambda * dx;
      StepResult trial_step = simulate_step(model, trial, p, integrator, Sensitivity::kState);
      if (!trial_step.completed()) continue;
      const Eigen::VectorXd trial_F = trial_step.x_end - trial;
      // Accept any decrease; near convergence the full step always decreases quadratically.
      if (trial_F.lpNorm<Eigen::Infinity>() < out.residual) {
        x = trial;
        step = std::move(trial_step);
        F = trial_F;
        improved = true;
        break;
      }
    }
    out.iterations = it + 1;
    if (!improved)
      return done(SolveStatus::kLineSearchFailed,
                  "no damped Newton step reduced max |P(x) - x| = " + format_number(out.residual) +
                      " at iteration " + std::to_string(it + 1));
    accept(x, step);
  }
  if (out.residual <= options.tolerance)
    return done(SolveStatus::kConverged,
                "converged: max |P(x) - x| = " + format_number(out.residual));
  return done(SolveStatus::kMaxIterations,
              "no convergence in " + std::to_string(options.max_iterations) +
                  " iterations: max |P(x) - x| = " + format_number(out.residual));
}

}  // namespace gaitcycle
