#include "gaitcycle/repeated_step_model.hpp"

#include <Eigen/Core>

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
  if (!base_->info().phase_state_names.empty()) {
    info_.phase_state_names.clear();
    for (int s = 0; s < steps; ++s)
      for (const auto& names : base_->info().phase_state_names) info_.phase_state_names.push_back(names);
  }
}

void RepeatedStepModel::reset(int k, const double* x, const double* p, double* xp, double* Rx,
                              double* Rp) const {
  const bool inner_step_end = ends_step(k) && k + 1 < info_.phase_count();
  if (!inner_step_end) {
    base_->reset(base_phase(k), x, p, xp, Rx, Rp);
    return;
  }
  // A base step ends inside the cycle: Delta back to the section, then the base's entry map
  // into its phase 0, z = E(Delta(x)), with the chain rule for the Jacobians.
  const ModelInfo& base = base_->info();
  const int n = base.state_dim(), n0 = base.phase_dim(0), nk = base.phase_dim(base_phase(k));
  const int m = base.parameter_count();
  Eigen::VectorXd y(n);
  Eigen::MatrixXd Dx(n, nk), Dp(n, m), Ex(n0, n), Ep(n0, m);
  base_->reset(base_phase(k), x, p, y.data(), Rx ? Dx.data() : nullptr, Rp ? Dp.data() : nullptr);
  base_->enter(y.data(), p, xp, Rx ? Ex.data() : nullptr, Rp ? Ep.data() : nullptr);
  if (Rx) Eigen::Map<Eigen::MatrixXd>(Rx, n0, nk) = Ex * Dx;
  if (Rp) Eigen::Map<Eigen::MatrixXd>(Rp, n0, m) = Ex * Dp + Ep;
}

}  // namespace gaitcycle
