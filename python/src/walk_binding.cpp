// simulate: what `gaitcycle simulate` does (a walk of several steps from the guess or a
// state), with the trajectory as numpy arrays: every integrator step, or every
// integrator.output_dt, as `simulate --out` writes it.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

#include "binding_common.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/simulation.hpp"
#include "limits.hpp"
#include "report.hpp"
#include "schema.hpp"
#include "trajectory_columns.hpp"

namespace gaitcycle::python {
namespace {

py::dict simulate_py(const PyProblem& pp, std::int64_t steps_asked,
                     const std::optional<Eigen::VectorXd>& state) {
  // The rule of simulate's --steps, named by the keyword.
  const int steps = static_cast<int>(schema::check("steps", steps_asked, limits::kSimulateSteps));
  const Problem& problem = pp.problem;
  const Eigen::VectorXd x0 = initial_state(problem, state);
  const ModelInfo& info = problem.model->info();

  // simulate's columns (trajectory_columns.hpp), time, step and phase kept apart.
  const cli::TrajectoryColumns table = cli::trajectory_columns(info);
  const std::vector<std::string>& columns = table.names;

  std::vector<double> time, values;
  std::vector<int> step_of, phase_of;
  const std::size_t width = columns.size();
  const TrajectoryRecorder recorder = [&](const TrajectorySample& s) {
    time.push_back(s.time);
    step_of.push_back(s.step);
    phase_of.push_back(s.phase);
    values.resize(values.size() + width, std::numeric_limits<double>::quiet_NaN());
    double* row = values.data() + values.size() - width;
    for (int i = 0; i < s.dim; ++i) row[table.of_phase[s.phase][i]] = s.x[i];
  };
  WalkResult walk;
  Json json;
  {
    py::gil_scoped_release release;
    walk = simulate_walk(*problem.model, x0, problem.params, steps, problem.integrator, &recorder);
    json = cli::walk_json(problem, x0, walk);
  }
  const auto n = static_cast<py::ssize_t>(time.size());
  py::array_t<double> t(n), x({n, static_cast<py::ssize_t>(width)});
  py::array_t<int> st(n), ph(n);
  if (n) {
    std::memcpy(t.mutable_data(), time.data(), sizeof(double) * n);
    std::memcpy(x.mutable_data(), values.data(), sizeof(double) * values.size());
    std::memcpy(st.mutable_data(), step_of.data(), sizeof(int) * n);
    std::memcpy(ph.mutable_data(), phase_of.data(), sizeof(int) * n);
  }
  py::dict d;
  d["json"] = to_python(json);
  d["columns"] = columns;
  d["time"] = t;
  d["states"] = x;
  d["step"] = st;
  d["phase"] = ph;
  return d;
}

}  // namespace

void bind_walk(py::module_& m) {
  m.def("simulate", &simulate_py, py::arg("problem"), py::arg("steps"), py::arg("state"),
        "gaitcycle simulate (see gaitcycle.simulate).");
}

}  // namespace gaitcycle::python
