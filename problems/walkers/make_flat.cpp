#include "flat_walker.hpp"
#include "gaitcycle/autodiff_model.hpp"
#include "walker_factories.hpp"

namespace gaitcycle::walkers {

std::shared_ptr<const HybridModel> make_flat() { return std::make_shared<AutoDiffModel<FlatWalker>>(); }

}  // namespace gaitcycle::walkers
