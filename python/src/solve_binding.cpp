// find and find_all: what `gaitcycle find` does, by the CLI's own computation
// (src/cli/find_outcome.cpp: the checks between arguments, the routes, the solvers, the
// JSON), so that a result, its JSON and its messages are the CLI's. The arguments are
// checked by the rules of the CLI's flags (limits.hpp), named by their keywords.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "binding_common.hpp"
#include "find_outcome.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/simulation.hpp"
#include "limits.hpp"
#include "report.hpp"
#include "schema.hpp"

namespace gaitcycle::python {
namespace {

using cli::FindOutcome;
using cli::FindRequest;
using cli::FoundGait;

// find's flags and the keywords for them.
const std::vector<std::pair<std::string, std::string>> kFindKeywords = {
    {"--warm-start", "warm_start"}, {"--cycle-steps", "cycle_steps"}, {"--solver", "solver"},
    {"--segments", "segments"},     {"--period", "period"},           {"--state", "state"},
    {"--seed", "seed"}};

struct FindKeywords {
  std::string solver = "ipopt";
  std::optional<Eigen::VectorXd> state;
  std::optional<double> period;
  std::optional<std::int64_t> segments;
  std::string warm_start;
  std::optional<std::int64_t> seed;
  std::int64_t cycle_steps = 1;
  bool all = false;
};

// The keywords as the CLI's flags are checked (main.cpp), then as a request.
FindRequest request_of(const Problem& problem, const FindKeywords& k) {
  namespace L = limits;
  FindRequest r;
  r.solver = schema::flag_choice("solver", k.solver, {"ipopt", "newton"});
  if (k.state) {
    check_state(problem, *k.state);
    r.state = *k.state;
  }
  if (k.period) r.period = schema::check("period", *k.period, L::kPeriodFlag);
  if (k.segments) r.segments = static_cast<int>(schema::check("segments", *k.segments, L::kSegments));
  if (!k.warm_start.empty())
    r.warm_start = schema::flag_choice("warm_start", k.warm_start, {"guess", "ivp", "search"});
  if (k.seed) r.seed = static_cast<unsigned>(schema::check("seed", *k.seed, L::kSeed));
  r.cycle_steps = static_cast<int>(schema::check("cycle_steps", k.cycle_steps, L::kCycleSteps));
  r.all = k.all;
  return r;
}

// find's computation on the problem's copy, without the GIL; InvalidInput in the
// keywords' words.
struct Found {
  Problem problem;  // as prepared (seed, segments)
  FindOutcome outcome;
};
Found run_find(const PyProblem& pp, const FindKeywords& k) {
  Found f{pp.problem, {}};
  try {
    const FindRequest r = request_of(f.problem, k);
    const std::string warm_start = cli::prepare_find(f.problem, r);
    // Ctrl-C ends a search early and raises KeyboardInterrupt (the solves take milliseconds).
    run_interruptibly([&](const StopRequest& should_stop) {
      f.outcome = cli::compute_find(f.problem, r, warm_start, should_stop);
    });
  } catch (const InvalidInput& e) {
    throw InvalidInput(flags_as_keywords(e.what(), kFindKeywords));
  }
  return f;
}

// A failed solve as the Python result's JSON: what the CLI would have said, and the solver's
// figures.
Json failure_json(const Problem& problem, const FindOutcome& out) {
  const ModelInfo& info = problem.model->info();
  Json j = {{"model", info.name},
            {"params", cli::params_json(problem)},
            {"state_names", info.state_names},
            {"failure", no_gait(problem, out.failure)}};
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
                 const std::optional<std::int64_t>& segments, const std::string& warm_start,
                 const std::optional<std::int64_t>& seed, std::int64_t cycle_steps) {
  FindKeywords k;
  k.solver = solver;
  k.state = state;
  k.period = period;
  k.segments = segments;
  k.warm_start = warm_start;
  k.seed = seed;
  k.cycle_steps = cycle_steps;
  const Found f = run_find(pp, k);
  const FindOutcome& out = f.outcome;
  Json json;
  if (out.ok) {
    const Problem shown = cli::shown_problem(f.problem, out);
    json = cli::gait_json(shown, *out.gait, out.stability);
    json.update(out.extra);
    if (!out.note.empty()) json["note"] = out.note;
  } else {
    json = failure_json(f.problem, out);
  }
  py::dict d;
  d["converged"] = out.ok;
  d["status"] = out.gait ? out.gait->status : std::string("not_found");
  d["failure"] = out.ok ? std::string() : no_gait(f.problem, out.failure);
  d["cycle_steps"] = static_cast<int>(cycle_steps);
  d["json"] = to_python(json);
  d["jacobian"] = out.gait ? to_numpy(out.gait->dP_dx) : py::none();
  return d;
}

py::dict find_all_py(const PyProblem& pp, const std::optional<std::int64_t>& seed) {
  FindKeywords k;
  k.seed = seed;
  k.all = true;
  const Found f = run_find(pp, k);
  const SearchResult& search = *f.outcome.search;
  const Json json = cli::gaits_json(f.problem, search, f.outcome.search_warm);
  py::list jacobians;
  for (const Gait& g : search.gaits) jacobians.append(to_numpy(g.dP_dx));
  py::dict d;
  d["json"] = to_python(json);
  d["jacobians"] = jacobians;
  d["failure"] = search.gaits.empty() ? no_gait(f.problem, search.message) : std::string();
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
