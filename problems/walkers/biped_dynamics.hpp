#pragma once
// Swing dynamics and heel-strike impact of a two-legged walker with three point masses
// (hip mass m_H, a leg mass m on each leg at distance b = 1 - a from the hip), derived
// from first principles rather than copied from the paper's Appendix A (which has typos).
//
// Generalised coordinates q = [theta, phi]: theta is the stance leg's angle from the slope
// normal, phi the angle from the swing leg to the stance leg, so the swing leg's angle is
// psi = theta - phi. Masses are divided by m_H (beta = m / m_H), lengths by the leg length,
// time by sqrt(l/g).
//
// Swing phase (d'Alembert: the generalised forces of the inertial and gravity forces
// vanish; constraint forces do no virtual work). With mass i at p_i(q), p_i'' = J_i q'' +
// sigma_i and gravity g_vec:
//   theta row:  sum_i m_i J_i,theta . (J_i q'' + sigma_i - g_vec) = 0
//   phi row:    J_sw,phi . (J_sw q'' + sigma_sw - g_vec) = 0       (divided by beta m_H)
// The phi row involves the swing leg only, so dividing it by beta keeps the system regular
// as beta -> 0 (Garcia's simplest walker) instead of degenerating to 0 = 0.
//
// Impact (plastic, no slip, the contact being left gives no impulse), in the same scaling:
//   angular momentum of the whole walker about the new contact point is conserved;
//   angular momentum of the leg free of the ground afterwards about the hip is conserved
//   (divided by beta). At heel strike the legs swap: theta+ = psi-, psi+ = theta-, i.e.
//   theta+ = theta- - phi-, phi+ = -phi-.
//
// A foot component supplies the stance contact geometry (point_foot.hpp, arc_foot.hpp,
// flat_foot.hpp): the hip's position as a function of theta and where a leg touches.

#include <Eigen/Core>

#include "planar.hpp"

