// gaitcycle._gaitcycle: the extension module behind the Python package gaitcycle.

#include "binding_common.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/version.hpp"

PYBIND11_MODULE(_gaitcycle, m) {
  namespace gp = gaitcycle::python;
  m.doc() = "gaitcycle's C++ core (use the package gaitcycle, which wraps it).";
  m.attr("__version__") = gaitcycle::version();
  m.def("version_report", &gaitcycle::version_report,
        "What `gaitcycle --version` prints, for this process: the version, the commit, and the "
        "files Ipopt, MUMPS and BLAS were loaded from.");
  // Bad input (a problem file, a parameter, an option, an argument): ValueError's subclass
  // gaitcycle.InvalidInput, with the library's one-line message.
  auto& invalid = gp::py::register_exception<gaitcycle::InvalidInput>(m, "InvalidInput", PyExc_ValueError);
  invalid.attr("__module__") = "gaitcycle";
  invalid.attr("__doc__") =
      "Invalid input: a problem file, parameter, option or argument. A ValueError whose "
      "message is the CLI's one line naming the field, the value and what is accepted.";
  gp::bind_problem(m);
  gp::bind_solve(m);
  gp::bind_walk(m);
  gp::bind_branch(m);
  gp::bind_basin(m);
}
