#pragma once
// Shared pieces of the Python bindings (the extension module gaitcycle._gaitcycle).
//
// Every computing function takes a PyProblem, releases the GIL for the computation (which
// touches no Python object) and builds its Python result afterwards: a dict whose "json"
// entry is the object `gaitcycle ... --json` prints for the same question, plus numpy arrays
// the JSON does not carry. The Python package (python/gaitcycle) wraps these in result
// classes.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gaitcycle/model_registry.hpp"
#include "gaitcycle/problem.hpp"
#include "gaitcycle/stop.hpp"

namespace gaitcycle::python {

namespace py = pybind11;
using Json = nlohmann::ordered_json;

/// A problem as Python holds it: the parsed problem and what it was parsed from, so that
/// parameter overrides re-parse it exactly as the CLI's `--set` does (the guess keeps
/// belonging to the file's own parameters). Immutable once made.
struct PyProblem {
  std::string text;              ///< the problem's JSON text
  std::string source;            ///< names it in messages: the path as given, or "<dict>"
  bool from_file = false;        ///< whether `source` is a file name
  ParameterOverrides overrides;  ///< applied after the file's values
  Problem problem;               ///< parsed from text with overrides
};

/// The built-in walkers' registry (the CLI's).
const ModelRegistry& registry();

/// nlohmann JSON -> Python objects (dicts keep the key order). A non-finite number becomes
/// None, as dump() writes it (null), so that the dict equals the CLI's printed JSON.
py::object to_python(const Json& j);

/// A copy of v as a 1-d numpy array of float64.
py::array_t<double> to_numpy(const Eigen::VectorXd& v);
/// A copy of m as a 2-d C-ordered numpy array of float64 (None for an empty matrix).
py::object to_numpy(const Eigen::MatrixXd& m);

/// The CLI's one-line reason when no gait comes out: "no gait: SOURCE: WHAT".
std::string no_gait(const Problem& problem, const std::string& what);

/// The `state=` argument checked against the model (InvalidInput otherwise): size and
/// finite entries, with the library's message.
void check_state(const Problem& problem, const Eigen::VectorXd& state);

/// The guess state: `state` if given, else the problem's guess.state; InvalidInput (the
/// CLI's message, naming the keyword) when there is neither.
Eigen::VectorXd initial_state(const Problem& problem, const std::optional<Eigen::VectorXd>& state);

/// A message of the CLI's with each of `flags` ({"--flag", "keyword"}) written as the
/// keyword argument the bindings take for it ("--segments = 0: ..." -> "segments = 0: ...").
/// A flag is replaced only as a whole word ("--to" is not "--tolerance").
std::string flags_as_keywords(std::string message,
                              const std::vector<std::pair<std::string, std::string>>& flags);

/// Runs `work(should_stop)` without the GIL on a thread of its own, while the calling
/// thread (which holds the GIL) checks for Ctrl-C every 100 ms: on a signal `should_stop`
/// turns true (the library's searches, continuations and basins then end early), and once
/// `work` has returned the pending KeyboardInterrupt is raised; `work`'s own exception is
/// rethrown as it was.
void run_interruptibly(const std::function<void(const StopRequest& should_stop)>& work);

void bind_problem(py::module_& m);
void bind_solve(py::module_& m);
void bind_walk(py::module_& m);
void bind_branch(py::module_& m);
void bind_basin(py::module_& m);

}  // namespace gaitcycle::python
