#pragma once
// Planar chains of rigid links carrying point masses, for walkers whose links are
// described by absolute angles q_j from the slope normal (positive: leaning back), derived
// from their Lagrangian rather than written out per model.
//
// Mass i sits at r_i(q) = sum_j c_ij e(q_j) from the phase's origin (the stance contact),
// e(q) = (-sin q, cos q) the unit vector from a leg's foot towards its hip (planar.hpp), so
// that v_i = sum_j c_ij e'(q_j) q_j'. With A_jk = sum_i m_i c_ij c_ik and B_j = sum_i m_i
// c_ij, gravity g = 1 down the slope at angle gamma:
//   T = 1/2 q'^T M(q) q',  M_jk = A_jk cos(q_j - q_k),
//   V = sum_j B_j cos(q_j - gamma),
// and Lagrange's equations d/dt dL/dq_j' = dL/dq_j reduce to
//   sum_k M_jk q_k'' = -sum_k A_jk sin(q_j - q_k) q_k'^2 + B_j sin(q_j - gamma).
// The impact maps conserve angular momenta of sets of masses about points:
//   H = sum_i m_i (r_i - r_A) x v_i, linear in q'.

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "planar.hpp"

namespace gaitcycle::walkers {

/// M^-1 rhs for Q = 2 or 3 by cofactors, written out: Eigen's inverse() rounds differently
/// for double (vectorised) and for AutoDiff scalars, and a model's values must not depend
/// on whether its Jacobians are asked for.
template <class T, int Q>
Eigen::Matrix<T, Q, 1> solve_by_cofactors(const Eigen::Matrix<T, Q, Q>& M,
                                          const Eigen::Matrix<T, Q, 1>& rhs) {
  static_assert(Q == 2 || Q == 3, "chains of two or three links");
  Eigen::Matrix<T, Q, Q> adjugate;
  if constexpr (Q == 2) {
    adjugate << M(1, 1), -M(0, 1), -M(1, 0), M(0, 0);
  } else {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        // Cofactor of M(j, i): the transposed position, so adjugate = cofactor^T.
        const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
        adjugate(i, j) = M(r0, c0) * M(r1, c1) - M(r0, c1) * M(r1, c0);
      }
  }
  T det = T(0.0);
  for (int k = 0; k < Q; ++k) det += M(0, k) * adjugate(k, 0);
  Eigen::Matrix<T, Q, 1> out;
  for (int i = 0; i < Q; ++i) {
    out[i] = T(0.0);
    for (int k = 0; k < Q; ++k) out[i] += adjugate(i, k) * rhs[k];
    out[i] /= det;
  }
  return out;
}

/// A point mass on a chain of Q links: its mass and its coefficients c_j (r = sum c_j e(q_j)).
template <class T, int Q>
struct ChainMass {
  T mass;
  Eigen::Matrix<T, Q, 1> c;
};

/// Point masses on Q links with absolute angles q (see the file's description).
template <class T, int Q, int Count>
struct Linkage {
  using Coordinates = Eigen::Matrix<T, Q, 1>;
  std::array<ChainMass<T, Q>, Count> masses;

  /// Position of a point with coefficients c.
  static Vec2<T> point(const Coordinates& c, const Coordinates& q) {
    Vec2<T> r = Vec2<T>::Zero();
    for (int j = 0; j < Q; ++j) r += c[j] * leg_direction(q[j]);
    return r;
  }
  /// Velocity of that point.
  static Vec2<T> point_velocity(const Coordinates& c, const Coordinates& q, const Coordinates& qd) {
    Vec2<T> v = Vec2<T>::Zero();
    for (int j = 0; j < Q; ++j) v += (c[j] * qd[j]) * leg_direction_d(q[j]);
    return v;
  }

  /// q'' from Lagrange's equations on a slope gamma.
  Coordinates acceleration(const Coordinates& q, const Coordinates& qd, const T& gamma) const {
    using std::cos;
    using std::sin;
    Eigen::Matrix<T, Q, Q> mass_matrix;
    Coordinates rhs;
    for (int j = 0; j < Q; ++j) {
      T b = T(0.0);
      for (const auto& m : masses) b += m.mass * m.c[j];
      rhs[j] = b * sin(q[j] - gamma);
      for (int k = 0; k < Q; ++k) {
        T a = T(0.0);
        for (const auto& m : masses) a += m.mass * m.c[j] * m.c[k];
        mass_matrix(j, k) = a * cos(q[j] - q[k]);
        rhs[j] -= a * sin(q[j] - q[k]) * qd[k] * qd[k];
      }
    }
    return solve_by_cofactors(mass_matrix, rhs);
  }

  /// Total mass.
  T total_mass() const {
    T total = T(0.0);
    for (const auto& m : masses) total += m.mass;
    return total;
  }
  /// Centre of mass and its velocity.
  void center_of_mass(const Coordinates& q, const Coordinates& qd, Vec2<T>& position,
                      Vec2<T>& velocity) const {
    position.setZero();
    velocity.setZero();
    for (const auto& m : masses) {
      position += m.mass * point(m.c, q);
      velocity += m.mass * point_velocity(m.c, q, qd);
    }
    const T total = total_mass();
    position /= total;
    velocity /= total;
  }

  /// Angular momentum about the point `about` of the masses whose flag in `which` is set.
  T angular_momentum(const Coordinates& q, const Coordinates& qd, const Vec2<T>& about,
                     const std::array<bool, Count>& which) const {
    T h = T(0.0);
    for (int i = 0; i < Count; ++i)
      if (which[i])
        h += masses[i].mass * cross<T>(point(masses[i].c, q) - about, point_velocity(masses[i].c, q, qd));
    return h;
  }
};

}  // namespace gaitcycle::walkers
