// continue_: what `gaitcycle continue` does (run_continue in continue_command.cpp): the
// problem's "continuation" section overridden by the arguments given, the start gait, the
// cascade of branches, and the --json object of every branch.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>

#include "binding_common.hpp"
#include "format.hpp"
#include "gaitcycle/cascade.hpp"
#include "gaitcycle/continuation.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/repeated_step_model.hpp"
#include "report.hpp"

namespace gaitcycle::python {
namespace {

struct ContinueRequest {
  std::optional<std::string> param;
  std::optional<double> from, to, step, min_step, max_step;
  std::optional<std::string> method;
  std::optional<int> cycle_steps, cascade;
  std::optional<Eigen::VectorXd> state;
};

// One branch point (continue_command.cpp's point_json); `model` is the branch's k-step map.
Json point_json(const HybridModel& model, Eigen::VectorXd p, int index,
                const IntegratorOptions& integrator, const BranchPoint& b) {
  p[index] = b.parameter;
  return {{"parameter", b.parameter},
          {"fixed_point", std::vector<double>(b.x.data(), b.x.data() + b.x.size())},
          {"period", b.period},
          {"step_periods", b.step_periods},
          {"eigenvalues", cli::complex_pairs_json(b.multipliers)},
          {"max_abs_eigenvalue", b.max_abs_multiplier},
          {"stable", b.stable},
          {"feasibility", cli::feasibility_json(model, b.x, b.period, p, integrator)}};
}

// The --json object (continue_command.cpp's branches_json).
Json branches_json(const Problem& problem, const std::vector<CascadeBranch>& branches,
                   const std::string& parameter) {
  const ModelInfo& info = problem.model->info();
  const int index = parameter_index(info.parameters, parameter, info.name);
  Json all = Json::array();
  for (const CascadeBranch& fb : branches) {
    const std::shared_ptr<const HybridModel> model =
        fb.cycle_steps > 1 ? std::make_shared<RepeatedStepModel>(problem.model, fb.cycle_steps)
                           : problem.model;
    auto point = [&](const BranchPoint& b) {
      return point_json(*model, problem.params, index, problem.integrator, b);
    };
    Json points = Json::array(), bifs = Json::array();
    for (const BranchPoint& pt : fb.result.points) points.push_back(point(pt));
    for (const Bifurcation& b : fb.result.bifurcations) {
      Json j = point(b.point);
      j["type"] = to_string(b.type);
      bifs.push_back(j);
    }
    all.push_back({{"cycle_steps", fb.cycle_steps},
                   {"status", to_string(fb.result.status)},
                   {"message", fb.result.message},
                   {"seconds", fb.result.seconds},
                   {"bifurcations", bifs},
                   {"points", points}});
  }
  return {{"model", info.name},
          {"params", cli::params_json(problem)},
          {"parameter", parameter},
          {"state_names", info.state_names},
          {"branches", all}};
}

struct ContinueOutcome {
  bool ok = false;
  std::string failure;
  Json json;
};

ContinueOutcome run(const PyProblem& pp, const ContinueRequest& r) {
  Problem problem = pp.problem;
  ContinuationOptions options = problem.continuation.value_or(ContinuationOptions{});
  const std::string param = r.param ? *r.param : options.parameter;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double from = r.from ? *r.from : (problem.continuation ? options.from : nan);
  const double to = r.to ? *r.to : (problem.continuation ? options.to : nan);
  if (param.empty() || std::isnan(from) || std::isnan(to))
    throw InvalidInput(problem.source + ": give param, start and stop (or a \"continuation\" "
                       "section in the problem file)");
  options.parameter = param;
  options.from = from;
  options.to = to;
  if (r.step) options.step = *r.step;
  if (r.min_step) options.min_step = *r.min_step;
  if (r.max_step) options.max_step = *r.max_step;
  options.max_step = std::max(options.max_step, options.step);
  options.min_step = std::min(options.min_step, options.step);
  if (r.method) {
    if (*r.method == "natural")
      options.method = ContinuationMethod::kNatural;
    else if (*r.method == "arclength")
      options.method = ContinuationMethod::kArclength;
    else
      throw InvalidInput("method='" + *r.method + "': accepted: arclength, natural");
  }
  if (r.cycle_steps) options.cycle_steps = *r.cycle_steps;
  const int cascade = r.cascade ? *r.cascade : std::max(problem.continuation_given.cascade.value_or(1), options.cycle_steps);
  options.validate();
  if (cascade < options.cycle_steps || cascade > 64)
    throw InvalidInput("cascade=" + std::to_string(cascade) +
                       ": must be an integer in [cycle_steps, 64]");
  const ModelInfo& info = problem.model->info();
  const int index = parameter_index(info.parameters, param, info.name);
  problem.params[index] = from;
  validate_parameter(info.parameters[index], from, info.name);

  ContinueOutcome out;
  const std::string at = problem.source + ": at " + param + " = " + format_number(from) + ": ";
  // The start: a gait near the guess at `from`, or the search's last stable one.
  Eigen::VectorXd guess;
  if (r.state || problem.guess_state) {
    guess = initial_state(problem, r.state);
  } else {
    const SearchResult s = find_all_gaits(*problem.model, problem.params, problem.search,
                                          problem.shooting, problem.integrator);
    if (s.gaits.empty()) {
      out.failure = "no gait: " + at + s.message;
      return out;
    }
    guess = s.gaits.back().x;
    for (const Gait& g : s.gaits)
      if (g.stability.max_abs_multiplier < 1.0) guess = g.x;
  }
  if (options.cycle_steps > 1) {
    const FixedPointResult k = find_period_k_gait(problem.model, guess, problem.params,
                                                  options.cycle_steps, problem.newton, problem.integrator);
    if (!k.converged()) {
      out.failure = no_gait(problem, k.message);
      return out;
    }
    guess = k.x;
  }
  const std::vector<CascadeBranch> branches =
      continue_cascade(problem.model, guess, problem.params, options, cascade, problem.integrator);
  out.json = branches_json(problem, branches, param);
  if (branches.front().result.status == ContinuationStatus::kStartFailed) {
    out.failure = no_gait(problem, branches.front().result.message);
    return out;
  }
  out.ok = true;
  return out;
}

py::dict continue_py(const PyProblem& pp, const std::optional<std::string>& param,
                     const std::optional<double>& from, const std::optional<double>& to,
                     const std::optional<double>& step, const std::optional<double>& min_step,
                     const std::optional<double>& max_step, const std::optional<std::string>& method,
                     const std::optional<int>& cycle_steps, const std::optional<int>& cascade,
                     const std::optional<Eigen::VectorXd>& state) {
  ContinueRequest r{param, from, to, step, min_step, max_step, method, cycle_steps, cascade, state};
  ContinueOutcome out;
  {
    py::gil_scoped_release release;
    out = run(pp, r);
  }
  py::dict d;
  d["ok"] = out.ok;
  d["failure"] = out.failure;
  d["json"] = out.json.is_null() ? py::none() : to_python(out.json);
  return d;
}

}  // namespace

void bind_branch(py::module_& m) {
  m.def("continue_", &continue_py, py::arg("problem"), py::arg("param"), py::arg("start"),
        py::arg("stop"), py::arg("step"), py::arg("min_step"), py::arg("max_step"),
        py::arg("method"), py::arg("cycle_steps"), py::arg("cascade"), py::arg("state"),
        "gaitcycle continue (see gaitcycle.continue_).");
}

}  // namespace gaitcycle::python
