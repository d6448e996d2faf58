#pragma once
// One translation unit per walker: each AutoDiffModel instantiation is large, and compiled
// together they exceeded the compiler's per-unit inlining budget (the compass step went from
// 51 to 68-73 us when the curved and flat walkers joined it in one file).

#include <memory>

#include "gaitcycle/hybrid_model.hpp"

namespace gaitcycle::walkers {

std::shared_ptr<const HybridModel> make_simplest();
std::shared_ptr<const HybridModel> make_compass();
std::shared_ptr<const HybridModel> make_curved();
std::shared_ptr<const HybridModel> make_flat();
std::shared_ptr<const HybridModel> make_kneed();

}  // namespace gaitcycle::walkers
