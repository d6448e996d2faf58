#pragma once
/// @file
/// What papers report of a gait besides its fixed point: how far and how fast it walks,
/// and what it costs. Computed from the model's body description (HybridModel::body_state,
/// frame_shift) along one step of the model from the fixed point; for a period-K cycle
/// (RepeatedStepModel) that step is the whole cycle, so the figures are per cycle.
///
/// Units are the model's: the built-in walkers use leg length l = 1 and gravity g = 1
/// (README, Model conventions), time in sqrt(l/g).

#include <Eigen/Core>

#include "gaitcycle/hybrid_model.hpp"
#include "gaitcycle/simulation.hpp"

namespace gaitcycle {

/// Figures of a periodic gait (see measure_gait).
struct GaitMeasures {
  /// False if the model does not describe its body and frame shifts, or no step completes
  /// from the state given; the figures are then NaN.
  bool available = false;
  /// Distance along the slope that the walker advances per step (the sum of the frame
  /// shifts at its events: the stance contact's advance, equal to the hip's for a periodic
  /// gait, whatever the foot rolls or pivots on), in leg lengths.
  double step_length = 0.0;
  /// step_length / period, in sqrt(g l).
  double speed = 0.0;
  /// speed^2 / (|g| l) with l the model's length unit (the leg length of the built-in walkers).
  double froude_number = 0.0;
  /// Mechanical cost of transport: the actuators' positive work per step / (weight x
  /// step_length). A HybridModel has no inputs, so every gait it walks is passive: 0.
  double cost_of_transport = 0.0;
  /// What gravity supplies: its work per step, m g . (drop of the centre of mass) /
  /// (weight x step_length); sin(slope) for a periodic gait on a slope.
  double gravity_cost_of_transport = 0.0;
};

/// The figures of the gait of `model` through the section state x (its fixed point) at
/// parameters p, from one step simulated with `integrator`. `period` is the step's duration
/// as the solver found it (the speed's denominator).
GaitMeasures measure_gait(const HybridModel& model, const Eigen::VectorXd& x,
                          const Eigen::VectorXd& p, double period,
                          const IntegratorOptions& integrator = {});

}  // namespace gaitcycle
