#include "gaitcycle/guess_check.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "format.hpp"
#include "gaitcycle/repeated_step_model.hpp"

namespace gaitcycle {
namespace {

// Max-norm distance from x0 to the answer's gait: for a cycle of a RepeatedStepModel, to
// the nearest of its base steps' starts (a cycle is the same gait whichever step it starts
// from); else to x_star.
double distance_to_gait(const HybridModel& model, const Eigen::VectorXd& x0,
                        const Eigen::VectorXd& x_star, const Eigen::VectorXd& p,
                        const IntegratorOptions& integrator) {
  double distance = (x_star - x0).lpNorm<Eigen::Infinity>();
  const auto* cycle = dynamic_cast<const RepeatedStepModel*>(&model);
  if (!cycle) return distance;
  Eigen::VectorXd x = x_star;
  for (int shift = 1; shift < cycle->steps(); ++shift) {
    const StepResult step = simulate_step(cycle->base(), x, p, integrator);
    if (!step.completed()) break;
    x = step.x_end;
    distance = std::min(distance, (x - x0).lpNorm<Eigen::Infinity>());
  }
  return distance;
}

}  // namespace

GuessComparison compare_with_guess(const HybridModel& model, const Eigen::VectorXd& x0,
                                   const Eigen::VectorXd& x_star, double period_star,
                                   const Eigen::VectorXd& p, std::optional<double> period_asked,
                                   const IntegratorOptions& integrator) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  GuessComparison c;
  c.distance = distance_to_gait(model, x0, x_star, p, integrator);
  c.expected = kNaN;
  c.guess_defect = kNaN;
  const StepResult step = simulate_step(model, x0, p, integrator, Sensitivity::kState);
  if (step.completed()) {
    const Eigen::VectorXd F = step.x_end - x0;
    c.guess_defect = F.lpNorm<Eigen::Infinity>();
    const Eigen::Index n = x0.size();
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(step.dP_dx - Eigen::MatrixXd::Identity(n, n));
    if (lu.isInvertible()) c.expected = lu.solve(-F).lpNorm<Eigen::Infinity>();
  }
  std::string note;
  if (std::isnan(c.expected)) {
    c.far = c.distance > kFarFloor;
    if (c.far)
      note = "the guess does not complete a step" +
             std::string(step.completed() ? " with a regular DP - I" : " (" + step.message + ")") +
             ", so it predicts no gait; the gait found is " + format_number(c.distance) +
             " (max norm) from it";
  } else {
    c.far = c.distance > kFarFactor * c.expected + kFarFloor;
    if (c.far)
      note = "the gait found is " + format_number(c.distance) +
             " (max norm) from the guess, while the guess's defect max |P(x0) - x0| = " +
             format_number(c.guess_defect) + " puts the nearest gait about " +
             format_number(c.expected) + " from it: this may not be the gait you meant";
  }
  if (period_asked && *period_asked > 0) {
    c.period_differs = std::abs(period_star - *period_asked) > kPeriodTolerance * *period_asked;
    if (c.period_differs)
      note += std::string(note.empty() ? "" : "; ") + "its period " + format_number(period_star) +
              " is not the period asked for (" + format_number(*period_asked) + ")";
  }
  c.note = note;
  return c;
}

}  // namespace gaitcycle
