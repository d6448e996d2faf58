#pragma once
/// @file
/// k consecutive steps of a model as one step: the phases of `base` repeated k times. Its
/// step map is P^k, so its fixed points are the period-k gaits of `base`, and every solver
/// (Newton, multiple shooting with k copies of the step closing after k impacts,
/// stability, continuation) works on them unchanged.

#include <memory>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/hybrid_model.hpp"

namespace gaitcycle {

/// k steps of `base` as one step (phases k * K of them); shares `base`, immutable.
class RepeatedStepModel final : public HybridModel {
 public:
  /// `steps` = k in [1, 64], else InvalidInput.
  RepeatedStepModel(std::shared_ptr<const HybridModel> base, int steps);

  /// The base model's info with k * K phases ("step s <name>") and, for k > 1, the name
  /// "<base> xk".
  const ModelInfo& info() const override { return info_; }
  /// k, the base steps per step.
  int steps() const { return steps_; }
  /// The model whose steps are repeated.
  const HybridModel& base() const { return *base_; }
  /// Phase of the base model.
  int base_phase(int phase) const { return phase % base_phases_; }
  /// Whether the phase ends a base step.
  bool ends_step(int phase) const { return base_phase(phase) == base_phases_ - 1; }

  void flow(int k, const double* x, const double* p, double* dx, double* A, double* B) const override {
    base_->flow(base_phase(k), x, p, dx, A, B);
  }
  /// The base model's flow_tangent for the phase.
  void flow_tangent(int k, const double* x, const double* p, const double* Phi,
                    const double* Phip, double* dx, double* dPhi, double* dPhip) const override {
    base_->flow_tangent(base_phase(k), x, p, Phi, Phip, dx, dPhi, dPhip);
  }
  double guard(int k, const double* x, const double* p, double* gx, double* gp) const override {
    return base_->guard(base_phase(k), x, p, gx, gp);
  }
  /// The base model's direction for the phase.
  GuardDirection guard_direction(int k) const override { return base_->guard_direction(base_phase(k)); }
  bool event_admissible(int k, const double* x, const double* p) const override {
    return base_->event_admissible(base_phase(k), x, p);
  }
  /// The base reset; at a base step's end inside the cycle, followed by the base's entry
  /// map into its phase 0 (the next base step starts there).
  void reset(int k, const double* x, const double* p, double* xp, double* Rx, double* Rp) const override;
  void enter(const double* x, const double* p, double* z, double* dzdx, double* dzdp) const override {
    base_->enter(x, p, z, dzdx, dzdp);
  }
  FallKind check_fall(int k, const double* x, const double* p) const override {
    return base_->check_fall(base_phase(k), x, p);
  }
  bool complete_section_state(double* x, const double* p) const override {
    return base_->complete_section_state(x, p);
  }
  int search_dimension() const override { return base_->search_dimension(); }
  bool search_point(const double* u, const double* p, double* x) const override {
    return base_->search_point(u, p, x);
  }
  bool body_state(int k, const double* x, const double* p, BodyState& out) const override {
    return base_->body_state(base_phase(k), x, p, out);
  }
  bool frame_shift(int k, const double* x, const double* p, double* shift) const override {
    return base_->frame_shift(base_phase(k), x, p, shift);
  }

 private:
  std::shared_ptr<const HybridModel> base_;
  int steps_;
  int base_phases_;
  ModelInfo info_;
};

}  // namespace gaitcycle
