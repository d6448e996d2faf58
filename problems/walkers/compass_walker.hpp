#pragma once
// `compass`: the point-feet compass-gait walker (Goswami, Thuilot and Espiau 1998), with
// parameters gamma, beta = m / m_H and a (foot to leg mass over leg length; b = 1 - a).
// Equations derived in biped_dynamics.hpp; one phase (swing), ended by heel strike.

#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "biped_dynamics.hpp"
#include "gaitcycle/hybrid_model.hpp"
#include "point_foot.hpp"

namespace gaitcycle::walkers {

/// Fall test shared by the point-feet walkers: the stance leg past horizontal.
inline FallKind stance_leg_fall(double theta) {
  constexpr double kHorizontal = M_PI / 2;
  if (theta <= -kHorizontal) return FallKind::kForward;
  if (theta >= kHorizontal) return FallKind::kBackward;
  return FallKind::kNone;
}

/// State names shared by the two-leg walkers, in the section's order.
inline std::vector<std::string> biped_state_names() {
  return {"theta_st", "phi", "theta_st_dot", "phi_dot"};
}

/// Stance leg above the slope; the swing leg anywhere short of folding over (solver bounds).
inline void set_biped_state_bounds(ModelInfo& info) {
  const double inf = std::numeric_limits<double>::infinity();
  info.state_lower = {-M_PI / 2, -M_PI, -inf, -inf};
  info.state_upper = {M_PI / 2, M_PI, inf, inf};
}

/// Accepted slope range of the walkers (uphill allowed: no gait exists there).
inline ParameterSpec slope_parameter(double default_value) {
  return {"gamma", "slope angle [rad], positive downhill", default_value, -M_PI / 4, M_PI / 4,
          true, true};
}

struct CompassWalker {
  static constexpr int kStateDim = 4;
  static constexpr int kParamDim = BipedParams::kCount;
  template <class T>
  using State = Eigen::Matrix<T, kStateDim, 1>;
  template <class T>
  using Params = Eigen::Matrix<T, kParamDim, 1>;

  static ModelInfo info() {
    ModelInfo info;
    info.name = "compass";
    info.description = "point-feet compass gait: hip mass, leg masses at distance a from the feet";
    info.state_names = biped_state_names();
    info.phase_names = {"swing"};
    set_biped_state_bounds(info);
    info.parameters = {
        slope_parameter(0.0523598775598299),
        {"beta", "leg mass / hip mass (0: Garcia's simplest walker)", 0.5, 0.0,
         std::numeric_limits<double>::infinity(), true, false},
        {"a", "foot-to-leg-mass distance / leg length (b = 1 - a)", 0.5, 0.0, 1.0, true, false},
    };
    return info;
  }

  template <class T>
  static State<T> flow(int, const State<T>& x, const Params<T>& p) {
    return biped_flow<PointFoot>(x, p);
  }
  template <class T>
  static T guard(int, const State<T>& x, const Params<T>& p) {
    return PointFoot::heel_strike(x[0], x[1], p);
  }
  static GuardDirection guard_direction(int) { return GuardDirection::kDecreasing; }
  /// Heel strike counts once the swing foot is ahead of the stance foot (phi < 0).
  static bool event_admissible(int, const State<double>& x, const Params<double>&) {
    return x[1] < 0.0;
  }
  template <class T>
  static State<T> reset(int, const State<T>& x, const Params<T>& p) {
    return biped_impact<PointFoot>(x, p);
  }
  static FallKind check_fall(int, const State<double>& x, const Params<double>&) {
    return stance_leg_fall(x[0]);
  }
};

}  // namespace gaitcycle::walkers
