#pragma once
// `kneed`: McGeer's kneed walker with point feet, in Hsu Chen's notation (Hsu Chen 2007,
// "Passive dynamic walking with knees: a point foot model"). Each leg is a thigh and a
// shank; masses mH at the hip, mt on each thigh at b2 below the hip (a2 above the knee), ms
// on each shank at b1 below the knee (a1 above the foot); a1 + b1 + a2 + b2 = 1 (lengths in
// leg lengths, time in sqrt(l / g)). The stance knee stays locked.
//
// A step has two phases with their own state sizes:
//   `unlocked` (6): q = [theta_st, theta_thigh, theta_shank], the swing knee free, until
//     the knee strike (the shank reaches the thigh: theta_thigh - theta_shank falls to 0),
//     a plastic lock conserving the whole walker's angular momentum about the stance foot
//     and the swing leg's about the hip (the knee's impulse is internal to it);
//   `locked` (4): q = [theta_st, theta_thigh], a compass gait with a straight swing leg,
//     until heel strike (theta_st + theta_thigh falls to 0 with the swing foot ahead), which
//     swaps the legs conserving the whole walker's angular momentum about the landing foot
//     and the trailing leg's about the hip (both knees straight through the impact).
// The section is the state just after heel strike, [theta_st, theta_thigh, theta_st_dot,
// theta_thigh_dot] with theta_thigh = -theta_st; entering the unlocked phase the new swing
// knee unlocks with the shank along the thigh. Angles are absolute, from the slope normal,
// positive leaning back (as theta_st of the other walkers). Dynamics: linkage.hpp.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "biped_common.hpp"
#include "gaitcycle/autodiff_model.hpp"
#include "gaitcycle/hybrid_model.hpp"
#include "linkage.hpp"
#include "planar.hpp"

namespace gaitcycle::walkers {

/// Indices into the kneed walker's parameter vector.
struct KneedParams {
  static constexpr int kMH = 0, kMt = 1, kMs = 2, kA1 = 3, kB1 = 4, kA2 = 5, kB2 = 6, kGamma = 7;
  static constexpr int kCount = 8;
};

template <class T>
using KneedParamVector = Eigen::Matrix<T, KneedParams::kCount, 1>;

// The five masses in both phases, in this order: stance shank, stance thigh, hip, swing
// thigh, swing shank.
enum KneedMass { kStanceShank = 0, kStanceThigh, kHip, kSwingThigh, kSwingShank };
inline constexpr std::array<bool, 5> kAllMasses = {true, true, true, true, true};
inline constexpr std::array<bool, 5> kStanceLegMasses = {true, true, false, false, false};
inline constexpr std::array<bool, 5> kSwingLegMasses = {false, false, false, true, true};

/// The unlocked walker: q = [theta_st, theta_thigh, theta_shank].
template <class T>
Linkage<T, 3, 5> kneed_unlocked_linkage(const KneedParamVector<T>& p) {
  using P = KneedParams;
  const T l2 = p[P::kA2] + p[P::kB2];  // thigh length
  using C = Eigen::Matrix<T, 3, 1>;
  return {{{{p[P::kMs], C(p[P::kA1], T(0.0), T(0.0))},
            {p[P::kMt], C(1.0 - p[P::kB2], T(0.0), T(0.0))},
            {p[P::kMH], C(T(1.0), T(0.0), T(0.0))},
            {p[P::kMt], C(T(1.0), -p[P::kB2], T(0.0))},
            {p[P::kMs], C(T(1.0), -l2, -p[P::kB1])}}}};
}

/// The locked walker: q = [theta_st, theta_thigh], both legs straight.
template <class T>
Linkage<T, 2, 5> kneed_locked_linkage(const KneedParamVector<T>& p) {
  using P = KneedParams;
  using C = Eigen::Matrix<T, 2, 1>;
  return {{{{p[P::kMs], C(p[P::kA1], T(0.0))},
            {p[P::kMt], C(1.0 - p[P::kB2], T(0.0))},
            {p[P::kMH], C(T(1.0), T(0.0))},
            {p[P::kMt], C(T(1.0), -p[P::kB2])},
            {p[P::kMs], C(T(1.0), -(1.0 - p[P::kA1]))}}}};
}

/// The locked walker's rates [theta_st_dot, theta_thigh_dot] at angles q whose angular
/// momenta (the whole walker about the stance foot, the swing leg about the hip) are h.
template <class T>
Eigen::Matrix<T, 2, 1> kneed_locked_rates(const Eigen::Matrix<T, 2, 1>& q,
                                          const Eigen::Matrix<T, 2, 1>& h,
                                          const KneedParamVector<T>& p) {
  const auto chain = kneed_locked_linkage(p);
  const Vec2<T> origin = Vec2<T>::Zero(), hip = leg_direction(q[0]);
  // Momenta are linear in the rates: their matrix, column by column.
  Eigen::Matrix<T, 2, 2> G;
  for (int k = 0; k < 2; ++k) {
    Eigen::Matrix<T, 2, 1> unit = Eigen::Matrix<T, 2, 1>::Zero();
    unit[k] = T(1.0);
    G(0, k) = chain.angular_momentum(q, unit, origin, kAllMasses);
    G(1, k) = chain.angular_momentum(q, unit, hip, kSwingLegMasses);
  }
  return solve_by_cofactors(G, h);
}

/// Phase 0: the swing knee free. State [theta_st, theta_thigh, theta_shank] and rates.
struct KneeUnlocked {
  static constexpr int kDim = 6, kNextDim = 4;
  template <class T>
  using State = Eigen::Matrix<T, kDim, 1>;

