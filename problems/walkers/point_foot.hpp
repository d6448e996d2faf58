#pragma once
// Contact geometry of a point foot: the leg pivots about a fixed point on the slope.
// This is the foot component of BipedWalker; curved and flat feet replace it.

#include "planar.hpp"

namespace gaitcycle::walkers {

struct PointFoot {
  static constexpr int kParamDim = 0;

  /// Hip position (leg length 1) relative to the stance contact point at the phase start,
  /// and its first and second derivatives with respect to the stance angle.
  template <class T, class P>
  static Vec2<T> hip(const T& theta, const P&) { return leg_direction(theta); }
  template <class T, class P>
  static Vec2<T> hip_d(const T& theta, const P&) { return leg_direction_d(theta); }
  template <class T, class P>
  static Vec2<T> hip_dd(const T& theta, const P&) { return Vec2<T>(-leg_direction(theta)); }

  /// Hip minus the ground-contact point of a leg at `angle` touching the slope.
  template <class T, class P>
  static Vec2<T> hip_from_contact(const T& angle, const P&) { return leg_direction(angle); }

  /// Heel-strike function of stance angle theta and inter-leg angle phi: zero when the
  /// swing foot touches the slope, positive just before. The swing foot height is
  /// cos(theta) - cos(theta - phi) = 2 sin(theta - phi/2) * (-sin(phi/2)); the scuff
  /// factor sin(phi/2) is divided out, leaving 2 theta - phi (sign kept for phi < 0).
  template <class T, class P>
  static T heel_strike(const T& theta, const T& phi, const P&) { return 2.0 * theta - phi; }
};

}  // namespace gaitcycle::walkers
