// find and find_all: what `gaitcycle find` does, with the library's solvers and the CLI's
// own application units (solvers.hpp, find_cycle.hpp, report.hpp), so that a result and
// its JSON are the CLI's. The argument checks are run_find's, with each flag written as the
// keyword argument.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "binding_common.hpp"
#include "find_cycle.hpp"
#include "format.hpp"
#include "gaitcycle/continuation.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/guess_check.hpp"
#include "gaitcycle/repeated_step_model.hpp"
#include "gaitcycle/stability.hpp"
#include "gaitcycle/warm_start.hpp"
#include "report.hpp"
#include "solvers.hpp"

namespace gaitcycle::python {
namespace {

using cli::FoundGait;

struct FindRequest {
  std::string solver = "ipopt";
  std::optional<Eigen::VectorXd> state;
  std::optional<double> period;
  std::optional<int> segments;
  std::string warm_start;  // "", "guess", "ivp", "search"
  std::optional<long> seed;
  int cycle_steps = 1;
};

// What a find computes: the CLI's JSON on success; on failure the reason and what the
// solver returned (if one ran).
struct FindOutcome {
  bool ok = false;
  std::string failure;
  std::string status;  // the solver's status, or "not_found" when no solver answered
  Json json;
  std::optional<FoundGait> gait;
  int cycle_steps = 1;
};

// The search's gait as a solver answer (find_command.cpp's from_search).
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

const Gait& most_stable(const SearchResult& search) {
  const Gait* best = &search.gaits.front();
  for (const Gait& g : search.gaits)
    if (g.stability.max_abs_multiplier < best->stability.max_abs_multiplier) best = &g;
  return *best;
}

// The K section states and step periods of a period-K gait (find_command.cpp's cycle_json).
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

void fail(FindOutcome& out, const Problem& problem, const std::string& what,
          std::optional<FoundGait> gait = std::nullopt) {
  out.ok = false;
  out.failure = no_gait(problem, what);
  out.status = gait ? gait->status : "not_found";
  out.gait = std::move(gait);
}

void succeed(FindOutcome& out, const Problem& problem, const FoundGait& gait,
             const Stability& stability, const Json& extra, const std::string& note) {
  out.ok = true;
  out.status = gait.status;
  out.json = cli::gait_json(problem, gait, stability);
  out.json.update(extra);
  if (!note.empty()) out.json["note"] = note;
  out.gait = gait;
}

// The guess of `find` (user_guess.cpp's rules): `state` belongs to the run's parameters, the
// file's guess.state to the file's own, whose guess.period goes with it alone.
cli::UserGuess user_guess(const Problem& problem, const FindRequest& r) {
  cli::UserGuess guess;
  guess.state = initial_state(problem, r.state);
  if (r.state) {
    guess.origin = "--state";
    guess.params = problem.params;
  } else {
    guess.origin = "guess.state";
    guess.params = problem.file_params;
    guess.period = problem.guess_period;
  }
  if (r.period) {
    if (!(*r.period > 0.0) || !std::isfinite(*r.period))
      throw InvalidInput("period=" + format_number(*r.period) +
                         ": must be a number > 0 (the step period)");
    guess.period = *r.period;
  }
  return guess;
}

void check_request(const FindRequest& r) {
  if (r.solver != "ipopt" && r.solver != "newton")
    throw InvalidInput("solver='" + r.solver + "': accepted: ipopt, newton");
  if (r.segments && *r.segments < 1)
    throw InvalidInput("segments=" + std::to_string(*r.segments) + ": must be an integer >= 1");
  if (r.seed && (*r.seed < 0 || *r.seed > 0xffffffffL))
    throw InvalidInput("seed=" + std::to_string(*r.seed) + ": must be an integer >= 0");
  if (r.cycle_steps < 1 || r.cycle_steps > 64)
    throw InvalidInput("cycle_steps=" + std::to_string(r.cycle_steps) +
                       ": must be an integer in [1, 64]");
}

std::string choose_warm_start(const FindRequest& r, const Problem& problem) {
  if (!r.warm_start.empty()) {
    if (r.warm_start != "guess" && r.warm_start != "ivp" && r.warm_start != "search")
      throw InvalidInput("warm_start='" + r.warm_start + "': accepted: guess, ivp, search");
    return r.warm_start;
  }
  return (problem.guess_state || r.state) ? "guess" : "search";
}

void find_cycle(Problem problem, const FindRequest& r, FindOutcome& out) {
  const cli::UserGuess guess = user_guess(problem, r);
  const auto base = problem.model;
  const auto cycle = std::make_shared<RepeatedStepModel>(base, r.cycle_steps);
  problem.model = cycle;
  cli::FindArgs args;  // what find_period_k reads: the solver, and whether a period was given
  args.solver = r.solver;
  args.cycle_steps = r.cycle_steps;
  if (r.period) args.period = *r.period;
  const cli::CycleAnswer answer = cli::find_period_k(problem, *cycle, base, guess, args);
  if (!answer.ok) return fail(out, problem, answer.failure);
  const Stability stability =
      analyze_stability_on_section(answer.gait.dP_dx, answer.gait.section_basis);
  Json extra = cycle_json(*cycle, answer.gait.x, problem.params, problem.integrator);
  extra["model"] = base->info().name;
  succeed(out, problem, answer.gait, stability, extra, answer.note);
}

void find_by_search(const Problem& problem, FindOutcome& out) {
  const SearchResult search = find_all_gaits(*problem.model, problem.params, problem.search,
                                             problem.shooting, problem.integrator);
  Json warm = {{"name", "search"}};
  warm.update(cli::search_json(problem, search));
  if (search.gaits.empty()) return fail(out, problem, search.message);
  const Gait& best = most_stable(search);
  succeed(out, problem, from_search(best, search), best.stability, {{"warm_start", warm}}, "");
}

void find_by_ivp(const Problem& problem, const FindRequest& r, FindOutcome& out) {
  const IvpWarmStart ivp = ivp_warm_start(*problem.model, problem.params, problem.ivp, problem.integrator);
  Json warm = {{"name", "ivp"}, {"ok", ivp.ok}, {"message", ivp.message},
               {"events", ivp.events}, {"last_cycle", ivp.last_cycle}, {"settling", ivp.settling}};
  if (!ivp.ok) return fail(out, problem, ivp.message);
  // The paper's route ends in its bvp4c solve: the square problem, not anchored.
  Problem square = problem;
  square.shooting.anchor_to_guess = false;
  const FoundGait gait = cli::solve_with(r.solver, square, ivp.state, ivp.period);
  if (!gait.converged) return fail(out, problem, gait.solver + " " + gait.status + ": " + gait.message, gait);
  const Stability stability = analyze_stability_on_section(gait.dP_dx, gait.section_basis);
  succeed(out, problem, gait, stability, {{"warm_start", warm}}, "");
}

void find_from_guess(const Problem& problem, const FindRequest& r, FindOutcome& out) {
  const cli::UserGuess guess = user_guess(problem, r);
  const FoundGait gait = cli::solve_with(r.solver, problem, guess.state, guess.period);
  if (!gait.converged) return fail(out, problem, gait.solver + " " + gait.status + ": " + gait.message, gait);
  const Stability stability = analyze_stability_on_section(gait.dP_dx, gait.section_basis);
  const GuessComparison check = compare_with_guess(*problem.model, guess.state, gait.x, gait.period,
                                                   problem.params, guess.period, problem.integrator);
  Json warm = {{"name", "guess"},
               {"origin", guess.origin},
               {"distance", check.distance},
               {"expected_distance", check.expected},
               {"guess_defect", check.guess_defect}};
  if (guess.period) warm["period"] = *guess.period;
  succeed(out, problem, gait, stability, {{"warm_start", warm}}, check.note);
}

FindOutcome find(const PyProblem& pp, const FindRequest& r) {
  check_request(r);
  Problem problem = pp.problem;
  if (r.seed) problem.search.seed = static_cast<unsigned>(*r.seed);
  if (r.segments) problem.shooting.segments = *r.segments;
  const std::string warm_start = choose_warm_start(r, problem);
  if (warm_start == "search" && r.solver == "newton")
    throw InvalidInput("warm_start='search' polishes its candidates with ipopt; drop solver='newton'");
  if (r.period && warm_start != "guess")
    throw InvalidInput("period goes with a guess (state or guess.state), not warm_start='" +
                       warm_start + "'");
  if (r.cycle_steps > 1 && warm_start != "guess")
    throw InvalidInput("cycle_steps needs a guess (guess.state or state): the search and "
                       "the ivp route give period-one gaits");
  FindOutcome out;
  out.cycle_steps = r.cycle_steps;
  if (r.cycle_steps > 1)
    find_cycle(problem, r, out);
  else if (warm_start == "search")
    find_by_search(problem, out);
  else if (warm_start == "ivp")
    find_by_ivp(problem, r, out);
  else
    find_from_guess(problem, r, out);
  return out;
}

// A failed solve as the Python result's JSON: what the CLI would have said, and the solver's
// figures.
Json failure_json(const Problem& problem, const FindOutcome& out) {
  const ModelInfo& info = problem.model->info();
  Json j = {{"model", info.name},
            {"params", cli::params_json(problem)},
            {"state_names", info.state_names},
            {"failure", out.failure}};
  if (out.gait) {
    const FoundGait& g = *out.gait;
    Json solver = {{"name", g.solver}, {"status", g.status}, {"message", g.message},
                   {"iterations", g.iterations}, {"seconds", g.seconds}};
    solver.update(g.solver_details);
    j["last_iterate"] = std::vector<double>(g.x.data(), g.x.data() + g.x.size());
    j["solver"] = solver;
  }
  return j;
}

py::dict find_py(const PyProblem& pp, const std::string& solver,
                 const std::optional<Eigen::VectorXd>& state, const std::optional<double>& period,
                 const std::optional<int>& segments, const std::string& warm_start,
                 const std::optional<long>& seed, int cycle_steps) {
  FindRequest r;
  r.solver = solver;
  r.state = state;
  r.period = period;
  r.segments = segments;
  r.warm_start = warm_start;
  r.seed = seed;
  r.cycle_steps = cycle_steps;
  FindOutcome out;
  {
    py::gil_scoped_release release;
    out = find(pp, r);
  }
  py::dict d;
  d["converged"] = out.ok;
  d["status"] = out.status;
  d["failure"] = out.failure;
  d["cycle_steps"] = out.cycle_steps;
  d["json"] = to_python(out.ok ? out.json : failure_json(pp.problem, out));
  d["jacobian"] = out.gait ? to_numpy(out.gait->dP_dx) : py::none();
  return d;
}

py::dict find_all_py(const PyProblem& pp, const std::optional<long>& seed) {
  if (seed && (*seed < 0 || *seed > 0xffffffffL))
    throw InvalidInput("seed=" + std::to_string(*seed) + ": must be an integer >= 0");
  Problem problem = pp.problem;
  if (seed) problem.search.seed = static_cast<unsigned>(*seed);
  SearchResult search;
  Json json;
  {
    py::gil_scoped_release release;
    search = find_all_gaits(*problem.model, problem.params, problem.search, problem.shooting,
                            problem.integrator);
    Json warm = {{"name", "search"}};
    warm.update(cli::search_json(problem, search));
    json = cli::gaits_json(problem, search, warm);
  }
  py::list jacobians;
  for (const Gait& g : search.gaits) jacobians.append(to_numpy(g.dP_dx));
  py::dict d;
  d["json"] = to_python(json);
  d["jacobians"] = jacobians;
  d["failure"] = search.gaits.empty() ? no_gait(problem, search.message) : std::string();
  return d;
}

const char* sensitivity_name(Sensitivity s) {
  return s == Sensitivity::kNone ? "none" : s == Sensitivity::kState ? "state" : "parameters";
}

// One step (simulate_step): P(x), its period and, if asked, the exact Jacobians.
py::dict step_py(const PyProblem& pp, const std::optional<Eigen::VectorXd>& state,
                 const std::string& sensitivity) {
  const Problem& problem = pp.problem;
  Sensitivity s;
  if (sensitivity == "none")
    s = Sensitivity::kNone;
  else if (sensitivity == "state")
    s = Sensitivity::kState;
  else if (sensitivity == "parameters")
    s = Sensitivity::kStateAndParameters;
  else
    throw InvalidInput("sensitivity='" + sensitivity + "': accepted: none, state, parameters");
  const Eigen::VectorXd x0 = initial_state(problem, state);
  StepResult step;
  {
    py::gil_scoped_release release;
    step = simulate_step(*problem.model, x0, problem.params, problem.integrator, s);
  }
  py::list events;
  for (const Event& e : step.events) {
    py::dict ev;
    ev["step"] = e.step;
    ev["phase"] = e.phase;
    ev["time"] = e.time;
    ev["x_minus"] = to_numpy(e.x_minus);
    ev["x_plus"] = to_numpy(e.x_plus);
    events.append(ev);
  }
  py::dict d;
  d["status"] = to_string(step.status);
  d["message"] = step.message;
  d["initial_state"] = to_numpy(x0);
  d["final_state"] = to_numpy(step.x_end);
  d["period"] = step.period;
  d["phase_durations"] = step.phase_durations;
  d["phase_reached"] = step.phase_reached;
  d["failure_time"] = step.failure_time;
  d["events"] = events;
  d["sensitivity"] = sensitivity_name(s);
  d["dP_dx"] = to_numpy(step.dP_dx);
  d["dT_dx"] = step.dT_dx.size() ? py::object(to_numpy(Eigen::VectorXd(step.dT_dx.transpose()))) : py::none();
  d["dP_dp"] = to_numpy(step.dP_dp);
  d["dT_dp"] = step.dT_dp.size() ? py::object(to_numpy(Eigen::VectorXd(step.dT_dp.transpose()))) : py::none();
  d["section_basis"] = to_numpy(step.section_basis);
  d["min_guard_speed"] = step.min_guard_speed;
  return d;
}

}  // namespace

void bind_solve(py::module_& m) {
  m.def("find", &find_py, py::arg("problem"), py::arg("solver"), py::arg("state"),
        py::arg("period"), py::arg("segments"), py::arg("warm_start"), py::arg("seed"),
        py::arg("cycle_steps"), "gaitcycle find (see gaitcycle.find).");
  m.def("find_all", &find_all_py, py::arg("problem"), py::arg("seed"),
        "gaitcycle find --all (see gaitcycle.find_all).");
  m.def("simulate_step", &step_py, py::arg("problem"), py::arg("state"), py::arg("sensitivity"),
        "One step with optional exact Jacobians (see gaitcycle.simulate_step).");
}

}  // namespace gaitcycle::python
