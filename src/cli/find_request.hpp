#pragma once
// What `find` is asked, its arguments parsed: the CLI makes one from its flags
// (find_command.cpp), the Python bindings from keyword arguments (solve_binding.cpp).
// Checks and messages name the CLI's flags; the bindings write them as keywords.

#include <Eigen/Core>
#include <optional>
#include <string>

namespace gaitcycle::cli {

struct FindRequest {
  std::string solver = "ipopt";          ///< "ipopt" or "newton"
  std::optional<Eigen::VectorXd> state;  ///< --state (else the file's guess.state)
  std::optional<double> period;          ///< --period (all K steps with cycle_steps K)
  std::optional<int> segments;           ///< unset: the problem file's
  std::string warm_start;                ///< "", "guess", "ivp" or "search"
  bool all = false;                      ///< every period-one gait the search finds
  std::optional<unsigned> seed;          ///< unset: the problem file's
  int cycle_steps = 1;                   ///< a period-K gait
};

}  // namespace gaitcycle::cli
