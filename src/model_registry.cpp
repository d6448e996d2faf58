#include "gaitcycle/model_registry.hpp"

#include "echo.hpp"
#include "gaitcycle/errors.hpp"

namespace gaitcycle {

void ModelRegistry::add(const std::string& name, Factory factory) {
  factories_[name] = std::move(factory);
}

std::shared_ptr<const HybridModel> ModelRegistry::create(const std::string& name) const {
  const auto it = factories_.find(name);
  if (it != factories_.end()) return it->second();
  std::string known;
  for (const auto& entry : factories_) known += (known.empty() ? "" : ", ") + entry.first;
  throw InvalidInput("unknown model " + echo_text(name) + " (accepted: " + known + ")");
}

std::vector<std::string> ModelRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& entry : factories_) out.push_back(entry.first);
  return out;
}

}  // namespace gaitcycle
