#include "compass_walker.hpp"
#include "gaitcycle/autodiff_model.hpp"
#include "walker_factories.hpp"

namespace gaitcycle::walkers {

std::shared_ptr<const HybridModel> make_compass() { return std::make_shared<AutoDiffModel<CompassWalker>>(); }

}  // namespace gaitcycle::walkers
