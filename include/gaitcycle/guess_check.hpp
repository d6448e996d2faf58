#pragma once
/// @file
/// Whether a solver's answer is the gait its guess pointed at. A guess is the user's
/// question: a gait far from it, or with another period, answers a different question
/// even though it is a gait. The guess's own defect says how far the nearest gait should
/// be: one Newton step on P(x) - x = 0 from the guess, |(DP - I)^-1 (P(x0) - x0)|.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "gaitcycle/hybrid_model.hpp"
#include "gaitcycle/simulation.hpp"

namespace gaitcycle {

/// The answer's distance from the guess, against what the guess's defect predicts.
struct GuessComparison {
  /// max |x* - x0|; for a RepeatedStepModel's cycle, to the nearest of its K steps' starts
  double distance = 0.0;
  /// Max-norm length of one Newton step from the guess; NaN when the guess does not
  /// complete a step (or DP - I is singular there), so that nothing is predicted.
  double expected = 0.0;
  double guess_defect = 0.0;    ///< max |P(x0) - x0| (NaN if the guess falls)
  bool far = false;             ///< distance > kFarFactor * expected + kFarFloor
  bool period_differs = false;  ///< the answer's period is off the period asked for
  std::string note;             ///< empty unless far or period_differs: what to tell the user
};

/// A gait further than this multiple of one Newton step (plus kFarFloor) is "far": near a
/// gait Newton converges quadratically, so the whole path is within a few percent of the
/// first step; a factor 4 leaves room for guesses well inside but not near the basin.
inline constexpr double kFarFactor = 4.0;
/// Below this (max norm) an answer is never far: solver tolerance scale.
inline constexpr double kFarFloor = 1e-6;
/// A period further than this fraction from the one asked for is another gait's (the long
/// and short gaits of the walkers differ by 20-30%; one gait's period moves by under 1%
/// between guesses in its basin).
inline constexpr double kPeriodTolerance = 0.05;

/// Compares the answer x_star (period period_star) with the guess x0 and, if the user gave
/// one, the period asked for.
GuessComparison compare_with_guess(const HybridModel& model, const Eigen::VectorXd& x0,
                                   const Eigen::VectorXd& x_star, double period_star,
                                   const Eigen::VectorXd& p, std::optional<double> period_asked,
                                   const IntegratorOptions& integrator);

}  // namespace gaitcycle
