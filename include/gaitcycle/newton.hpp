#pragma once
/// @file
/// Newton's method on the step map: solves P(x) - x = 0 in the full state space with the
/// exact Jacobian DP - I (DP from the variational equations and saltation). DP has a zero
/// multiplier along the flow, so DP - I is regular unless a multiplier is +1 (a fold).
/// Steps are damped by halving when the trial step falls or does not reduce |P(x) - x|.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/hybrid_model.hpp"
#include "gaitcycle/simulation.hpp"

namespace gaitcycle {

/// Settings of find_fixed_point_newton().
struct NewtonOptions {
  int max_iterations = 30;  ///< Newton iterations at most
  /// Converged when max |P(x) - x| <= tolerance. With integration tolerances of 1e-10 the
  /// map itself is accurate to about 1e-10; the default asks for the iteration to be that
  /// close to the computed map's fixed point.
  double tolerance = 1e-11;
  int max_halvings = 10;  ///< line-search halvings per iteration before giving up
  void validate() const;  ///< throws InvalidInput naming the field
};

/// How a Newton solve ended.
enum class SolveStatus {
  kConverged,         ///< max |P(x) - x| <= NewtonOptions::tolerance
  kMaxIterations,     ///< iterations ran out
  kGuessFailed,       ///< the step from the guess itself falls or fails
  kLineSearchFailed,  ///< no damped step reduced the residual (or every one fell)
  kSingular,          ///< DP - I singular (a multiplier at +1)
};

/// Short identifier, e.g. "converged".
const char* to_string(SolveStatus status);

/// The outcome of a fixed-point solve.
struct FixedPointResult {
  SolveStatus status = SolveStatus::kMaxIterations;  ///< how the solve ended
  std::string message;       ///< what happened, for people
  Eigen::VectorXd x;         ///< last iterate (the fixed point if converged), size n
  double period = 0.0;       ///< step period at x
  double residual = 0.0;     ///< max |P(x) - x|
  int iterations = 0;        ///< Newton iterations taken
  double seconds = 0.0;      ///< wall-clock time
  Eigen::MatrixXd dP_dx;     ///< n x n step-map Jacobian at x
  Eigen::MatrixXd section_basis;  ///< the section's tangent space at x (StepResult's)
  std::vector<double> residual_history;  ///< one per iterate, from the guess
  /// Whether x is a fixed point (status kConverged).
  bool converged() const { return status == SolveStatus::kConverged; }
};

/// Newton's method on P(x) - x = 0 from `guess` (size n) at parameters `p` (size m). Takes
/// no lock: concurrent solves run in parallel. Throws InvalidInput on bad options or sizes;
/// not converging is a status.
FixedPointResult find_fixed_point_newton(const HybridModel& model, const Eigen::VectorXd& guess,
                                         const Eigen::VectorXd& p, const NewtonOptions& options,
                                         const IntegratorOptions& integrator);

}  // namespace gaitcycle
