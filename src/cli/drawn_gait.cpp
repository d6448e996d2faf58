#include "drawn_gait.hpp"

#include <cstdio>

#include "cli_common.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/repeated_step_model.hpp"
#include "plot_text.hpp"
#include "solvers.hpp"
#include "user_guess.hpp"

namespace gaitcycle::cli {
namespace {

std::string gait_title(const HybridModel& model, const Eigen::VectorXd& p, int cycle_steps) {
  const ModelInfo& info = model.info();
  std::vector<std::string> names;
  for (const ParameterSpec& s : info.parameters) names.push_back(s.name);
  std::string title = enhanced_literal(info.name) + ", " + parameters_text(names, p);
  if (cycle_steps > 1) title += ", period-" + std::to_string(cycle_steps) + " gait";
  return title;
}

DrawnGait make(const Problem& problem, const Eigen::VectorXd& x, double period,
               const Stability& stability) {
  DrawnGait g;
  g.owner = problem.model;
  g.model = problem.model.get();
  if (const auto* cycle = dynamic_cast<const RepeatedStepModel*>(g.model)) {
    g.model = &cycle->base();
    g.cycle_steps = cycle->steps();
  }
  g.params = problem.params;
  g.integrator = problem.integrator;
  g.x = x;
  g.period = period;
  g.multipliers = stability.section_multipliers;
  g.stable = stability.stable;
  g.title = gait_title(*g.model, g.params, g.cycle_steps);
  return g;
}

}  // namespace

DrawnGait drawn_gait(const Problem& problem, const FoundGait& gait, const Stability& stability) {
  return make(problem, gait.x, gait.period, stability);
}

DrawnGaitAnswer find_drawn_gait(const Problem& problem, const std::optional<std::string>& state,
                                const std::string& solver) {
  DrawnGaitAnswer answer;
  if (state || problem.guess_state) {
    std::optional<Eigen::VectorXd> x;
    if (state) x = parse_state(*state, problem.model->info().state_dim(), "--state");
    const UserGuess guess = user_guess(problem, x, std::nullopt);
    const FoundGait gait = solve_with(solver, problem, guess.state, guess.period);
    if (!gait.converged) {
      answer.failure = gait.solver + " " + gait.status + ": " + gait.message;
      return answer;
    }
    answer.gait = make(problem, gait.x, gait.period,
                       analyze_stability(*problem.model, gait.x, problem.params, gait.dP_dx));
  } else {
    if (solver == "newton")
      throw InvalidInput(problem.source + ": no guess.state and no --state: the search polishes "
                         "its candidates with ipopt; drop --solver newton");
    const SearchResult search = find_all_gaits(*problem.model, problem.params, problem.search,
                                               problem.shooting, problem.integrator);
    if (search.gaits.empty()) {
      answer.failure = search.message;
      return answer;
    }
    // As `find` does: the most stable gait (smallest largest multiplier).
    const Gait* best = &search.gaits.front();
    for (const Gait& g : search.gaits)
      if (g.stability.max_abs_multiplier < best->stability.max_abs_multiplier) best = &g;
    answer.gait = make(problem, best->x, best->period, best->stability);
  }
  answer.ok = true;
  return answer;
}

WalkTrace trace_walk(const DrawnGait& gait, int steps, double output_dt) {
  WalkTrace trace;
  IntegratorOptions options = gait.integrator;
  options.output_dt = output_dt;
  const TrajectoryRecorder recorder = [&](const TrajectorySample& s) {
    trace.samples.push_back({s.time, s.step, s.phase, Eigen::Map<const Eigen::VectorXd>(s.x, s.dim)});
  };
  trace.walk = simulate_walk(*gait.model, gait.x, gait.params, steps, options, &recorder);
  return trace;
}

std::string gait_summary(const DrawnGait& gait) {
  char period[64];
  std::snprintf(period, sizeof period, "%.5g", gait.period);
  return std::string("period ") + period + ", " + (gait.stable ? "stable" : "unstable");
}

std::string fall_note(const WalkTrace& trace, int steps) {
  if (trace.walk.completed()) return "";
  return " (" + enhanced_literal(std::string(to_string(trace.walk.status))) + " in step " +
         std::to_string(trace.walk.steps_completed + 1) + " of " + std::to_string(steps) + ")";
}

}  // namespace gaitcycle::cli
