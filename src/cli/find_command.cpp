#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/shooting.hpp"
#include "gaitcycle/stability.hpp"
#include "report.hpp"

namespace gaitcycle::cli {
namespace {

FoundGait solve_newton(const Problem& problem, const Eigen::VectorXd& guess) {
  const FixedPointResult fp = find_fixed_point_newton(*problem.model, guess, problem.params,
                                                      problem.newton, problem.integrator);
  FoundGait g;
  g.converged = fp.converged();
  g.solver = "newton";
  g.status = to_string(fp.status);
  g.message = fp.message;
  g.x = fp.x;
  g.period = fp.period;
  g.residual = fp.residual;
  g.iterations = fp.iterations;
  g.seconds = fp.seconds;
  g.dP_dx = fp.dP_dx;
  return g;
}

// The period guess: the file's, else the period of an event simulation of the guess.
double period_guess(const Problem& problem, const Eigen::VectorXd& guess) {
  if (problem.guess_period) return *problem.guess_period;
  const StepResult probe = simulate_step(*problem.model, guess, problem.params, problem.integrator);
  if (probe.completed()) return probe.period;
  throw InvalidInput(problem.source + ": 'guess.period' is missing and the guess state does not "
                     "complete a step to estimate it (" + probe.message + ")");
}

FoundGait solve_ipopt(const Problem& problem, const Eigen::VectorXd& guess, int segments) {
  ShootingOptions options = problem.shooting;
  if (segments != -1) options.segments = segments;
  const ShootingResult r =
      solve_gait_multiple_shooting(*problem.model, guess, period_guess(problem, guess),
                                   problem.params, options, problem.integrator);
  FoundGait g;
  g.converged = r.converged();
  g.solver = "ipopt";
  g.status = to_string(r.status);
  g.message = r.message;
  g.x = r.x;
  g.period = r.period;
  g.phase_durations = r.phase_durations;
  g.residual = r.residual;
  g.iterations = r.iterations;
  g.seconds = r.seconds;
  g.dP_dx = r.dP_dx;
  g.solver_details = {{"ipopt_status", r.ipopt_status},
                      {"constraint_violation", r.constraint_violation},
                      {"segments", options.segments}};
  return g;
}

}  // namespace

int run_find(const FindArgs& args) {
  if (args.solver != "ipopt" && args.solver != "newton")
    throw InvalidInput("--solver '" + args.solver + "': accepted: ipopt, newton");
  if (args.segments != -1 && args.segments < 1)
    throw InvalidInput("--segments " + std::to_string(args.segments) + ": must be an integer >= 1");
  const Problem problem =
      load_problem_file(args.problem, cli_registry(), parse_overrides(args.sets));
  const Eigen::VectorXd guess = initial_state(problem, args.state);

  const FoundGait gait = args.solver == "newton" ? solve_newton(problem, guess)
                                                 : solve_ipopt(problem, guess, args.segments);
  if (!gait.converged) {
    std::cerr << "gaitcycle find: no gait: " << problem.source << ": " << gait.solver << " "
              << gait.status << ": " << gait.message << "\n";
    return kExitNoGait;
  }
  const Stability stability = analyze_stability(*problem.model, gait.x, problem.params, gait.dP_dx);
  if (args.json)
    std::cout << gait_json(problem, gait, stability).dump(2) << "\n";
  else
    print_gait(std::cout, problem, gait, stability);
  return kExitOk;
}

}  // namespace gaitcycle::cli
