#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"

namespace gaitcycle::cli {

int run_models(bool json) {
  const ModelRegistry& registry = cli_registry();
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const std::string& name : registry.names()) {
    const auto model = registry.create(name);
    const ModelInfo& info = model->info();
    if (json) {
      nlohmann::ordered_json params = nlohmann::ordered_json::array();
      for (const auto& p : info.parameters)
        params.push_back({{"name", p.name},
                          {"description", p.description},
                          {"default", p.default_value},
                          {"range", p.range_text()}});
      all.push_back({{"name", info.name},
                     {"description", info.description},
                     {"state_names", info.state_names},
                     {"phase_names", info.phase_names},
                     {"phase_state_names", info.phase_state_names},
                     {"params", params}});
      continue;
    }
    std::cout << info.name << ": " << info.description << "\n  state:";
    for (const auto& s : info.state_names) std::cout << " " << s;
    std::cout << "\n  phases:";
    for (int k = 0; k < info.phase_count(); ++k) {
      std::cout << " " << info.phase_names[k];
      if (!info.phase_state_names.empty()) {
        std::cout << " (";
        for (std::size_t i = 0; i < info.phase_state_names[k].size(); ++i)
          std::cout << (i ? " " : "") << info.phase_state_names[k][i];
        std::cout << ")";
      }
    }
    std::cout << "\n";
    for (const auto& p : info.parameters)
      std::cout << "  " << p.name << " (default " << p.default_value << ", accepted "
                << p.range_text() << "): " << p.description << "\n";
  }
  if (json) std::cout << all.dump(2) << "\n";
  return kExitOk;
}

}  // namespace gaitcycle::cli
