#pragma once
// The guess a user gives `find`: a state (--state, or the file's guess.state), the period
// asked for (--period, or the file's guess.period, which belongs to guess.state only), and
// the parameters the guess belongs to (the run's for --state, the file's own for
// guess.state, before any --set).

#include <Eigen/Core>
#include <optional>
#include <string>

#include "gaitcycle/problem.hpp"

namespace gaitcycle::cli {

struct UserGuess {
  Eigen::VectorXd state;
  std::optional<double> period;  ///< asked for; otherwise the guess's own simulated step
  Eigen::VectorXd params;        ///< where the guess belongs
  std::string origin;            ///< "--state" or "guess.state"
};

/// `state` is --state (of the model's size, checked by its parser), `period` --period
/// (> 0, checked likewise). Throws InvalidInput when there is no guess at all.
UserGuess user_guess(const Problem& problem, const std::optional<Eigen::VectorXd>& state,
                     std::optional<double> period);

}  // namespace gaitcycle::cli
