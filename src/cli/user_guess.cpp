#include "user_guess.hpp"

#include "echo.hpp"
#include "gaitcycle/errors.hpp"

namespace gaitcycle::cli {

UserGuess user_guess(const Problem& problem, const std::optional<Eigen::VectorXd>& state,
                     std::optional<double> period) {
  UserGuess guess;
  if (state) {
    guess.state = *state;
    guess.origin = "--state";
    guess.params = problem.params;
  } else if (problem.guess_state) {
    guess.state = *problem.guess_state;
    guess.origin = "guess.state";
    guess.params = problem.file_params;
    guess.period = problem.guess_period;
  } else {
    const int n = problem.model->info().state_dim();
    throw InvalidInput(echo_path(problem.source) +
                       ": guess.state: missing, and no --state given (accepted: " +
                       std::to_string(n) + " numbers, the state just after heel strike)");
  }
  if (period) guess.period = *period;
  return guess;
}

}  // namespace gaitcycle::cli