  template <class T>
  static State<T> flow(const State<T>& x, const KneedParamVector<T>& p) {
    State<T> dx;
    dx.template head<3>() = x.template tail<3>();
    dx.template tail<3>() = kneed_unlocked_linkage(p).acceleration(
        x.template head<3>(), x.template tail<3>(), p[KneedParams::kGamma]);
    return dx;
  }
  /// The knee's opening: positive while the shank trails the thigh.
  template <class T>
  static T guard(const State<T>& x, const KneedParamVector<T>&) {
    return x[1] - x[2];
  }
  static GuardDirection guard_direction() { return GuardDirection::kDecreasing; }
  /// Every closing of the knee locks it.
  static bool event_admissible(const State<double>&, const KneedParamVector<double>&) { return true; }
  /// Knee strike: shank and thigh lock together (see the file's description).
  template <class T>
  static Eigen::Matrix<T, 4, 1> reset(const State<T>& x, const KneedParamVector<T>& p) {
    const auto chain = kneed_unlocked_linkage(p);
    const Eigen::Matrix<T, 3, 1> q = x.template head<3>(), qd = x.template tail<3>();
    const Eigen::Matrix<T, 2, 1> h(
        chain.angular_momentum(q, qd, Vec2<T>::Zero(), kAllMasses),
        chain.angular_momentum(q, qd, leg_direction(q[0]), kSwingLegMasses));
    const Eigen::Matrix<T, 2, 1> q_locked(x[0], x[1]);
    const Eigen::Matrix<T, 2, 1> rates = kneed_locked_rates(q_locked, h, p);
    return Eigen::Matrix<T, 4, 1>(x[0], x[1], rates[0], rates[1]);
  }
  static FallKind check_fall(const State<double>& x, const KneedParamVector<double>&) {
    return stance_leg_fall(x[0]);
  }
  template <class T>
  static CenterOfMass<T> center_of_mass(const State<T>& x, const KneedParamVector<T>& p) {
    CenterOfMass<T> com;
    kneed_unlocked_linkage(p).center_of_mass(x.template head<3>(), x.template tail<3>(),
                                             com.position, com.velocity);
    return com;
  }
  static void body(const State<double>& x, const KneedParamVector<double>& p, BodyState& out);
  /// The knee strike leaves the stance foot where it is.
  static Eigen::Vector2d frame_shift(const State<double>&, const KneedParamVector<double>&) {
    return Eigen::Vector2d::Zero();
  }
};

/// Phase 1: the swing knee locked. State [theta_st, theta_thigh] and rates.
struct KneeLocked {
  static constexpr int kDim = 4, kNextDim = 4;
  template <class T>
  using State = Eigen::Matrix<T, kDim, 1>;

