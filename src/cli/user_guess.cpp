#include "user_guess.hpp"

#include "cli_common.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"

namespace gaitcycle::cli {

UserGuess user_guess(const Problem& problem, const FindArgs& args) {
  UserGuess guess;
  guess.state = initial_state(problem, args.state);
  if (args.state) {
    guess.origin = "--state";
    guess.params = problem.params;
  } else {
    guess.origin = "guess.state";
    guess.params = problem.file_params;
    guess.period = problem.guess_period;
  }
  if (args.period) guess.period = *args.period;  // checked > 0 with the flag
  return guess;
}

}  // namespace gaitcycle::cli
