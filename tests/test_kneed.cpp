// The kneed walker (phases of their own size: 6 coordinates with the knee free, 4 once it
// is locked) against invariants computed here from its geometry alone, written out by
// hand (not with the model's linkage code): energy in each phase, the angular momenta
// each impact must conserve, the compass walker as the limit of a massless thigh, and its
// gait from two solvers with three physical multipliers plus the structural zero.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "gaitcycle/continuation.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/shooting.hpp"
#include "gaitcycle/simulation.hpp"
#include "gaitcycle/stability.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

// Parameter order: mH, mt, ms, a1, b1, a2, b2, gamma.
Eigen::VectorXd hsu_chen() { return vec({0.5, 0.5, 0.05, 0.375, 0.125, 0.175, 0.325, 0.0504}); }

// The stable gait of problems/kneed_hsu_chen.json (to 1e-4), a start for the solvers.
Eigen::VectorXd gait_guess() { return vec({0.2386, -0.2386, -0.3543, -0.0182}); }

IntegratorOptions tight() {
  IntegratorOptions o;
  o.abs_tol = o.rel_tol = 1e-12;
  return o;
}

// Positions and velocities of the five masses (stance shank, stance thigh, hip, swing
// thigh, swing shank) and of the swing foot, from the stance foot, slope frame (x down the
// slope, y its normal), for stance angle t, thigh angle a, shank angle s and their rates.
struct Masses {
  Eigen::Vector2d r[5], v[5], foot, foot_v;
  double m[5];
};

Masses masses(const Eigen::VectorXd& p, double t, double a, double s, double td, double ad, double sd) {
  const double mH = p[0], mt = p[1], ms = p[2], a1 = p[3], b1 = p[4], a2 = p[5], b2 = p[6];
  const Eigen::Vector2d up(-std::sin(t), std::cos(t)), up_d = td * Eigen::Vector2d(-std::cos(t), -std::sin(t));
  const Eigen::Vector2d thigh(std::sin(a), -std::cos(a)), thigh_d = ad * Eigen::Vector2d(std::cos(a), std::sin(a));
  const Eigen::Vector2d shank(std::sin(s), -std::cos(s)), shank_d = sd * Eigen::Vector2d(std::cos(s), std::sin(s));
  const double l2 = a2 + b2, l1 = a1 + b1;
  Masses k;
  k.m[0] = ms, k.r[0] = a1 * up, k.v[0] = a1 * up_d;
  k.m[1] = mt, k.r[1] = (a1 + b1 + a2) * up, k.v[1] = (a1 + b1 + a2) * up_d;
  k.m[2] = mH, k.r[2] = up, k.v[2] = up_d;
  k.m[3] = mt, k.r[3] = up + b2 * thigh, k.v[3] = up_d + b2 * thigh_d;
  k.m[4] = ms, k.r[4] = up + l2 * thigh + b1 * shank, k.v[4] = up_d + l2 * thigh_d + b1 * shank_d;
  k.foot = up + l2 * thigh + l1 * shank, k.foot_v = up_d + l2 * thigh_d + l1 * shank_d;
  return k;
}

// The masses in a phase's state: 6 unlocked, 4 locked (shank along the thigh).
Masses masses_of(const Eigen::VectorXd& p, const double* x, int dim) {
  return dim == 6 ? masses(p, x[0], x[1], x[2], x[3], x[4], x[5])
                  : masses(p, x[0], x[1], x[1], x[2], x[3], x[3]);
}

double energy(const Eigen::VectorXd& p, const Masses& k) {
  const Eigen::Vector2d g(std::sin(p[7]), -std::cos(p[7]));  // gravity, g = 1
  double e = 0.0;
  for (int i = 0; i < 5; ++i) e += k.m[i] * (0.5 * k.v[i].squaredNorm() - g.dot(k.r[i]));
  return e;
}

