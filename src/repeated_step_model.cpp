#include "gaitcycle/repeated_step_model.hpp"

#include "gaitcycle/errors.hpp"

namespace gaitcycle {

RepeatedStepModel::RepeatedStepModel(std::shared_ptr<const HybridModel> base, int steps)
    : base_(std::move(base)), steps_(steps), base_phases_(base_->info().phase_count()),
      info_(base_->info()) {
  if (steps < 1 || steps > 64)
    throw InvalidInput("cycle steps = " + std::to_string(steps) + ": must be an integer in [1, 64]");
  info_.phase_names.clear();
  for (int s = 0; s < steps; ++s)
    for (const std::string& name : base_->info().phase_names)
      info_.phase_names.push_back("step " + std::to_string(s) + " " + name);
  if (steps > 1) info_.name = base_->info().name + " x" + std::to_string(steps);
}

}  // namespace gaitcycle
