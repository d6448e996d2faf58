#pragma once
// Contact geometry of a round foot: an arc of radius r (fraction of the leg length)
// centred on the leg at 1 - r from the hip, rolling without slipping on the slope. The leg
// length is hip to the bottom of the foot. r = 0 is the point foot.

#include "biped_dynamics.hpp"
#include "planar.hpp"

namespace gaitcycle::walkers {

struct ArcFoot {
  static constexpr int kR = BipedParams::kCount;  ///< index of r in the parameter vector

  // Rolling: the arc's centre stays at height r and moves -r dtheta along the slope, so
  // (taking it above the origin at theta = 0) C = (-r theta, r), H = C + (1 - r) e(theta).
  template <class T, class P>
  static Vec2<T> hip(const T& theta, const P& p) {
    const T r = p[kR];
    return Vec2<T>(-r * theta, r) + (1.0 - r) * leg_direction(theta);
  }
  template <class T, class P>
  static Vec2<T> hip_d(const T& theta, const P& p) {
    const T r = p[kR];
    return Vec2<T>(-r, T(0.0)) + (1.0 - r) * leg_direction_d(theta);
  }
  template <class T, class P>
  static Vec2<T> hip_dd(const T& theta, const P& p) {
    return Vec2<T>(-(1.0 - p[kR]) * leg_direction(theta));
  }
  /// The lowest point of the arc lies below its centre: hip - contact = (1 - r) e + (0, r).
  template <class T, class P>
  static Vec2<T> hip_from_contact(const T& angle, const P& p) {
    const T r = p[kR];
    return Vec2<T>((1.0 - r) * leg_direction(angle) + Vec2<T>(T(0.0), r));
  }
  /// The swing arc's centre is at height r + (1 - r)(cos theta - cos psi): it touches the
  /// slope when cos theta = cos psi, i.e. (past the scuff) phi = 2 theta, as for point feet.
  template <class T, class P>
  static T heel_strike(const T& theta, const T& phi, const P&) { return 2.0 * theta - phi; }
};

}  // namespace gaitcycle::walkers
