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
#include "gaitcycle/guess_check.hpp"
#include "drawn_gait.hpp"
#include "echo.hpp"
#include "find_cycle.hpp"
#include "plot_sets.hpp"
#include "report.hpp"
#include "solvers.hpp"
#include "stop_signal.hpp"
#include "user_guess.hpp"

namespace gaitcycle::cli {
namespace {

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
    if (args.all && args.warm_start != "search")
      throw InvalidInput("--all finds every gait with --warm-start search, not --warm-start " +
                         args.warm_start);
    return args.warm_start;
  }
  if (args.all) return "search";
  return (problem.guess_state || args.state) ? "guess" : "search";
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
  throw_if_interrupted();  // a solve cut short by the signal is not an answer
  std::cerr << "gaitcycle find: no gait: " << echo_path(problem.source) << ": " << what << "\n";
  return kExitNoGait;
}

// One gait, printed as asked.
int report_gait(const Problem& problem, const FoundGait& gait, const Stability& stability,
                const FindArgs& args, const nlohmann::ordered_json& extra, const std::string& note,
                const std::string& trailer) {
  throw_if_interrupted();  // all or nothing: a single gait is not written half-way
  // Pictures first: a failure then prints nothing.
  if (!args.plot.empty()) write_gait_pictures(drawn_gait(problem, gait, stability), args.plot);
  if (args.json) {
    auto j = gait_json(problem, gait, stability);
    j.update(extra);
    if (!note.empty()) j["note"] = note;
    std::cout << j.dump(2) << "\n";
  } else {
    print_gait(std::cout, problem, gait, stability);
    if (!trailer.empty()) std::cout << trailer << "\n";
    if (!note.empty()) std::cout << "note: " << note << "\n";
  }
  return kExitOk;
}

int find_cycle(Problem& problem, const FindArgs& args) {
  const UserGuess guess = user_guess(problem, args);
  const auto base = problem.model;
  const auto cycle = std::make_shared<RepeatedStepModel>(base, args.cycle_steps);
  problem.model = cycle;
  const CycleAnswer answer = find_period_k(problem, *cycle, base, guess, args);
  if (!answer.ok) return no_gait(problem, answer.failure);
  const Stability stability = analyze_stability_on_section(answer.gait.dP_dx, answer.gait.section_basis);
  auto extra = cycle_json(*cycle, answer.gait.x, problem.params, problem.integrator);
  extra["model"] = base->info().name;
  return report_gait(problem, answer.gait, stability, args, extra, answer.note,
                     "(the fixed point is the first of the " + std::to_string(args.cycle_steps) +
                         " section states; the multipliers are those of the " +
                         std::to_string(args.cycle_steps) + "-step map)");
}

int find_by_search(const Problem& problem, const FindArgs& args) {
  // Ctrl-C ends the search with the gaits verified so far: --all lists them, marked.
  StopOnSignal stop_on_signal;
  SearchOptions options = problem.search;
  options.should_stop = StopOnSignal::stop_request();
  const SearchResult search =
      find_all_gaits(*problem.model, problem.params, options, problem.shooting, problem.integrator);
  nlohmann::ordered_json warm = {{"name", "search"}};
  warm.update(search_json(problem, search));
  if (search.interrupted) {
    // --all: the gaits verified before the signal, marked (the search did not finish);
    // one gait: the most stable of an unfinished search is no answer.
    if (!args.all) throw Interrupted();
    if (args.json)
      std::cout << gaits_json(problem, search, warm).dump(2) << "\n";
    else
      print_gaits(std::cout, problem, search);
    return StopOnSignal::exit_code();
  }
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
  return report_gait(problem, from_search(*best, search), best->stability, args,
                     {{"warm_start", warm}}, "",
                     "warm start: search (" + std::to_string(search.gaits.size()) +
                         " gait(s); this is the most stable; --all lists them)");
}

int find_by_ivp(const Problem& problem, const FindArgs& args) {
  const HybridModel& model = *problem.model;
  const IvpWarmStart ivp = ivp_warm_start(model, problem.params, problem.ivp, problem.integrator);
  nlohmann::ordered_json warm = {{"name", "ivp"}, {"ok", ivp.ok}, {"message", ivp.message},
                                 {"events", ivp.events}, {"last_cycle", ivp.last_cycle},
                                 {"settling", ivp.settling}};
  if (!ivp.ok) return no_gait(problem, ivp.message);
  // The paper's route ends in its bvp4c solve: the square problem from the settled state,
  // not anchored to it (pi is bvp4c's starting period, not a period asked for).
  Problem square = problem;
  square.shooting.anchor_to_guess = false;
  const FoundGait gait = solve_with(args.solver, square, ivp.state, ivp.period);
  if (!gait.converged) return no_gait(problem, gait.solver + " " + gait.status + ": " + gait.message);
  const Stability stability = analyze_stability_on_section(gait.dP_dx, gait.section_basis);
  return report_gait(problem, gait, stability, args, {{"warm_start", warm}}, "",
                     "warm start: " + ivp.message);
}

int find_from_guess(const Problem& problem, const FindArgs& args) {
  const HybridModel& model = *problem.model;
  const UserGuess guess = user_guess(problem, args);
  const FoundGait gait = solve_with(args.solver, problem, guess.state, guess.period);
  if (!gait.converged) return no_gait(problem, gait.solver + " " + gait.status + ": " + gait.message);
  const Stability stability = analyze_stability_on_section(gait.dP_dx, gait.section_basis);
  const GuessComparison check = compare_with_guess(model, guess.state, gait.x, gait.period,
                                                   problem.params, guess.period, problem.integrator);
  nlohmann::ordered_json warm = {{"name", "guess"},
                                 {"origin", guess.origin},
                                 {"distance", check.distance},
                                 {"expected_distance", check.expected},
                                 {"guess_defect", check.guess_defect}};
  if (guess.period) warm["period"] = *guess.period;
  return report_gait(problem, gait, stability, args, {{"warm_start", warm}}, check.note, "");
}

}  // namespace

int run_find(const FindArgs& args) {
  Problem problem = load_problem_file(args.problem, cli_registry(), parse_overrides(args.sets));
  if (args.seed) problem.search.seed = *args.seed;
  if (args.segments) problem.shooting.segments = *args.segments;
  const std::string warm_start = choose_warm_start(args, problem);
  if (warm_start == "search" && args.solver == "newton")
    throw InvalidInput("--warm-start search polishes its candidates with ipopt; drop --solver newton");
  if (args.period && warm_start != "guess")
    throw InvalidInput("--period goes with a guess (--state or guess.state), not --warm-start " +
                       warm_start);
  if (args.cycle_steps > 1 && (warm_start != "guess" || args.all))
    throw InvalidInput("--cycle-steps needs a guess (guess.state or --state): the search and "
                       "the ivp route give period-one gaits");
  if (!args.plot.empty()) {
    if (args.all) throw InvalidInput("--plot draws one gait; --all lists several (drop one of them)");
    prepare_plot_directory(args.plot);
  }
  if (args.cycle_steps > 1) return find_cycle(problem, args);
  if (warm_start == "search") return find_by_search(problem, args);
  if (warm_start == "ivp") return find_by_ivp(problem, args);
  return find_from_guess(problem, args);
}

}  // namespace gaitcycle::cli
