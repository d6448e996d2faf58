#include "find_outcome.hpp"

#include <memory>

#include "find_cycle.hpp"
#include "gaitcycle/continuation.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/guess_check.hpp"
#include "gaitcycle/repeated_step_model.hpp"
#include "gaitcycle/warm_start.hpp"
#include "report.hpp"
#include "solvers.hpp"
#include "user_guess.hpp"

namespace gaitcycle::cli {
namespace {

using Json = nlohmann::ordered_json;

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

// The K section states and step periods of a period-K gait of the base model.
Json cycle_json(const RepeatedStepModel& cycle, const Eigen::VectorXd& x, const Eigen::VectorXd& p,
                const IntegratorOptions& integrator) {
  const BranchPoint b = make_branch_point(cycle, x, p, 0.0, integrator);
  const StepResult step = simulate_step(cycle, x, p, integrator);
  Json states = Json::array();
  states.push_back(std::vector<double>(x.data(), x.data() + x.size()));
  for (const Event& e : step.events)
    if (cycle.ends_step(e.phase) && static_cast<int>(states.size()) < cycle.steps())
      states.push_back(std::vector<double>(e.x_plus.data(), e.x_plus.data() + e.x_plus.size()));
  return {{"cycle_steps", cycle.steps()}, {"section_states", states}, {"step_periods", b.step_periods}};
}

// Lines of a note (FindOutcome::note), the empty ones left out.
std::string note_lines(const std::string& first, const std::string& second) {
  if (first.empty() || second.empty()) return first + second;
  return first + "\n" + second;
}

// A solver's failure, after what it means where the parameters leave no gait (the model's
// search region holds no state) and with the guess's projection onto the section.
std::string solve_failure(const Problem& problem, const std::string& solvers,
                          const std::string& section_note = "") {
  std::string why = solvers;
  if (!search_region_holds_states(*problem.model, problem.params, problem.search))
    why = std::string(kEmptySearchRegion) + "; what the solvers said: " + why;
  if (!section_note.empty()) why += "; " + section_note;
  return why;
}

FindOutcome failed(std::string why, std::optional<FoundGait> gait = std::nullopt) {
  FindOutcome out;
  out.failure = std::move(why);
  out.gait = std::move(gait);
  return out;
}

// A solver's gait (its stability from its Jacobian on the section).
FindOutcome succeeded(std::shared_ptr<const HybridModel> model, const FoundGait& gait, Json extra,
                      std::string note = "", std::string trailer = "",
                      std::optional<Stability> stability = std::nullopt) {
  FindOutcome out;
  out.ok = true;
  out.model = std::move(model);
  out.gait = gait;
  out.stability = stability ? *stability : analyze_stability_on_section(gait.dP_dx, gait.section_basis);
  out.extra = std::move(extra);
  out.note = std::move(note);
  out.trailer = std::move(trailer);
  return out;
}

FindOutcome find_cycle(const Problem& problem, const FindRequest& request) {
  const UserGuess guess = user_guess(problem, request.state, request.period);
  const auto base = problem.model;
  const auto cycle = std::make_shared<RepeatedStepModel>(base, request.cycle_steps);
  Problem cycle_problem = problem;
  cycle_problem.model = cycle;
  const CycleAnswer answer = find_period_k(cycle_problem, *cycle, base, guess, request);
  if (!answer.ok) return failed(solve_failure(problem, answer.failure, guess.section_note));
  Json extra = cycle_json(*cycle, answer.gait.x, problem.params, problem.integrator);
  extra["model"] = base->info().name;
  const std::string k = std::to_string(request.cycle_steps);
  return succeeded(cycle, answer.gait, extra, note_lines(guess.section_note, answer.note),
                   "(the fixed point is the first of the " + k +
                       " section states; the multipliers are those of the " + k + "-step map)");
}

FindOutcome find_by_search(const Problem& problem, const FindRequest& request,
                           const std::function<bool()>& should_stop) {
  SearchOptions options = problem.search;
  options.should_stop = should_stop;
  const SearchResult search =
      find_all_gaits(*problem.model, problem.params, options, problem.shooting, problem.integrator);
  Json warm = {{"name", "search"}};
  warm.update(search_json(problem, search));
  FindOutcome out;
  if (search.gaits.empty()) {
    out = failed(search.message);
  } else if (request.all) {
    out.ok = true;
  } else {
    // One gait: the most stable one (smallest largest multiplier).
    const Gait* best = &search.gaits.front();
    for (const Gait& g : search.gaits)
      if (g.stability.max_abs_multiplier < best->stability.max_abs_multiplier) best = &g;
    out = succeeded(problem.model, from_search(*best, search), {{"warm_start", warm}}, "",
                    "warm start: search (" + std::to_string(search.gaits.size()) +
                        " gait(s); this is the most stable; --all lists them)",
                    best->stability);
  }
  out.search = search;
  out.search_warm = warm;
  return out;
}

FindOutcome find_by_ivp(const Problem& problem, const FindRequest& request) {
  const IvpWarmStart ivp = ivp_warm_start(*problem.model, problem.params, problem.ivp, problem.integrator);
  const Json warm = {{"name", "ivp"},          {"ok", ivp.ok},
                     {"message", ivp.message}, {"events", ivp.events},
                     {"last_cycle", ivp.last_cycle}, {"settling", ivp.settling}};
  if (!ivp.ok) return failed(solve_failure(problem, ivp.message));
  // The paper's route ends in its bvp4c solve: the square problem from the settled state,
  // not anchored to it (pi is bvp4c's starting period, not a period asked for).
  Problem square = problem;
  square.shooting.anchor_to_guess = false;
  const FoundGait gait = solve_with(request.solver, square, ivp.state, ivp.period);
  if (!gait.converged)
    return failed(solve_failure(problem, gait.solver + " " + gait.status + ": " + gait.message), gait);
  return succeeded(problem.model, gait, {{"warm_start", warm}}, "", "warm start: " + ivp.message);
}

FindOutcome find_from_guess(const Problem& problem, const FindRequest& request) {
  const UserGuess guess = user_guess(problem, request.state, request.period);
  const FoundGait gait = solve_with(request.solver, problem, guess.state, guess.period);
  if (!gait.converged)
    return failed(solve_failure(problem, gait.solver + " " + gait.status + ": " + gait.message,
                                guess.section_note),
                  gait);
  const GuessComparison check = compare_with_guess(*problem.model, guess.state, gait.x, gait.period,
                                                   problem.params, guess.period, problem.integrator);
  Json warm = {{"name", "guess"},
               {"origin", guess.origin},
               {"distance", check.distance},
               {"expected_distance", check.expected},
               {"guess_defect", check.guess_defect}};
  if (guess.period) warm["period"] = *guess.period;
  return succeeded(problem.model, gait, {{"warm_start", warm}},
                   note_lines(guess.section_note, check.note));
}

}  // namespace

std::string prepare_find(Problem& problem, const FindRequest& request) {
  if (request.seed) problem.search.seed = *request.seed;
  if (request.segments) problem.shooting.segments = *request.segments;
  std::string warm_start = request.warm_start;
  if (!warm_start.empty()) {
    if (request.all && warm_start != "search")
      throw InvalidInput("--all finds every gait with --warm-start search, not --warm-start " +
                         warm_start);
  } else {
    warm_start = request.all || !(problem.guess_state || request.state) ? "search" : "guess";
  }
  if (warm_start == "search" && request.solver == "newton")
    throw InvalidInput("--warm-start search polishes its candidates with ipopt; drop --solver newton");
  if (request.period && warm_start != "guess")
    throw InvalidInput("--period goes with a guess (--state or guess.state), not --warm-start " +
                       warm_start);
  if (request.cycle_steps > 1 && (warm_start != "guess" || request.all))
    throw InvalidInput("--cycle-steps needs a guess (guess.state or --state): the search and "
                       "the ivp route give period-one gaits");
  return warm_start;
}

Problem shown_problem(const Problem& problem, const FindOutcome& outcome) {
  Problem shown = problem;
  if (outcome.model) shown.model = outcome.model;
  return shown;
}

FindOutcome compute_find(const Problem& problem, const FindRequest& request,
                         const std::string& warm_start, const std::function<bool()>& should_stop) {
  if (request.cycle_steps > 1) return find_cycle(problem, request);
  if (warm_start == "search") return find_by_search(problem, request, should_stop);
  if (warm_start == "ivp") return find_by_ivp(problem, request);
  return find_from_guess(problem, request);
}

}  // namespace gaitcycle::cli