  template <class T>
  static State<T> flow(const State<T>& x, const KneedParamVector<T>& p) {
    State<T> dx;
    dx.template head<2>() = x.template tail<2>();
    dx.template tail<2>() = kneed_locked_linkage(p).acceleration(
        x.template head<2>(), x.template tail<2>(), p[KneedParams::kGamma]);
    return dx;
  }
  /// theta_st + theta_thigh: the swing foot's height cos(theta_st) - cos(theta_thigh)
  /// without its legs-parallel (scuff) factor, as 2 theta - phi for the compass; positive
  /// while the foot, ahead of the stance leg, is above the slope.
  template <class T>
  static T guard(const State<T>& x, const KneedParamVector<T>&) {
    return x[0] + x[1];
  }
  static GuardDirection guard_direction() { return GuardDirection::kDecreasing; }
  /// A heel strike: the swing foot lands ahead of the hip (hence of the stance foot),
  /// the walker moving forward.
  static bool event_admissible(const State<double>& x, const KneedParamVector<double>&) {
    return x[1] > 0.0 && x[2] < 0.0;
  }
  /// Heel strike: the legs swap (see the file's description).
  template <class T>
  static Eigen::Matrix<T, 4, 1> reset(const State<T>& x, const KneedParamVector<T>& p) {
    const auto chain = kneed_locked_linkage(p);
    const Eigen::Matrix<T, 2, 1> q = x.template head<2>(), qd = x.template tail<2>();
    const Vec2<T> hip = leg_direction(x[0]);
    const Vec2<T> landing = hip - leg_direction(x[1]);
    const Eigen::Matrix<T, 2, 1> h(chain.angular_momentum(q, qd, landing, kAllMasses),
                                   chain.angular_momentum(q, qd, hip, kStanceLegMasses));
    const Eigen::Matrix<T, 2, 1> q_plus(x[1], x[0]);
    const Eigen::Matrix<T, 2, 1> rates = kneed_locked_rates(q_plus, h, p);
    return Eigen::Matrix<T, 4, 1>(x[1], x[0], rates[0], rates[1]);
  }
  static FallKind check_fall(const State<double>& x, const KneedParamVector<double>&) {
    return stance_leg_fall(x[0]);
  }
  template <class T>
  static CenterOfMass<T> center_of_mass(const State<T>& x, const KneedParamVector<T>& p) {
    CenterOfMass<T> com;
    kneed_locked_linkage(p).center_of_mass(x.template head<2>(), x.template tail<2>(),
                                           com.position, com.velocity);
    return com;
  }
  static void body(const State<double>& x, const KneedParamVector<double>& p, BodyState& out);
  /// Heel strike moves the reference point to the landing foot.
  static Eigen::Vector2d frame_shift(const State<double>& x, const KneedParamVector<double>&) {
    return Eigen::Vector2d(std::sin(x[1]) - std::sin(x[0]), 0.0);
  }
};

/// The kneed walker for PhasedAutoDiffModel.
struct KneedWalker {
  static constexpr int kSectionDim = 4;
  static constexpr int kParamDim = KneedParams::kCount;
  using Phases = std::tuple<KneeUnlocked, KneeLocked>;
  template <class T>
  using Section = Eigen::Matrix<T, kSectionDim, 1>;

  static ModelInfo info();

  /// The new swing knee unlocks with the shank along the thigh, at the thigh's rate.
  template <class T>
  static Eigen::Matrix<T, 6, 1> enter(const Section<T>& x, const KneedParamVector<T>&) {
    Eigen::Matrix<T, 6, 1> z;
    z << x[0], x[1], x[1], x[2], x[3], x[3];
    return z;
  }
  /// After a heel strike the legs are symmetric: theta_thigh = -theta_st, theta_st > 0.
  static bool complete_section_state(Section<double>& x, const KneedParamVector<double>&) {
    x[1] = -x[0];
    return x[0] > 0.0;
  }
  /// The legs' segments must add up to the leg length, and the swing thigh must have
  /// inertia about the hip (else the unlocked dynamics are singular).
  static std::string parameter_conflict(const KneedParamVector<double>& p);

  static constexpr int kSearchDimension = 3;
  /// The biped search region (biped_common.hpp) with the swing leg's centre of mass for the
  /// pendulum length, mapped to [theta_st, theta_thigh, theta_st_dot, theta_thigh_dot].
  static bool search_point(const double* u, const KneedParamVector<double>& p, Section<double>& x);
};

}  // namespace gaitcycle::walkers
