#pragma once
// Contact geometry of a flat foot: a rigid sole through the ankle, perpendicular to the
// leg (leg length is hip to ankle), heel at c behind and toe at d ahead of the ankle
// (fractions of the leg length). The stance foot pivots first on its heel, then, once it
// lies flat, on its toe. Along the sole, forward is s(angle) = (cos, sin) (e rotated by
// -90 degrees; s' = e, e' = -s), so the heel is at ankle - c s and the toe at ankle + d s.

#include "biped_dynamics.hpp"
#include "planar.hpp"

namespace gaitcycle::walkers {

struct FlatFootParams {
  static constexpr int kC = BipedParams::kCount;      ///< heel behind the ankle
  static constexpr int kD = BipedParams::kCount + 1;  ///< toe ahead of the ankle
};

template <class T>
Vec2<T> sole_direction(const T& angle) {
  using std::cos;
  using std::sin;
  return Vec2<T>(cos(angle), sin(angle));
}

/// The stance leg pivoting on a point of its sole at `offset` along it from the ankle
/// (offset -c: the heel; +d: the toe); hip - pivot = e(theta) - offset s(theta), a rigid
/// rotation about the pivot.
template <class Offset>
struct SolePivot {
  template <class T, class P>
  static Vec2<T> hip(const T& theta, const P& p) {
    return Vec2<T>(leg_direction(theta) - Offset::value(p) * sole_direction(theta));
  }
  template <class T, class P>
  static Vec2<T> hip_d(const T& theta, const P& p) {
    // d s / d angle = e, so d/dtheta (e - o s) = e' - o e.
    return Vec2<T>(leg_direction_d(theta) - Offset::value(p) * leg_direction(theta));
  }
  template <class T, class P>
  static Vec2<T> hip_dd(const T& theta, const P& p) {
    return Vec2<T>(-hip(theta, p));
  }
  template <class T, class P>
  static Vec2<T> hip_from_contact(const T& angle, const P& p) {
    return hip(angle, p);
  }
};

struct HeelOffset {
  template <class P>
  static auto value(const P& p) { return -p[FlatFootParams::kC]; }
};
struct ToeOffset {
  template <class P>
  static auto value(const P& p) { return p[FlatFootParams::kD]; }
};

using HeelPivot = SolePivot<HeelOffset>;
using ToePivot = SolePivot<ToeOffset>;

/// Height above the slope of the swing foot's heel while the stance foot pivots on its
/// toe: cos(theta) - d sin(theta) - cos(psi) - c sin(psi), psi = theta - phi.
template <class T, class P>
T swing_heel_height(const T& theta, const T& phi, const P& p) {
  using std::cos;
  using std::sin;
  const T psi = theta - phi;
  return cos(theta) - p[FlatFootParams::kD] * sin(theta) - cos(psi) -
         p[FlatFootParams::kC] * sin(psi);
}

}  // namespace gaitcycle::walkers
