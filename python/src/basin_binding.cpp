// basin: what `gaitcycle basin` does (run_basin in basin_command.cpp): the gait `find`
// reports with its defaults, then every start of a two-axis grid walked and classified
// (compute_basin, on its own worker threads). The grid's results come back as numpy arrays
// of the grid's shape (second axis x first axis) instead of a CSV file. Ctrl-C stops the
// workers (BasinRunOptions::stop) and raises KeyboardInterrupt.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>

#include "basin_summary.hpp"
#include "binding_common.hpp"
#include "default_gait.hpp"
#include "format.hpp"
#include "gaitcycle/basin.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/stability.hpp"
#include "limits.hpp"
#include "report.hpp"
#include "schema.hpp"

namespace gaitcycle::python {
namespace {

struct Axis {
  std::string name;
  double lo, hi;
  long count;
};

std::string axis_text(const Axis& a) {
  return "('" + a.name + "', " + format_number(a.lo) + ", " + format_number(a.hi) + ", " +
         std::to_string(a.count) + ")";
}

std::string free_names(const ModelInfo& info) {
  std::string names;
  for (int i = 0; i < info.state_dim(); ++i) {
    if (std::find(info.section_dependent.begin(), info.section_dependent.end(), i) !=
        info.section_dependent.end())
      continue;
    names += (names.empty() ? "" : ", ") + info.state_names[i];
  }
  return names;
}

int coordinate_named(const std::string& name, const ModelInfo& info, const std::string& what,
                     const std::string& accepted) {
  const auto it = std::find(info.state_names.begin(), info.state_names.end(), name);
  if (it == info.state_names.end())
    throw InvalidInput(what + ": '" + name + "' is not a state of model '" + info.name +
                       "'; accepted: " + accepted + " with NAME one of " + free_names(info));
  return static_cast<int>(it - info.state_names.begin());
}

BasinAxis make_axis(const Axis& a, const ModelInfo& info) {
  const std::string what = "grid " + axis_text(a);
  BasinAxis axis;
  axis.coordinate = coordinate_named(a.name, info, what, "(NAME, LO, HI, N)");
  axis.lo = a.lo;
  axis.hi = a.hi;
  if (a.count < 1 || a.count > BasinAxis::kMaxCount)
    throw InvalidInput(what + ": N = " + std::to_string(a.count) + "; accepted: an integer in [1, " +
                       std::to_string(BasinAxis::kMaxCount) + "]");
  axis.count = static_cast<int>(a.count);
  try {
    check_basin_axis(info, axis);
  } catch (const InvalidInput& e) {
    throw InvalidInput(what + ": " + e.what());
  }
  return axis;
}

py::dict basin_py(const PyProblem& pp, const std::vector<Axis>& grid,
                  const std::vector<std::pair<std::string, double>>& fix, std::int64_t steps,
                  double tolerance, const std::optional<std::int64_t>& threads_asked) {
  const Problem& problem = pp.problem;
  const ModelInfo& info = problem.model->info();
  BasinSpec spec;
  if (grid.size() != 2)
    throw InvalidInput("grid has " + std::to_string(grid.size()) +
                       " axes; accepted: exactly two, [(NAME, LO, HI, N), (NAME, LO, HI, N)]");
  spec.first = make_axis(grid[0], info);
  spec.second = make_axis(grid[1], info);
  if (spec.first.coordinate == spec.second.coordinate)
    throw InvalidInput("grid " + axis_text(grid[1]) + ": " + info.state_names[spec.first.coordinate] +
                       " is already the first axis; accepted: two different coordinates");
  for (const auto& [name, value] : fix) {
    const std::string what = "fix " + name + "=" + format_number(value);
    const int coordinate = coordinate_named(name, info, what, "NAME=VALUE");
    try {
      check_free_coordinate(info, coordinate);
    } catch (const InvalidInput& e) {
      throw InvalidInput(what + ": " + e.what());
    }
    if (!std::isfinite(value)) throw InvalidInput(what + ": VALUE: must be a finite number");
    if (coordinate == spec.first.coordinate || coordinate == spec.second.coordinate)
      throw InvalidInput(what + ": " + name + " is a grid axis");
    for (const auto& earlier : spec.fixed)
      if (earlier.first == coordinate) throw InvalidInput(what + ": " + name + " is fixed twice");
    spec.fixed.emplace_back(coordinate, value);
  }
  // The rules of basin's --steps, --tolerance and --threads, named by the keywords.
  spec.steps = static_cast<int>(schema::check("steps", steps, limits::kBasinSteps));
  spec.tolerance = schema::check("tolerance", tolerance, limits::kBasinTolerance);
  const int threads = threads_asked
                          ? static_cast<int>(schema::check("threads", *threads_asked, limits::kBasinThreads))
                          : cli::available_cores();

  std::string warm_start, failure;
  std::optional<cli::FoundGait> gait;
  Stability stability;
  BasinRun run;
  // Ctrl-C stops the workers between points and raises KeyboardInterrupt.
  run_interruptibly([&](const StopRequest& should_stop) {
    gait = cli::default_gait(problem, warm_start, failure);
    if (!gait) return;
    stability = analyze_stability(*problem.model, gait->x, problem.params, gait->dP_dx);
    cli::check_tolerance_floor("tolerance", spec.tolerance, *gait, stability);
    BasinRunOptions options;
    options.threads = threads;
    options.should_stop = should_stop;
    run = compute_basin(*problem.model, problem.params, gait->x, spec, problem.integrator, options);
  });

  py::dict d;
  if (!gait) {
    d["ok"] = false;
    d["failure"] = no_gait(problem, failure);
    d["json"] = py::none();
    return d;
  }
  const long n1 = spec.first.count, n2 = spec.second.count;
  py::array_t<std::uint8_t> outcome({n2, n1});
  py::array_t<int> walked({n2, n1});
  py::array_t<double> distance({n2, n1});
  auto o = outcome.mutable_data();
  auto s = walked.mutable_data();
  auto dist = distance.mutable_data();
  for (long i = 0; i < n1 * n2; ++i) {
    const bool have = i < static_cast<long>(run.points.size());
    o[i] = have ? static_cast<std::uint8_t>(run.points[i].outcome) : 255;
    s[i] = have ? run.points[i].steps : -1;
    dist[i] = have ? run.points[i].distance : std::numeric_limits<double>::quiet_NaN();
  }
  py::array_t<double> first(n1), second(n2);
  for (long i = 0; i < n1; ++i) first.mutable_data()[i] = spec.first.value(static_cast<int>(i));
  for (long i = 0; i < n2; ++i) second.mutable_data()[i] = spec.second.value(static_cast<int>(i));
  py::list outcome_names;
  for (int k = 0; k < kBasinOutcomeCount; ++k) outcome_names.append(to_string(static_cast<BasinOutcome>(k)));
  d["ok"] = true;
  d["failure"] = "";
  d["json"] = to_python(cli::basin_summary_json(problem, spec, BasinShard{}, threads, *gait, stability, run, nullptr));
  d["outcome"] = outcome;
  d["steps"] = walked;
  d["distance"] = distance;
  d["values"] = py::make_tuple(first, second);
  d["outcome_names"] = py::tuple(outcome_names);
  return d;
}

}  // namespace

void bind_basin(py::module_& m) {
  m.def("basin", [](const PyProblem& pp, const std::vector<std::tuple<std::string, double, double, long>>& grid,
                    const std::vector<std::pair<std::string, double>>& fix, std::int64_t steps,
                    double tolerance, const std::optional<std::int64_t>& threads) {
          std::vector<Axis> axes;
          for (const auto& [name, lo, hi, count] : grid) axes.push_back({name, lo, hi, count});
          return basin_py(pp, axes, fix, steps, tolerance, threads);
        },
        py::arg("problem"), py::arg("grid"), py::arg("fix"), py::arg("steps"),
        py::arg("tolerance"), py::arg("threads"), "gaitcycle basin (see gaitcycle.basin).");
}

}  // namespace gaitcycle::python