double kinetic_energy(const Masses& k) {
  double e = 0.0;
  for (int i = 0; i < 5; ++i) e += 0.5 * k.m[i] * k.v[i].squaredNorm();
  return e;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Angular momentum about `about` of masses first..last.
double momentum(const Masses& k, const Eigen::Vector2d& about, int first, int last) {
  double h = 0.0;
  for (int i = first; i <= last; ++i) h += k.m[i] * cross(k.r[i] - about, k.v[i]);
  return h;
}

TEST(Kneed, InfoHasPhasesOfTheirOwnSize) {
  const auto model = builtin("kneed");
  const ModelInfo& info = model->info();
  EXPECT_EQ(info.state_dim(), 4);
  ASSERT_EQ(info.phase_count(), 2);
  EXPECT_EQ(info.phase_names[0], "unlocked");
  EXPECT_EQ(info.phase_names[1], "locked");
  EXPECT_EQ(info.phase_dim(0), 6);
  EXPECT_EQ(info.phase_dim(1), 4);
  EXPECT_EQ(info.phase_names_of_state(0)[2], "theta_shank");
}

TEST(Kneed, EnergyIsConservedInEachPhase) {
  // Energy is conserved by the swing dynamics of either phase (no impact inside one);
  // sampled on the integrator's dense output at tolerance 1e-12, it stays within 1e-9
  // (the integration's accumulated error over ~2 time units), while a wrong mass-matrix
  // or Coriolis term changes it at O(1e-2) over a phase.
  const auto model = builtin("kneed");
  const Eigen::VectorXd p = hsu_chen();
  std::vector<std::vector<double>> energies(2);
  IntegratorOptions options = tight();
  options.output_dt = 0.01;
  const TrajectoryRecorder recorder = [&](const TrajectorySample& s) {
    energies[s.phase].push_back(energy(p, masses_of(p, s.x, s.dim)));
  };
  const StepResult step = simulate_step(*model, gait_guess(), p, options, Sensitivity::kNone, &recorder);
  ASSERT_TRUE(step.completed()) << step.message;
  for (int phase = 0; phase < 2; ++phase) {
    ASSERT_GT(energies[phase].size(), 20u) << "phase " << phase;
    const auto [lo, hi] = std::minmax_element(energies[phase].begin(), energies[phase].end());
    EXPECT_LT(*hi - *lo, 1e-9) << "phase " << phase;
  }
  // ... and each impact dissipates kinetic energy (plastic: it can only be lost; the
  // positions do not change in an impact, so neither does the potential energy).
  ASSERT_EQ(step.events.size(), 2u);
  for (const Event& e : step.events) {
    const double before = kinetic_energy(masses_of(p, e.x_minus.data(), e.x_minus.size()));
    const double after = kinetic_energy(masses_of(p, e.x_plus.data(), e.x_plus.size()));
    EXPECT_LT(after, before) << "phase " << e.phase;
  }
}

TEST(Kneed, KneeStrikeConservesTheMomentaItMust) {
  // The knee's impulse is internal to the swing leg and the hip's passes through the hip:
  // the whole walker's angular momentum about the stance foot and the swing leg's about
  // the hip are conserved; after it the shank moves with the thigh. Exact up to rounding.
  const auto model = builtin("kneed");
  const Eigen::VectorXd p = hsu_chen();
  const StepResult step = simulate_step(*model, gait_guess(), p, tight());
  ASSERT_TRUE(step.completed()) << step.message;
  const Event& knee = step.events[0];
  ASSERT_EQ(knee.x_minus.size(), 6);
  ASSERT_EQ(knee.x_plus.size(), 4);
  EXPECT_NEAR(knee.x_minus[1], knee.x_minus[2], 1e-9);  // the shank reached the thigh
  const Masses before = masses_of(p, knee.x_minus.data(), 6);
  const Masses after = masses_of(p, knee.x_plus.data(), 4);
  const Eigen::Vector2d foot = Eigen::Vector2d::Zero(), hip = before.r[2];
  EXPECT_NEAR(momentum(after, foot, 0, 4), momentum(before, foot, 0, 4), 1e-13);
  EXPECT_NEAR(momentum(after, hip, 3, 4), momentum(before, hip, 3, 4), 1e-13);
  EXPECT_EQ(knee.x_plus[0], knee.x_minus[0]);  // angles unchanged
  EXPECT_EQ(knee.x_plus[1], knee.x_minus[1]);
  // The swing knee was flexing before (the shank faster than the thigh): a real lock.
  EXPECT_GT(knee.x_minus[5], knee.x_minus[4]);
}

TEST(Kneed, HeelStrikeConservesTheMomentaItMust) {
  // At heel strike the landing foot takes the impulse and the trailing foot leaves the
  // ground: the whole walker's angular momentum about the landing foot and the trailing
  // leg's about the hip are conserved, the legs swap roles, both knees straight.
  const auto model = builtin("kneed");
  const Eigen::VectorXd p = hsu_chen();
  const StepResult step = simulate_step(*model, gait_guess(), p, tight());
  ASSERT_TRUE(step.completed()) << step.message;
  const Event& heel = step.events[1];
  const Masses before = masses_of(p, heel.x_minus.data(), 4);
  EXPECT_NEAR(before.foot.y(), 0.0, 1e-12);  // the swing foot is on the slope
  EXPECT_GT(before.foot.x(), before.r[2].x());  // ahead of the hip
  // After: the new stance foot is the landing foot; positions relative to it.
  Masses after = masses_of(p, heel.x_plus.data(), 4);
  const Eigen::Vector2d shift = before.foot;
  const Eigen::Vector2d hip = before.r[2];
  EXPECT_TRUE(matrices_near(after.r[2] + shift, hip, 1e-15));  // the hip did not move
  // The trailing leg (stance before) becomes the swing leg: masses 0, 1 before, 4, 3 after.
  double h_trailing_after = 0.0, h_total_after = 0.0, h_total_before = 0.0, h_trailing_before = 0.0;
  for (int i = 0; i < 5; ++i) {
    h_total_before += before.m[i] * cross(before.r[i] - shift, before.v[i]);
    h_total_after += after.m[i] * cross(after.r[i], after.v[i]);
  }
  for (int i : {0, 1}) h_trailing_before += before.m[i] * cross(before.r[i] - hip, before.v[i]);
  for (int i : {3, 4}) h_trailing_after += after.m[i] * cross(after.r[i] + shift - hip, after.v[i]);
  EXPECT_NEAR(h_total_after, h_total_before, 1e-13);
  EXPECT_NEAR(h_trailing_after, h_trailing_before, 1e-13);
  EXPECT_EQ(heel.x_plus[0], heel.x_minus[1]);  // legs swap
  EXPECT_EQ(heel.x_plus[1], heel.x_minus[0]);
}

TEST(Kneed, LockedPhaseWithMasslessThighsIsTheCompassWalker) {
  // mt = 0: the locked walker is the compass gait with hip mass mH and leg masses ms at a1
  // from the feet (beta = ms / mH, a = a1), in the compass's coordinates phi = theta_st -
  // theta_thigh. Flows and heel-strike maps agree to rounding at random states.
  const auto kneed = builtin("kneed");
  const auto compass = builtin("compass");
  const double gamma = 0.03, mH = 2.0, ms = 0.7, a = 0.3;
  const Eigen::VectorXd pk = vec({mH, 0.0, ms, a, 0.2, 0.2, 0.3, gamma});
  const Eigen::VectorXd pc = vec({gamma, ms / mH, a});
  std::srand(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector4d r = Eigen::Vector4d::Random();
    const double t = 0.4 * r[0], sw = 0.4 * r[1], td = r[2], swd = r[3];
    const Eigen::VectorXd xk = vec({t, sw, td, swd});
    const Eigen::VectorXd xc = vec({t, t - sw, td, td - swd});
    Eigen::VectorXd fk(4), fc(4);
    kneed->flow(1, xk.data(), pk.data(), fk.data(), nullptr, nullptr);
    compass->flow(0, xc.data(), pc.data(), fc.data(), nullptr, nullptr);
    EXPECT_NEAR(fk[2], fc[2], 1e-13) << "theta_st''";
    EXPECT_NEAR(fk[3], fc[2] - fc[3], 1e-13) << "theta_thigh'' = theta'' - phi''";
    // Heel strike at the symmetric configuration theta_thigh = -theta_st.
    const Eigen::VectorXd hk = vec({-std::abs(t), std::abs(t), td, swd});
    const Eigen::VectorXd hc = vec({hk[0], hk[0] - hk[1], td, td - swd});
    Eigen::VectorXd rk(4), rc(4);
    kneed->reset(1, hk.data(), pk.data(), rk.data(), nullptr, nullptr);
    compass->reset(0, hc.data(), pc.data(), rc.data(), nullptr, nullptr);
    EXPECT_NEAR(rk[0], rc[0], 1e-14);
    EXPECT_NEAR(rk[1], rc[0] - rc[1], 1e-14);
    EXPECT_NEAR(rk[2], rc[2], 1e-13);
    EXPECT_NEAR(rk[3], rc[2] - rc[3], 1e-13);
  }
}

TEST(Kneed, StableGaitFromBothSolversWithThreePhysicalMultipliers) {
  const auto model = builtin("kneed");
  const Eigen::VectorXd p = hsu_chen();
  const FixedPointResult newton = find_fixed_point_newton(*model, gait_guess(), p, {}, tight());
  ASSERT_TRUE(newton.converged()) << newton.message;
  const ShootingResult ipopt = solve_gait_multiple_shooting(*model, gait_guess(), p, {}, tight());
  ASSERT_TRUE(ipopt.converged()) << ipopt.message;
  // Two independent solvers (Newton on the event-located map; Ipopt on the
  // multiple-shooting NLP) agree to their tolerances (1e-10 each, so 1e-9).
  EXPECT_TRUE(matrices_near(ipopt.x, newton.x, 1e-9));
  EXPECT_NEAR(ipopt.period, newton.period, 1e-9);
  EXPECT_NEAR(newton.x[1], -newton.x[0], 1e-14);  // on the section
  EXPECT_NEAR(newton.x[0], 0.2386, 1e-4);
  EXPECT_NEAR(newton.period, 1.7675, 1e-4);

  const Stability s = analyze_stability(*model, newton.x, p, newton.dP_dx, tight());
  ASSERT_EQ(s.multipliers.size(), 4);
  ASSERT_EQ(s.section_multipliers.size(), 3);  // the map on the section's own coordinates
  // The structural zero: P maps the 4 coordinates onto the 3-dimensional section.
  EXPECT_LT(std::abs(s.multipliers[3]), 1e-10);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(std::abs(s.section_multipliers[i]), 1e-3) << "physical multiplier " << i;
    EXPECT_LT(std::abs(s.section_multipliers[i]), 1.0) << "stable";
    EXPECT_NEAR(std::abs(s.section_multipliers[i]), std::abs(s.multipliers[i]), 1e-9);
  }
}

