#include "solvers.hpp"

#include "gaitcycle/newton.hpp"
#include "gaitcycle/shooting.hpp"

namespace gaitcycle::cli {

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
  g.section_basis = fp.section_basis;
  return g;
}

FoundGait solve_ipopt(const Problem& problem, const Eigen::VectorXd& guess,
                      std::optional<double> period) {
  const ShootingResult r =
      period ? solve_gait_multiple_shooting(*problem.model, guess, *period, problem.params,
                                            problem.shooting, problem.integrator)
             : solve_gait_multiple_shooting(*problem.model, guess, problem.params,
                                            problem.shooting, problem.integrator);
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
  g.section_basis = r.section_basis;
  g.solver_details = {{"ipopt_status", r.ipopt_status},
                      {"constraint_violation", r.constraint_violation},
                      {"segments", problem.shooting.segments}};
  return g;
}

FoundGait solve_with(const std::string& solver, const Problem& problem, const Eigen::VectorXd& guess,
                     std::optional<double> period) {
  return solver == "newton" ? solve_newton(problem, guess) : solve_ipopt(problem, guess, period);
}

}  // namespace gaitcycle::cli
