#pragma once
// A solver's answer in one shape for output: what either `find` solver returns.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gaitcycle::cli {

struct FoundGait {
  bool converged = false;
  std::string solver;   ///< "newton" or "ipopt"
  std::string status;   ///< the solver's status identifier
  std::string message;
  Eigen::VectorXd x;    ///< fixed point on the section
  double period = 0.0;
  std::vector<double> phase_durations;
  double residual = 0.0;  ///< max |P(x) - x| of the event simulation
  int iterations = 0;
  double seconds = 0.0;
  Eigen::MatrixXd dP_dx;
  Eigen::MatrixXd section_basis;  ///< the section's tangent space at x
  nlohmann::ordered_json solver_details = nlohmann::ordered_json::object();
};

}  // namespace gaitcycle::cli
