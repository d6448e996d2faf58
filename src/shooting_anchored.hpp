#pragma once
// Internal: the anchored two-stage shooting solve alone, for the global search's polish.
// The search calls it after Newton has failed from a candidate, so the public solve's
// first route (Newton, then the square problem, kept when they agree) would only repeat
// that failure and spend a square solve; the search wants the gait nearest its candidate.

#include <Eigen/Core>

#include "gaitcycle/shooting.hpp"

namespace gaitcycle::detail {

/// solve_gait_multiple_shooting(model, guess, p, options, integrator) without its first
/// route: the two-stage solve anchored to the guess (or the square / referenced solve when
/// options say so), from the guess's simulated step.
ShootingResult solve_gait_anchored(const HybridModel& model, const Eigen::VectorXd& guess,
                                   const Eigen::VectorXd& p, const ShootingOptions& options,
                                   const IntegratorOptions& integrator);

}  // namespace gaitcycle::detail
