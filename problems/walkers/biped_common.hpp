#pragma once
// Pieces every two-legged walker shares: state names, slope and leg-mass parameters,
// solver bounds, the fall test.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "gaitcycle/hybrid_model.hpp"

namespace gaitcycle::walkers {

/// Fall test: the stance leg past horizontal.
inline FallKind stance_leg_fall(double theta) {
  constexpr double kHorizontal = M_PI / 2;
  if (theta <= -kHorizontal) return FallKind::kForward;
  if (theta >= kHorizontal) return FallKind::kBackward;
  return FallKind::kNone;
}

/// State names, in the section's order.
inline std::vector<std::string> biped_state_names() {
  return {"theta_st", "phi", "theta_st_dot", "phi_dot"};
}

/// Stance leg above the slope; the swing leg anywhere short of folding over (solver bounds).
inline void set_biped_state_bounds(ModelInfo& info) {
  const double inf = std::numeric_limits<double>::infinity();
  info.state_lower = {-M_PI / 2, -M_PI, -inf, -inf};
  info.state_upper = {M_PI / 2, M_PI, inf, inf};
  // Post-impact states of walking gaits: the stance leg leaning back and rotating forward,
  // phi = 2 theta on the section, the swing leg's rate of either sign.
  info.search_lower = {0.02, 0.04, -1.0, -0.6};
  info.search_upper = {0.5, 1.0, -0.02, 0.6};
  // The paper's Appendix B starting state for its IVP warm start.
  info.ivp_start = {0.01, 0.02, -0.01, 0.0};
  // On the section (just after heel strike) phi follows from theta_st.
  info.section_dependent = {1};
}

/// Where a biped's period-one gaits lie on its section at slope gamma, for the global
/// search, from the scalings of passive walking (README, "The search region"):
/// - the step angle: theta* = C gamma^(1/3) on every single-swing branch (the energy the
///   slope supplies per step, ~ theta gamma, balances the impact loss, ~ theta^2 v^2, with
///   v ~ theta set by the step time), C from 0.05 (tiny short gaits of heavy-footed legs)
///   to 1 (Garcia's long gait, 0.97): theta in [0.02, 2.5] gamma^(1/3), log scale, below
///   1.45 (the stance leg falls at pi/2);
/// - the stance rate: theta_dot* = -r theta*, r = omega coth(omega T / 2) for an inverted
///   pendulum crossing from theta to -theta in the step time T; T shrinks with the swing
///   leg's pendulum frequency w = 1 / sqrt(b) (leg mass at b below the hip), so
///   r in [0.25, 4 + 2 w], log scale;
/// - the swing rate after the impact: phi_dot* = q theta*, q in [-(3 + 5 w), 2 + 2 w].
/// Margins of 2-3 on every bound seen over a random sweep of all four walkers (tests). For
/// gamma <= 0 (level or uphill) the slope supplies no energy: no gait, no region.
struct BipedSearchRegion {
  double theta_lo, theta_hi, rate_lo, rate_hi, swing_lo, swing_hi;
};

inline bool biped_search_region(double gamma, double b, BipedSearchRegion& r) {
  if (!(gamma > 0.0)) return false;
  const double scale = std::cbrt(gamma);
  const double w = 1.0 / std::sqrt(std::max(b, 0.01));
  r.theta_lo = 0.02 * scale;
  r.theta_hi = std::min(1.45, 2.5 * scale);
  r.rate_lo = 0.25;
  r.rate_hi = 4.0 + 2.0 * w;
  r.swing_lo = -(3.0 + 5.0 * w);
  r.swing_hi = 2.0 + 2.0 * w;
  return true;
}

/// The point u in [0, 1]^3 of a BipedSearchRegion: [theta_st, theta_st_dot, phi_dot].
inline Eigen::Vector3d biped_search_coordinates(const double* u, const BipedSearchRegion& r) {
  const double theta = r.theta_lo * std::pow(r.theta_hi / r.theta_lo, u[0]);
  return {theta, -theta * r.rate_lo * std::pow(r.rate_hi / r.rate_lo, u[1]),
          theta * (r.swing_lo + (r.swing_hi - r.swing_lo) * u[2])};
}

/// The search map of a biped Walker (u in [0, 1]^3, see BipedSearchRegion): theta_st,
/// theta_st_dot and phi_dot from u, phi from the section (Walker::complete_section_state).
template <class Walker, class P>
bool biped_search_point(const double* u, const P& p, double b, Eigen::Matrix<double, 4, 1>& x) {
  BipedSearchRegion r;
  if (!biped_search_region(p[0], b, r)) return false;
  const Eigen::Vector3d c = biped_search_coordinates(u, r);
  x << c[0], 2.0 * c[0], c[1], c[2];
  return Walker::complete_section_state(x, p);
}

/// The state moved onto the heel-strike section (phi = 2 theta), angles and rates kept:
/// where the paper's Appendix B jump evaluates the impact at every warm-start event.
template <class State>
State on_heel_strike_section(State x) {
  x[1] = 2.0 * x[0];
  return x;
}

/// Swing-foot height of a leg pair whose feet are arcs of radius r about points 1 - r from
/// the hip (r = 0: point feet), scuffs included: the paper's eq. (10) event.
template <class T>
T swing_foot_height(const T& theta, const T& phi, const T& r) {
  using std::cos;
  return (1.0 - r) * (cos(theta) - cos(theta - phi));
}

/// Accepted slope range of the walkers (uphill allowed: no gait exists there).
inline ParameterSpec slope_parameter(double default_value) {
  return {"gamma", "slope angle [rad], positive downhill", default_value, -M_PI / 4, M_PI / 4,
          true, true};
}

/// gamma, beta, a: the parameters of every walker with leg masses (BipedParams order).
inline std::vector<ParameterSpec> biped_parameters(double gamma, double beta, double a) {
  return {
      slope_parameter(gamma),
      {"beta", "leg mass / hip mass (0: Garcia's simplest walker)", beta, 0.0,
       std::numeric_limits<double>::infinity(), true, false},
      // As a -> 1 the leg mass sits at the hip and the swing leg's pendulum frequency
      // 1/sqrt(1 - a) diverges: the integration stiffens with it. Measured (compass, default
      // beta and slope): a solve from the shipped guess 2.3 s and a search 5 s at a = 0.99,
      // but a solve 166 s at 0.999.
      {"a",
       "foot (bottom of the leg) to leg mass / leg length (b = 1 - a); at most 0.99, where "
       "the swing leg's frequency 1/sqrt(1 - a) is 10 and the integration stiffens without "
       "bound beyond (a solve at 0.999 took minutes)",
       a, 0.0, 0.99, true, true},
  };
}

/// A foot-size parameter: a fraction of the leg length in [0, 1).
inline ParameterSpec foot_parameter(const char* name, const char* what, double default_value) {
  return {name, what, default_value, 0.0, 1.0, true, false};
}

}  // namespace gaitcycle::walkers
