#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/stability.hpp"
#include "report.hpp"

namespace gaitcycle::cli {

int run_find(const FindArgs& args) {
  const Problem problem =
      load_problem_file(args.problem, cli_registry(), parse_overrides(args.sets));
  const Eigen::VectorXd guess = initial_state(problem, args.state);
  const HybridModel& model = *problem.model;

  const FixedPointResult fp =
      find_fixed_point_newton(model, guess, problem.params, problem.newton, problem.integrator);
  if (!fp.converged()) {
    std::cerr << "gaitcycle find: no gait: " << problem.source << ": Newton " << to_string(fp.status)
              << ": " << fp.message << "\n";
    return kExitNoGait;
  }
  const Stability stability = analyze_stability(model, fp.x, problem.params, fp.dP_dx);
  if (args.json) {
    std::cout << gait_json(problem, fp, stability).dump(2) << "\n";
  } else {
    print_gait(std::cout, problem, fp, stability);
  }
  return kExitOk;
}

}  // namespace gaitcycle::cli
