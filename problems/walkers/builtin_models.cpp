#include "gaitcycle/walkers/builtin_models.hpp"

#include "walker_factories.hpp"

namespace gaitcycle::walkers {

void register_builtin_models(ModelRegistry& registry) {
  registry.add("simplest", make_simplest);
  registry.add("compass", make_compass);
  registry.add("curved", make_curved);
  registry.add("flat", make_flat);
  registry.add("kneed", make_kneed);
}

ModelRegistry builtin_registry() {
  ModelRegistry registry;
  register_builtin_models(registry);
  return registry;
}

}  // namespace gaitcycle::walkers