TEST(Kneed, LegSegmentsMustAddUpToTheLegLength) {
  const auto model = builtin("kneed");
  Eigen::VectorXd p = hsu_chen();
  p[3] = 0.5;  // a1: the leg is now 1.125 long
  EXPECT_NE(model->parameter_conflict(p.data()).find("a1 + b1 + a2 + b2 = 1.125"), std::string::npos);
  try {
    find_fixed_point_newton(*model, gait_guess(), p, {}, tight());
    FAIL() << "accepted a leg of length 1.125";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("model 'kneed': a1 + b1 + a2 + b2"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(model->parameter_conflict(hsu_chen().data()).empty());
}

TEST(Kneed, ContinuationInSlopeFollowsTheStableGaitToItsPeriodDoubling) {
  // From the stable gait up the slope: the branch stays period one and loses stability
  // through a multiplier at -1 (the kneed analogue of the compass's cascade).
  ContinuationOptions options;
  options.parameter = "gamma";
  options.from = 0.0504;
  options.to = 0.12;
  const ContinuationResult r = continue_gait(builtin("kneed"), gait_guess(), hsu_chen(), options, tight());
  ASSERT_EQ(r.status, ContinuationStatus::kReachedEnd) << r.message;
  bool doubling = false;
  for (const Bifurcation& b : r.bifurcations)
    if (b.type == BifurcationType::kPeriodDoubling) {
      doubling = true;
      EXPECT_GT(b.point.parameter, 0.0504);
      EXPECT_LT(b.point.parameter, 0.12);
    }
  EXPECT_TRUE(doubling);
}

}  // namespace
}  // namespace gaitcycle::testing
