#pragma once
// A user-defined walker: the rimless wheel (spokes of length 1, angle 2 alpha between
// neighbours, slope gamma). It plugs into gaitcycle exactly as the built-in walkers do:
// write the model once, templated on the scalar, and wrap it in AutoDiffModel.
//
// State [theta, theta_dot], theta the stance spoke's angle from vertical (positive in the
// rolling direction). Stance: inverted pendulum theta'' = sin(theta). The next spoke lands
// when theta = gamma + alpha; the stance spoke then becomes the one at theta - 2 alpha and
// angular momentum about the new contact scales the rate by cos(2 alpha). Known answer:
// theta_dot* = cot(2 alpha) sqrt(4 sin(alpha) sin(gamma)) at theta = gamma - alpha, and the
// step map's multiplier is cos^2(2 alpha).

#include <Eigen/Core>
#include <cmath>

#include "gaitcycle/autodiff_model.hpp"

namespace rimless {

struct RimlessWheel {
  static constexpr int kStateDim = 2;
  static constexpr int kParamDim = 2;
  template <class T>
  using State = Eigen::Matrix<T, kStateDim, 1>;
  template <class T>
  using Params = Eigen::Matrix<T, kParamDim, 1>;

  static gaitcycle::ModelInfo info() {
    gaitcycle::ModelInfo info;
    info.name = "rimless_wheel";
    info.description = "rimless wheel: spokes 2 alpha apart rolling down a slope gamma";
    info.state_names = {"theta", "theta_dot"};
    info.phase_names = {"stance"};
    info.parameters = {
        {"gamma", "slope angle [rad]", 0.08, -M_PI / 4, M_PI / 4, true, true},
        {"alpha", "half the angle between neighbouring spokes [rad]", M_PI / 8, 0.0, M_PI / 4,
         false, false},
    };
    return info;
  }

  template <class T>
  static State<T> flow(int, const State<T>& x, const Params<T>&) {
    using std::sin;
    return State<T>(x[1], sin(x[0]));
  }
  template <class T>
  static T guard(int, const State<T>& x, const Params<T>& p) {
    return x[0] - (p[0] + p[1]);
  }
  static gaitcycle::GuardDirection guard_direction(int) {
    return gaitcycle::GuardDirection::kIncreasing;
  }
  static bool event_admissible(int, const State<double>&, const Params<double>&) { return true; }
  template <class T>
  static State<T> reset(int, const State<T>& x, const Params<T>& p) {
    using std::cos;
    return State<T>(x[0] - 2.0 * p[1], cos(2.0 * p[1]) * x[1]);
  }
  /// Rolling back (the wheel stopped short of the next spoke) is a fall.
  static gaitcycle::FallKind check_fall(int, const State<double>& x, const Params<double>&) {
    return x[1] < 0.0 ? gaitcycle::FallKind::kBackward : gaitcycle::FallKind::kNone;
  }
};

using RimlessWheelModel = gaitcycle::AutoDiffModel<RimlessWheel>;

}  // namespace rimless
