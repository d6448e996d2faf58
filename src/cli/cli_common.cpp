#include "cli_common.hpp"

#include "echo.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/walkers/builtin_models.hpp"
#include "schema.hpp"

namespace gaitcycle::cli {

const ModelRegistry& cli_registry() {
  static const ModelRegistry registry = walkers::builtin_registry();
  return registry;
}

ParameterOverrides parse_overrides(const std::vector<std::string>& sets) {
  ParameterOverrides overrides;
  for (const std::string& item : sets) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InvalidInput("--set = " + echo_text(item) + ": must be NAME=VALUE, e.g. --set gamma=0.01");
    const std::string name = item.substr(0, eq);
    const std::string flag = "--set " + schema::key_name(name);
    if (overrides.count(name))
      throw InvalidInput(flag + ": given twice (each parameter at most once: which value was meant?)");
    overrides[name] = schema::flag_number(flag, item.substr(eq + 1), schema::RealRule{});
  }
  return overrides;
}

Eigen::VectorXd parse_state(const std::string& text, int n, const std::string& flag) {
  const std::string accepted = std::to_string(n) + " comma-separated finite numbers";
  std::vector<double> values;
  std::size_t begin = 0;
  while (true) {  // every comma separates two components: "" and a trailing comma are errors
    const std::size_t comma = text.find(',', begin);
    const std::string token = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    if (token.empty())
      schema::reject(flag, echo_text(text), accepted + " (component " + std::to_string(values.size()) + " is empty)");
    values.push_back(schema::flag_number(flag + " component " + std::to_string(values.size()), token,
                                         schema::RealRule{}));
    if (comma == std::string::npos) break;
    if (values.size() > static_cast<std::size_t>(n)) break;  // already too many: say so below
    begin = comma + 1;
  }
  if (static_cast<int>(values.size()) != n)
    schema::reject(flag, echo_text(text), accepted + " (got " + (values.size() > static_cast<std::size_t>(n) ? "more" : std::to_string(values.size())) + ")");
  return Eigen::Map<Eigen::VectorXd>(values.data(), n);
}

Eigen::VectorXd initial_state(const Problem& problem, const std::optional<std::string>& state_flag) {
  const int n = problem.model->info().state_dim();
  if (state_flag) return parse_state(*state_flag, n, "--state");
  if (problem.guess_state) return *problem.guess_state;
  throw InvalidInput(echo_path(problem.source) +
                     ": guess.state: missing, and no --state given (accepted: " + std::to_string(n) +
                     " numbers, the state just after heel strike)");
}

void require_plot_folder(const std::string& dir) {
  if (dir.empty()) schema::reject("--plot", echo_text(dir), "a folder's path (made if missing), not empty");
}

}  // namespace gaitcycle::cli
