#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/simulation.hpp"
#include "report.hpp"

namespace gaitcycle::cli {

int run_simulate(const SimulateArgs& args) {
  if (args.steps < 1)
    throw InvalidInput("--steps " + std::to_string(args.steps) + ": must be an integer >= 1");
  const Problem problem =
      load_problem_file(args.problem, cli_registry(), parse_overrides(args.sets));
  const Eigen::VectorXd x0 = initial_state(problem, args.state);
  const ModelInfo& info = problem.model->info();

  std::ostringstream csv;
  csv.precision(17);
  csv << "time,step,phase";
  for (const auto& name : info.state_names) csv << "," << name;
  csv << "\n";
  const TrajectoryRecorder recorder = [&](const TrajectorySample& s) {
    csv << s.time << "," << s.step << "," << s.phase;
    for (int i = 0; i < info.state_dim(); ++i) csv << "," << s.x[i];
    csv << "\n";
  };
  const WalkResult walk = simulate_walk(*problem.model, x0, problem.params, args.steps,
                                        problem.integrator, args.out.empty() ? nullptr : &recorder);
  if (!args.out.empty()) write_file_atomically(args.out, csv.str());
  if (args.json)
    std::cout << walk_json(problem, x0, walk).dump(2) << "\n";
  else
    print_walk(std::cout, problem, x0, walk);
  // A fall is a result of the simulation, not an error: exit 0 and say so in the output.
  return kExitOk;
}

}  // namespace gaitcycle::cli
