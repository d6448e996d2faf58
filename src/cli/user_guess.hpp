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
  /// Empty, or how the state given was moved onto the model's section (its dependent
  /// coordinates completed from the others), for the answer's note.
  std::string section_note;
};

/// `state` is --state (of the model's size, checked by its parser), `period` --period
/// (> 0, checked likewise). A state off the model's section is projected onto it
/// (HybridModel::complete_section_state) and section_note says so (a state the model cannot
/// complete is kept as given). Throws InvalidInput when there is no guess at all.
UserGuess user_guess(const Problem& problem, const std::optional<Eigen::VectorXd>& state,
                     std::optional<double> period);

}  // namespace gaitcycle::cli
