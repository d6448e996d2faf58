#include "user_guess.hpp"

#include <algorithm>
#include <cmath>

#include "echo.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"

namespace gaitcycle::cli {
namespace {

// A coordinate this close to its section value is on the section: a state typed with ten
// significant digits, or written by gaitcycle itself, is within it.
constexpr double kOnSection = 1e-9;

// Moves `guess.state` onto the model's section at the run's parameters (where it is
// solved); says which coordinates moved.
void project_onto_section(const Problem& problem, UserGuess& guess) {
  const ModelInfo& info = problem.model->info();
  Eigen::VectorXd x = guess.state;
  // A state the model cannot complete (e.g. standing, theta_st = 0: no heel strike there)
  // is left to the solvers, which say what they make of it.
  if (!problem.model->complete_section_state(x.data(), problem.params.data()) || !x.allFinite())
    return;
  std::string moved;
  for (int i : info.section_dependent)
    if (std::abs(x[i] - guess.state[i]) > kOnSection * std::max(1.0, std::abs(x[i])))
      moved += (moved.empty() ? "" : ", ") + info.state_names[i] + " " +
               format_number(guess.state[i]) + " projected to " + format_number(x[i]);
  if (!moved.empty())
    guess.section_note = "the guess (" + guess.origin + ") is off the model's section: " + moved +
                         " (the section fixes it from the other coordinates)";
  guess.state = x;
}

}  // namespace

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
  project_onto_section(problem, guess);
  return guess;
}

}  // namespace gaitcycle::cli
