#include "default_gait.hpp"

#include "gaitcycle/gait_search.hpp"
#include "solvers.hpp"

namespace gaitcycle::cli {

std::optional<FoundGait> default_gait(const Problem& problem, std::string& warm_start,
                                      std::string& failure) {
  if (problem.guess_state) {
    warm_start = "guess";
    FoundGait gait = solve_ipopt(problem, *problem.guess_state, problem.guess_period);
    if (gait.converged) return gait;
    failure = gait.solver + " " + gait.status + ": " + gait.message;
    return std::nullopt;
  }
  warm_start = "search";
  const SearchResult search = find_all_gaits(*problem.model, problem.params, problem.search,
                                             problem.shooting, problem.integrator);
  if (search.gaits.empty()) {
    failure = search.message;
    return std::nullopt;
  }
  const Gait* best = &search.gaits.front();  // the most stable: smallest largest multiplier
  for (const Gait& g : search.gaits)
    if (g.stability.max_abs_multiplier < best->stability.max_abs_multiplier) best = &g;
  FoundGait gait;
  gait.converged = true;
  gait.solver = "ipopt";
  gait.status = "converged";
  gait.message = search.message;
  gait.x = best->x;
  gait.period = best->period;
  gait.phase_durations = best->phase_durations;
  gait.residual = best->residual;
  gait.seconds = search.seconds;
  gait.dP_dx = best->dP_dx;
  return gait;
}

}  // namespace gaitcycle::cli
