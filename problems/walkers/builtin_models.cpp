#include "builtin_models.hpp"

#include <memory>

#include "compass_walker.hpp"
#include "flat_walker.hpp"
#include "gaitcycle/autodiff_model.hpp"
#include "simplest_walker.hpp"

namespace gaitcycle::walkers {

void register_builtin_models(ModelRegistry& registry) {
  registry.add("simplest", [] { return std::make_shared<AutoDiffModel<SimplestWalker>>(); });
  registry.add("compass", [] { return std::make_shared<AutoDiffModel<CompassWalker>>(); });
  registry.add("curved", [] { return std::make_shared<AutoDiffModel<CurvedWalker>>(); });
  registry.add("flat", [] { return std::make_shared<AutoDiffModel<FlatWalker>>(); });
}

ModelRegistry builtin_registry() {
  ModelRegistry registry;
  register_builtin_models(registry);
  return registry;
}

}  // namespace gaitcycle::walkers
