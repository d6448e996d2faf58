#pragma once
// A `gaitcycle continue` JSON (its --json object, or --out FILE.json) read back for
// pictures: the branches, their points and bifurcations.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gaitcycle/parameters.hpp"

namespace gaitcycle::cli {

struct BranchFilePoint {
  double parameter = 0.0;
  Eigen::VectorXd x;                 ///< fixed point (the cycle's first section state)
  double period = 0.0;               ///< of the whole cycle
  std::vector<double> step_periods;  ///< one per step of the cycle
  Eigen::VectorXcd multipliers;      ///< on the section
  double max_abs_multiplier = 0.0;
  bool stable = false;
};

struct BranchFileBifurcation {
  std::string type;  ///< "fold", "period_doubling" or "neimark_sacker"
  BranchFilePoint point;
};

struct BranchFileBranch {
  int cycle_steps = 1;
  std::string status;
  std::vector<BranchFilePoint> points;
  std::vector<BranchFileBifurcation> bifurcations;
};

struct BranchFile {
  std::string source;  ///< file name, for messages
  std::string model;
  std::vector<std::string> parameter_names;  ///< of "params", in order
  Eigen::VectorXd params;                    ///< the run's (the continued one at its start)
  std::string parameter;                     ///< the continued parameter
  std::optional<ParameterSpec> parameter_spec;  ///< when the model is a built-in one
  std::vector<std::string> state_names;
  std::vector<BranchFileBranch> branches;
};

/// Whether a JSON document is a `continue` result (it has "branches"; problem files may not).
bool is_branch_json(const nlohmann::ordered_json& j);

/// Reads a `continue` result; InvalidInput naming `source` and the field on anything
/// missing or mistyped.
BranchFile read_branch_json(const nlohmann::ordered_json& j, const std::string& source);

/// "simplest, γ from 0.009 to 0.0186" for a title (enhanced text): the model, the
/// continued parameter's range over every point and the other parameters.
std::string branch_title(const BranchFile& f);

/// The continued parameter's axis label, with its description when the model is known.
std::string branch_parameter_label(const BranchFile& f);

/// The short label of a bifurcation type in pictures: PD, LP (fold), NS.
std::string bifurcation_label(const std::string& type);

}  // namespace gaitcycle::cli
