#pragma once
// Planar vector helpers for the walkers, templated on the scalar (double or AutoDiff).
// Slope frame: x along the slope in the walking (downhill) direction, y normal to it.

#include <Eigen/Core>
#include <cmath>

namespace gaitcycle::walkers {

template <class T>
using Vec2 = Eigen::Matrix<T, 2, 1>;

/// Unit vector from foot to hip of a leg at angle `angle` from the slope normal (positive:
/// leaning back, hip behind the foot).
template <class T>
Vec2<T> leg_direction(const T& angle) {
  using std::cos;
  using std::sin;
  return Vec2<T>(-sin(angle), cos(angle));
}

/// d/d(angle) of leg_direction; its second derivative is -leg_direction.
template <class T>
Vec2<T> leg_direction_d(const T& angle) {
  using std::cos;
  using std::sin;
  return Vec2<T>(-cos(angle), -sin(angle));
}

/// z-component of the planar cross product a x b.
template <class T>
T cross(const Vec2<T>& a, const Vec2<T>& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Gravity acceleration (g = 1) in the slope frame for slope angle gamma.
template <class T>
Vec2<T> gravity(const T& gamma) {
  using std::cos;
  using std::sin;
  return Vec2<T>(sin(gamma), -cos(gamma));
}

}  // namespace gaitcycle::walkers
