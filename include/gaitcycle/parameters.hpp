#pragma once
/// @file
/// Named, documented, range-checked model parameters. A model lists its parameters as
/// ParameterSpecs; a parameter vector is ordered like that list. Names make every
/// parameter addressable from problem files, `--set` and (later) continuation.

#include <Eigen/Core>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "gaitcycle/errors.hpp"

namespace gaitcycle {

/// One named model parameter: meaning, default and accepted range.
struct ParameterSpec {
  std::string name;         ///< e.g. "gamma"
  std::string description;  ///< meaning and unit, e.g. "slope angle [rad]"
  double default_value = 0.0;  ///< used when a problem file does not set it
  double lower = -std::numeric_limits<double>::infinity();  ///< lower end of the range
  double upper = std::numeric_limits<double>::infinity();   ///< upper end of the range
  bool lower_inclusive = true;  ///< whether `lower` itself is accepted
  bool upper_inclusive = true;  ///< whether `upper` itself is accepted

  /// Whether `value` is finite and inside the range.
  bool accepts(double value) const;
  /// Human-readable accepted range, e.g. "[0, 1)".
  std::string range_text() const;
};

/// Index of `name` in `specs`, or throws InvalidInput listing the known names.
int parameter_index(const std::vector<ParameterSpec>& specs, const std::string& name,
                    const std::string& model_name);

/// Throws InvalidInput if `value` is non-finite or outside the spec's range: "NAME = VALUE:
/// must be a number in RANGE (MODEL: DESCRIPTION)"; the description says why a range ends
/// where it does when that is not plain from the meaning.
void validate_parameter(const ParameterSpec& spec, double value, const std::string& model_name);

/// The same, naming the value `field` (e.g. "params.gamma" or "--set gamma").
void validate_parameter(const ParameterSpec& spec, double value, const std::string& model_name,
                        const std::string& field);

/// Builds the parameter vector: defaults, overridden by `given` (all names checked), each
/// value validated.
Eigen::VectorXd make_parameter_vector(const std::vector<ParameterSpec>& specs,
                                      const std::map<std::string, double>& given,
                                      const std::string& model_name);

}  // namespace gaitcycle