namespace gaitcycle::walkers {

/// Leg-mass placement and slope, the parameters every foot shares (indices into p).
struct BipedParams {
  static constexpr int kGamma = 0;  ///< slope [rad]
  static constexpr int kBeta = 1;   ///< m / m_H
  static constexpr int kA = 2;      ///< foot (contact end of the leg) to leg mass, over l
  static constexpr int kCount = 3;
};

template <class T>
struct MassKinematics {
  // Jacobian columns (d p / d theta, d p / d phi) and velocity-product accelerations.
  Vec2<T> J_hip, sigma_hip;
  Vec2<T> J_st, sigma_st;
  Vec2<T> J_sw_theta, J_sw_phi, sigma_sw;
};

template <class Foot, class T, class P>
MassKinematics<T> mass_kinematics(const T& theta, const T& phi, const T& theta_d,
                                  const T& phi_d, const P& p) {
  const T b = 1.0 - p[BipedParams::kA];
  const T psi = theta - phi;
  const T psi_d = theta_d - phi_d;
  MassKinematics<T> k;
  const Vec2<T> Hd = Foot::hip_d(theta, p);
  k.J_hip = Hd;
  k.sigma_hip = Foot::hip_dd(theta, p) * (theta_d * theta_d);
  // Stance leg mass: p = H - b e(theta);  e'' = -e.
  k.J_st = Hd - b * leg_direction_d(theta);
  k.sigma_st = k.sigma_hip + b * leg_direction(theta) * (theta_d * theta_d);
  // Swing leg mass: p = H - b e(psi), psi = theta - phi.
  const Vec2<T> e_psi_d = leg_direction_d(psi);
  k.J_sw_theta = Hd - b * e_psi_d;
  k.J_sw_phi = b * e_psi_d;
  k.sigma_sw = k.sigma_hip + b * leg_direction(psi) * (psi_d * psi_d);
  return k;
}

/// State derivative [theta', phi', theta'', phi''] of the swing phase.
template <class Foot, class T, class P>
Eigen::Matrix<T, 4, 1> biped_flow(const Eigen::Matrix<T, 4, 1>& x, const P& p) {
  const T beta = p[BipedParams::kBeta];
  const Vec2<T> g = gravity(T(p[BipedParams::kGamma]));
  const auto k = mass_kinematics<Foot>(x[0], x[1], x[2], x[3], p);
  const T a11 = k.J_hip.dot(k.J_hip) +
                beta * (k.J_st.dot(k.J_st) + k.J_sw_theta.dot(k.J_sw_theta));
  const T a12 = beta * k.J_sw_theta.dot(k.J_sw_phi);
  const T a21 = k.J_sw_phi.dot(k.J_sw_theta);
  const T a22 = k.J_sw_phi.dot(k.J_sw_phi);
  const Vec2<T> rest_sw = k.sigma_sw - g;
  const T r1 = k.J_hip.dot(k.sigma_hip - g) +
               beta * (k.J_st.dot(k.sigma_st - g) + k.J_sw_theta.dot(rest_sw));
  const T r2 = k.J_sw_phi.dot(rest_sw);
  // [a11 a12; a21 a22] q'' = -[r1; r2]  (Cramer: 2x2, exact under AutoDiff).
  const T det = a11 * a22 - a12 * a21;
  Eigen::Matrix<T, 4, 1> dx;
  dx << x[2], x[3], (-r1 * a22 + r2 * a12) / det, (-r2 * a11 + r1 * a21) / det;
  return dx;
}

/// Post-impact state of a plastic, non-slipping impact at a new ground contact.
///
/// Before the impact the stance leg rolls or pivots as PreFoot says; after it, the leg in
/// contact follows PostFoot. With kSwapLegs (heel strike of the swing foot) the legs swap:
/// theta+ = psi-, phi+ = -phi-, and the landing point is the swing foot's PostFoot contact.
/// Without (support transfer on the stance foot, e.g. heel to toe) the angles stay and the
/// new contact is the stance foot's PostFoot contact. Conserved (impulse at the new contact
/// only; the contact being left gives none): the angular momentum of the whole walker about
/// the new contact, and that of the leg not in contact afterwards about the hip (per unit
/// leg mass, so that beta may be 0).
template <class PreFoot, class PostFoot, bool kSwapLegs, class T, class P>
Eigen::Matrix<T, 4, 1> biped_impact(const Eigen::Matrix<T, 4, 1>& x, const P& p) {
  const T beta = p[BipedParams::kBeta];
  const T b = 1.0 - p[BipedParams::kA];
  const T theta = x[0], phi = x[1], theta_d = x[2], phi_d = x[3];
  const T psi = theta - phi;

  // Before: positions relative to the hip, absolute velocities.
  const auto pre = mass_kinematics<PreFoot>(theta, phi, theta_d, phi_d, p);
  const Vec2<T> v_hip = pre.J_hip * theta_d;
  const Vec2<T> v_st = pre.J_st * theta_d;
  const Vec2<T> v_sw = pre.J_sw_theta * theta_d + pre.J_sw_phi * phi_d;
  const Vec2<T> r_st = -b * leg_direction(theta);
  const Vec2<T> r_sw = -b * leg_direction(psi);
  const Vec2<T> contact = -PostFoot::hip_from_contact(kSwapLegs ? psi : theta, p);
  const T L_contact = cross(Vec2<T>(-contact), v_hip) +
                      beta * (cross(Vec2<T>(r_st - contact), v_st) +
                              cross(Vec2<T>(r_sw - contact), v_sw));
  // The leg free of the ground afterwards: the trailing leg, or the swing leg.
  const T L_free = kSwapLegs ? cross(r_st, v_st) : cross(r_sw, v_sw);

  // After: the same momenta are linear in the new rates.
  const T theta_p = kSwapLegs ? psi : theta;
  const T phi_p = kSwapLegs ? T(-phi) : phi;
  const T psi_p = theta_p - phi_p;
  const Vec2<T> contact_p = -PostFoot::hip_from_contact(theta_p, p);
  const T zero(0.0);
  const auto post = mass_kinematics<PostFoot>(theta_p, phi_p, zero, zero, p);
  const Vec2<T> r_st_p = -b * leg_direction(theta_p);
  const Vec2<T> r_sw_p = -b * leg_direction(psi_p);
  // Coefficients of theta_d+ and phi_d+ in each momentum.
  const T c11 = cross(Vec2<T>(-contact_p), post.J_hip) +
                beta * (cross(Vec2<T>(r_st_p - contact_p), post.J_st) +
                        cross(Vec2<T>(r_sw_p - contact_p), post.J_sw_theta));
  const T c12 = beta * cross(Vec2<T>(r_sw_p - contact_p), post.J_sw_phi);
  const T c21 = cross(r_sw_p, post.J_sw_theta);
  const T c22 = cross(r_sw_p, post.J_sw_phi);
  const T det = c11 * c22 - c12 * c21;
  Eigen::Matrix<T, 4, 1> xp;
  xp << theta_p, phi_p, (L_contact * c22 - c12 * L_free) / det,
      (c11 * L_free - c21 * L_contact) / det;
  return xp;
}

}  // namespace gaitcycle::walkers
