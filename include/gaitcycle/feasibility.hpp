#pragma once
/// @file
/// Is a gait physically possible? The models assume the stance foot stays down without
/// slipping, the trailing foot leaves the ground at heel strike (no double support) and
/// the landing foot is pushed out of the ground; they ignore the swing foot passing through
/// the slope near mid-stance. These figures say how far a gait is from breaking each
/// assumption, from the model's BodyState (HybridModel::body_state) along the step.
///
/// Ground reaction at the stance contact: R = M a_com - M g (total external force minus
/// gravity), in the slope frame (normal = outward slope normal), divided by the weight M |g|.

#include <Eigen/Core>
#include <string>

#include "gaitcycle/hybrid_model.hpp"
#include "gaitcycle/simulation.hpp"

namespace gaitcycle {

/// The physical-validity figures of one gait (see the file's description).
struct Feasibility {
  bool available = false;  ///< false: the model has no BodyState (nothing below is set)
  /// Minimum over the whole step (every phase, ends included) of R_n / (M |g|); negative:
  /// the stance foot would lift off.
  double min_normal_force = 0.0;
  /// Maximum over the step of |R_t / R_n|: the friction coefficient the gait needs
  /// (infinite where R_n <= 0).
  double max_friction_ratio = 0.0;
  /// |I_t / I_n| of the heel-strike impulse I = M (v_com+ - v_com-) at the landing foot.
  double heel_strike_impulse_ratio = 0.0;
  /// I_n / M: positive when the landing foot is pushed out of the ground.
  double heel_strike_impulse_normal = 0.0;
  /// Normal velocity of the trailing foot's contact point (for flat feet its toe) just
  /// after heel strike: positive means it lifts off, as the model assumes.
  double trailing_foot_normal_velocity = 0.0;
  /// Lowest interior minimum over the step of the swing foot's lowest point above the
  /// slope, in leg lengths (0 if the foot comes near the slope only at lift-off and
  /// landing); negative: the foot passes through the slope (the scuff the model ignores).
  double min_swing_foot_height = 0.0;
  double scuff_duration = 0.0;  ///< time the swing foot spends below the slope
  /// min_normal_force > 0, trailing_foot_normal_velocity > 0, heel_strike_impulse_normal > 0.
  bool valid = false;
  std::string message;  ///< which assumption fails, or "" when valid / unavailable
};

/// Samples per step for the extrema (plus every phase end): the minima of smooth signals
/// sampled at T / 4000 are within ~1e-7 (relative) of the true ones.
inline constexpr int kFeasibilitySamples = 4000;

/// Whether the model describes its bodies (HybridModel::body_state), asked where phase 0
/// starts from the section state x (HybridModel::enter: phase 0 may have its own size).
bool describes_bodies(const HybridModel& model, const Eigen::VectorXd& x, const Eigen::VectorXd& p);

/// The figures for the gait with fixed point x and period `period` (every base step of a
/// RepeatedStepModel ends in a heel strike; the worst one is reported).
Feasibility assess_feasibility(const HybridModel& model, const Eigen::VectorXd& x,
                               const Eigen::VectorXd& p, double period,
                               const IntegratorOptions& integrator);

}  // namespace gaitcycle
