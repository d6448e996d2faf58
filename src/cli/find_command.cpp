#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/continuation.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/repeated_step_model.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/shooting.hpp"
#include "gaitcycle/stability.hpp"
#include "gaitcycle/warm_start.hpp"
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

FoundGait solve_ipopt(const Problem& problem, const Eigen::VectorXd& guess, double period,
                      int segments) {
  ShootingOptions options = problem.shooting;
  if (segments != -1) options.segments = segments;
  const ShootingResult r = solve_gait_multiple_shooting(*problem.model, guess, period,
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

FoundGait from_search(const Gait& gait, const SearchResult& search) {
  FoundGait g;
  g.converged = true;
  g.solver = "ipopt";
  g.status = "converged";
  g.message = search.message;
  g.x = gait.x;
  g.period = gait.period;
  g.phase_durations = gait.phase_durations;
  g.residual = gait.residual;
  g.seconds = search.seconds;
  g.dP_dx = gait.dP_dx;
  return g;
}

// The warm start: what the user asked for, else the guess if there is one, else search.
std::string choose_warm_start(const FindArgs& args, const Problem& problem) {
  if (!args.warm_start.empty()) {
    if (args.warm_start != "guess" && args.warm_start != "ivp" && args.warm_start != "search")
      throw InvalidInput("--warm-start '" + args.warm_start + "': accepted: guess, ivp, search");
    if (args.all && args.warm_start != "search")
      throw InvalidInput("--all finds every gait with --warm-start search, not '" +
                         args.warm_start + "'");
    return args.warm_start;
  }
  if (args.all) return "search";
  return (problem.guess_state || !args.state.empty()) ? "guess" : "search";
}

// The K section states and step periods of a period-K gait of the base model.
nlohmann::ordered_json cycle_json(const RepeatedStepModel& cycle, const Eigen::VectorXd& x,
                                  const Eigen::VectorXd& p, const IntegratorOptions& integrator) {
  const BranchPoint b = make_branch_point(cycle, x, p, 0.0, integrator);
  const StepResult step = simulate_step(cycle, x, p, integrator);
  nlohmann::ordered_json states = nlohmann::ordered_json::array();
  states.push_back(std::vector<double>(x.data(), x.data() + x.size()));
  for (const Event& e : step.events)
    if (cycle.ends_step(e.phase) && static_cast<int>(states.size()) < cycle.steps())
      states.push_back(std::vector<double>(e.x_plus.data(), e.x_plus.data() + e.x_plus.size()));
  return {{"cycle_steps", cycle.steps()}, {"section_states", states}, {"step_periods", b.step_periods}};
}

int no_gait(const Problem& problem, const std::string& what) {
  std::cerr << "gaitcycle find: no gait: " << problem.source << ": " << what << "\n";
  return kExitNoGait;
}

}  // namespace

int run_find(const FindArgs& args) {
  if (args.solver != "ipopt" && args.solver != "newton")
    throw InvalidInput("--solver '" + args.solver + "': accepted: ipopt, newton");
  if (args.segments != -1 && args.segments < 1)
    throw InvalidInput("--segments " + std::to_string(args.segments) + ": must be an integer >= 1");
  if (args.seed < -1)
    throw InvalidInput("--seed " + std::to_string(args.seed) + ": must be an integer >= 0");
  Problem problem = load_problem_file(args.problem, cli_registry(), parse_overrides(args.sets));
  if (args.seed >= 0) problem.search.seed = static_cast<unsigned>(args.seed);
  if (args.segments != -1) problem.shooting.segments = args.segments;
  const std::string warm_start = choose_warm_start(args, problem);
  if (warm_start == "search" && args.solver == "newton")
    throw InvalidInput("--warm-start search polishes its candidates with ipopt; drop --solver newton");
  if (args.cycle_steps < 1 || args.cycle_steps > 64)
    throw InvalidInput("--cycle-steps " + std::to_string(args.cycle_steps) +
                       ": must be an integer in [1, 64]");
  if (args.cycle_steps > 1 && (warm_start != "guess" || args.all))
    throw InvalidInput("--cycle-steps needs a guess (guess.state or --state): the search and "
                       "the ivp route give period-one gaits");
  nlohmann::ordered_json warm = {{"name", warm_start}};
  if (args.cycle_steps > 1) {
    // A period-K gait is a fixed point of the K-step map; the problem's model becomes it.
    const auto base = problem.model;
    const auto cycle = std::make_shared<RepeatedStepModel>(base, args.cycle_steps);
    Eigen::VectorXd guess = initial_state(problem, args.state);
    problem.model = cycle;
    FoundGait gait = args.solver == "newton"
                         ? solve_newton(problem, guess)
                         : solve_ipopt(problem, guess,
                                       problem.guess_period ? *problem.guess_period * args.cycle_steps
                                                            : period_guess(problem, guess),
                                       args.segments);
    std::string note;
    if (gait.converged) {
      const int d = minimal_period(*base, gait.x, problem.params, args.cycle_steps, 1e-7, problem.integrator);
      if (d != args.cycle_steps) {
        // A period-d gait traversed K/d times: restart along its flip direction.
        const FixedPointResult k = find_period_k_gait(base, gait.x, problem.params, args.cycle_steps,
                                                      problem.newton, problem.integrator);
        if (!k.converged()) return no_gait(problem, k.message);
        note = k.message;
        gait = args.solver == "newton" ? solve_newton(problem, k.x)
                                       : solve_ipopt(problem, k.x, k.period, args.segments);
      }
    }
    if (!gait.converged) return no_gait(problem, gait.solver + " " + gait.status + ": " + gait.message);
    const Stability stability = analyze_stability(*cycle, gait.x, problem.params, gait.dP_dx);
    if (args.json) {
      auto j = gait_json(problem, gait, stability);
      j["model"] = base->info().name;
      j.update(cycle_json(*cycle, gait.x, problem.params, problem.integrator));
      if (!note.empty()) j["note"] = note;
      std::cout << j.dump(2) << "\n";
    } else {
      print_gait(std::cout, problem, gait, stability);
      std::cout << "(the fixed point is the first of the " << args.cycle_steps
                << " section states; the multipliers are those of the " << args.cycle_steps
                << "-step map)\n";
      if (!note.empty()) std::cout << note << "\n";
    }
    return kExitOk;
  }
  const HybridModel& model = *problem.model;

  if (warm_start == "search") {
    const SearchResult search =
        find_all_gaits(model, problem.params, problem.search, problem.shooting, problem.integrator);
    warm.update(search_json(problem, search));
    if (search.gaits.empty()) return no_gait(problem, search.message);
    if (args.all) {
      if (args.json)
        std::cout << gaits_json(problem, search, warm).dump(2) << "\n";
      else
        print_gaits(std::cout, problem, search);
      return kExitOk;
    }
    // One gait: the most stable one (smallest largest multiplier).
    const Gait* best = &search.gaits.front();
    for (const Gait& g : search.gaits)
      if (g.stability.max_abs_multiplier < best->stability.max_abs_multiplier) best = &g;
    const FoundGait gait = from_search(*best, search);
    if (args.json) {
      auto j = gait_json(problem, gait, best->stability);
      j["warm_start"] = warm;
      std::cout << j.dump(2) << "\n";
    } else {
      print_gait(std::cout, problem, gait, best->stability);
      std::cout << "warm start: search (" << search.gaits.size()
                << " gait(s); this is the most stable; --all lists them)\n";
    }
    return kExitOk;
  }

  Eigen::VectorXd guess;
  double period = 0.0;
  if (warm_start == "ivp") {
    const IvpWarmStart ivp = ivp_warm_start(model, problem.params, problem.ivp, problem.integrator);
    warm.update({{"ok", ivp.ok}, {"message", ivp.message}, {"events", ivp.events},
                 {"last_cycle", ivp.last_cycle}, {"settling", ivp.settling}});
    if (!ivp.ok) return no_gait(problem, ivp.message);
    guess = ivp.state;
    period = ivp.period;
  } else {
    guess = initial_state(problem, args.state);
  }
  const FoundGait gait = args.solver == "newton"
                             ? solve_newton(problem, guess)
                             : solve_ipopt(problem, guess,
                                           warm_start == "ivp" ? period : period_guess(problem, guess),
                                           args.segments);
  if (!gait.converged) return no_gait(problem, gait.solver + " " + gait.status + ": " + gait.message);
  const Stability stability = analyze_stability(model, gait.x, problem.params, gait.dP_dx);
  if (args.json) {
    auto j = gait_json(problem, gait, stability);
    j["warm_start"] = warm;
    std::cout << j.dump(2) << "\n";
  } else {
    print_gait(std::cout, problem, gait, stability);
    if (warm_start == "ivp") std::cout << "warm start: " << warm["message"].get<std::string>() << "\n";
  }
  return kExitOk;
}

}  // namespace gaitcycle::cli
