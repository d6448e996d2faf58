// continue_: what `gaitcycle continue` does, by the CLI's own computation
// (src/cli/continue_outcome.cpp: the problem's "continuation" section overridden by the
// arguments given, their checks, the start gait, the cascade of branches, the --json
// object), so that a result and its messages are the CLI's. The arguments are checked by
// the rules of the CLI's flags (limits.hpp), named by their keywords.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>

#include "binding_common.hpp"
#include "continue_outcome.hpp"
#include "gaitcycle/errors.hpp"
#include "limits.hpp"
#include "schema.hpp"

namespace gaitcycle::python {
namespace {

// continue's flags and the keywords for them.
const std::vector<std::pair<std::string, std::string>> kContinueKeywords = {
    {"--param", "param"},       {"--from", "start"},     {"--to", "stop"},
    {"--min-step", "min_step"}, {"--max-step", "max_step"}, {"--step", "step"},
    {"--method", "method"},     {"--cycle-steps", "cycle_steps"}, {"--cascade", "cascade"},
    {"--state", "state"}};

// The keywords as the CLI's flags are checked (main.cpp), then as a request.
cli::ContinueRequest request_of(const Problem& problem, const std::optional<std::string>& param,
                                const std::optional<double>& from, const std::optional<double>& to,
                                const std::optional<double>& step, const std::optional<double>& min_step,
                                const std::optional<double>& max_step,
                                const std::optional<std::string>& method,
                                const std::optional<std::int64_t>& cycle_steps,
                                const std::optional<std::int64_t>& cascade,
                                const std::optional<Eigen::VectorXd>& state) {
  namespace L = limits;
  cli::ContinueRequest r;
  r.param = param;
  if (from) r.from = schema::check("start", *from, schema::RealRule{});
  if (to) r.to = schema::check("stop", *to, schema::RealRule{});
  if (step) r.step = schema::check("step", *step, L::kContinuationStep);
  if (min_step) r.min_step = schema::check("min_step", *min_step, L::kContinuationStep);
  if (max_step) r.max_step = schema::check("max_step", *max_step, L::kContinuationStep);
  if (method) r.method = schema::flag_choice("method", *method, {"arclength", "natural"});
  if (cycle_steps) r.cycle_steps = static_cast<int>(schema::check("cycle_steps", *cycle_steps, L::kCycleSteps));
  if (cascade) r.cascade = static_cast<int>(schema::check("cascade", *cascade, L::kCycleSteps));
  if (state) {
    check_state(problem, *state);
    r.state = *state;
  }
  return r;
}

py::dict continue_py(const PyProblem& pp, const std::optional<std::string>& param,
                     const std::optional<double>& from, const std::optional<double>& to,
                     const std::optional<double>& step, const std::optional<double>& min_step,
                     const std::optional<double>& max_step, const std::optional<std::string>& method,
                     const std::optional<std::int64_t>& cycle_steps,
                     const std::optional<std::int64_t>& cascade,
                     const std::optional<Eigen::VectorXd>& state) {
  Problem problem = pp.problem;
  cli::ContinueOutcome out;
  std::string parameter;
  try {
    const cli::ContinueRequest r = request_of(problem, param, from, to, step, min_step, max_step,
                                              method, cycle_steps, cascade, state);
    const cli::PreparedContinuation prepared = cli::prepare_continuation(problem, r);
    parameter = prepared.options.parameter;
    // Ctrl-C ends the search for the start or a branch early and raises KeyboardInterrupt.
    run_interruptibly([&](const StopRequest& should_stop) {
      out = cli::compute_continuation(problem, r, prepared, should_stop);
    });
  } catch (const InvalidInput& e) {
    throw InvalidInput(flags_as_keywords(e.what(), kContinueKeywords));
  }
  py::dict d;
  d["ok"] = out.ok;
  d["failure"] = out.ok ? std::string() : no_gait(problem, out.failure);
  d["json"] = out.branches.empty() ? py::none() : to_python(cli::branches_json(problem, out.branches, parameter));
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
