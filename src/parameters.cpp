#include "gaitcycle/parameters.hpp"

#include <cmath>
#include <sstream>

#include "echo.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"

namespace gaitcycle {

bool ParameterSpec::accepts(double value) const {
  if (!std::isfinite(value)) return false;
  const bool above = lower_inclusive ? value >= lower : value > lower;
  const bool below = upper_inclusive ? value <= upper : value < upper;
  return above && below;
}

std::string ParameterSpec::range_text() const {
  std::ostringstream out;
  out << (lower_inclusive && std::isfinite(lower) ? '[' : '(')
      << (std::isfinite(lower) ? format_number(lower) : "-inf") << ", "
      << (std::isfinite(upper) ? format_number(upper) : "inf")
      << (upper_inclusive && std::isfinite(upper) ? ']' : ')');
  return out.str();
}

int parameter_index(const std::vector<ParameterSpec>& specs, const std::string& name,
                    const std::string& model_name) {
  for (std::size_t i = 0; i < specs.size(); ++i)
    if (specs[i].name == name) return static_cast<int>(i);
  std::string known;
  for (const auto& s : specs) known += (known.empty() ? "" : ", ") + s.name;
  throw InvalidInput("unknown parameter " + echo_text(name) + " for model " + model_name +
                     " (accepted: " + known + ")");
}

void validate_parameter(const ParameterSpec& spec, double value, const std::string& model_name,
                        const std::string& field) {
  if (spec.accepts(value)) return;
  throw InvalidInput(field + " = " + format_number(value) + ": must be a number in " +
                     spec.range_text() + " (" + model_name + ": " + spec.description + ")");
}

void validate_parameter(const ParameterSpec& spec, double value, const std::string& model_name) {
  validate_parameter(spec, value, model_name, spec.name);
}

Eigen::VectorXd make_parameter_vector(const std::vector<ParameterSpec>& specs,
                                      const std::map<std::string, double>& given,
                                      const std::string& model_name) {
  Eigen::VectorXd p(static_cast<Eigen::Index>(specs.size()));
  for (std::size_t i = 0; i < specs.size(); ++i) p[i] = specs[i].default_value;
  for (const auto& [name, value] : given) p[parameter_index(specs, name, model_name)] = value;
  for (std::size_t i = 0; i < specs.size(); ++i) validate_parameter(specs[i], p[i], model_name);
  return p;
}

}  // namespace gaitcycle
