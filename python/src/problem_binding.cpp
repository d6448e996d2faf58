// gaitcycle._gaitcycle.Problem: a parsed problem file, and the model registry's listing.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <fstream>
#include <sstream>

#include "binding_common.hpp"
#include "gaitcycle/errors.hpp"

namespace gaitcycle::python {
namespace {

PyProblem load_file(const std::string& path, const ParameterOverrides& overrides) {
  PyProblem p;
  // The library reads and checks the file (its messages are the CLI's); the text is kept
  // for re-parsing with other overrides.
  p.problem = load_problem_file(path, registry(), overrides);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  p.text = text.str();
  p.source = path;
  p.from_file = true;
  p.overrides = overrides;
  return p;
}

PyProblem load_text(const std::string& text, const std::string& source,
                    const ParameterOverrides& overrides) {
  PyProblem p;
  p.problem = parse_problem(text, source, registry(), overrides);
  p.text = text;
  p.source = source;
  p.overrides = overrides;
  return p;
}

// The same problem with other overrides (replacing the earlier ones name by name) and,
// if given, another text (the same file with some sections changed).
PyProblem derive(const PyProblem& from, const std::optional<std::string>& text,
                 const ParameterOverrides& overrides) {
  PyProblem p;
  p.text = text ? *text : from.text;
  p.source = from.source;
  p.from_file = from.from_file;
  p.overrides = from.overrides;
  for (const auto& [name, value] : overrides) p.overrides[name] = value;
  p.problem = parse_problem(p.text, p.source, registry(), p.overrides);
  return p;
}

py::dict params_dict(const Problem& problem, const Eigen::VectorXd& values) {
  py::dict d;
  const auto& specs = problem.model->info().parameters;
  for (std::size_t i = 0; i < specs.size(); ++i) d[py::str(specs[i].name)] = values[i];
  return d;
}

py::dict info_dict(const ModelInfo& info) {
  py::list params;
  for (const auto& s : info.parameters) {
    py::dict d;
    d["name"] = s.name;
    d["description"] = s.description;
    d["default"] = s.default_value;
    d["range"] = s.range_text();
    d["lower"] = s.lower;
    d["upper"] = s.upper;
    d["lower_inclusive"] = s.lower_inclusive;
    d["upper_inclusive"] = s.upper_inclusive;
    params.append(d);
  }
  py::dict d;
  d["name"] = info.name;
  d["description"] = info.description;
  d["state_names"] = info.state_names;
  d["phase_names"] = info.phase_names;
  d["phase_state_names"] = info.phase_state_names;
  d["params"] = params;
  std::vector<std::string> dependent;
  for (int i : info.section_dependent) dependent.push_back(info.state_names[i]);
  d["section_dependent"] = dependent;
  return d;
}

py::dict problem_dict(const PyProblem& p) {
  const Problem& problem = p.problem;
  py::dict d;
  d["source"] = p.source;
  d["from_file"] = p.from_file;
  d["text"] = p.text;
  d["description"] = problem.description;
  d["model"] = info_dict(problem.model->info());
  d["params"] = params_dict(problem, problem.params);
  d["file_params"] = params_dict(problem, problem.file_params);
  py::dict overrides;
  for (const auto& [name, value] : p.overrides) overrides[py::str(name)] = value;
  d["overrides"] = overrides;
  d["guess_state"] = problem.guess_state ? py::object(to_numpy(*problem.guess_state)) : py::none();
  d["guess_period"] = problem.guess_period ? py::object(py::float_(*problem.guess_period)) : py::none();
  if (problem.continuation) {
    const ContinuationOptions& c = *problem.continuation;
    py::dict cd;
    cd["param"] = c.parameter;
    cd["from"] = c.from;
    cd["to"] = c.to;
    cd["method"] = c.method == ContinuationMethod::kNatural ? "natural" : "arclength";
    cd["cycle_steps"] = c.cycle_steps;
    cd["cascade"] = problem.continuation_given.cascade.value_or(1);
    d["continuation"] = cd;
  } else {
    d["continuation"] = py::none();
  }
  return d;
}

}  // namespace

void bind_problem(py::module_& m) {
  py::class_<PyProblem>(m, "Problem", "A parsed, checked problem (wrapped by gaitcycle.Problem).")
      .def("info", &problem_dict, "What the problem holds, as a dict.")
      .def("derive", &derive, py::arg("text"), py::arg("overrides"),
           "The problem re-parsed with more overrides (and another text if given).");
  m.def("load_file", &load_file, py::arg("path"), py::arg("overrides"),
        "Reads and checks a problem file (load_problem_file).");
  m.def("load_text", &load_text, py::arg("text"), py::arg("source"), py::arg("overrides"),
        "Parses and checks the JSON text of a problem (parse_problem).");
  m.def("models", []() {
    py::list all;
    for (const std::string& name : registry().names()) all.append(info_dict(registry().create(name)->info()));
    return all;
  }, "The built-in walkers (gaitcycle models --json, with the ranges' bounds).");
}

}  // namespace gaitcycle::python
