// Newton on the step map against published values (Garcia et al. 1998 via
// ../shared/reference/literature.md), closed forms (rimless wheel) and limits.

#include <Eigen/Eigenvalues>

#include "gaitcycle/newton.hpp"
#include "gaitcycle/stability.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

// literature.md: the authors' fixed point converged to about 1e-10, so 1e-8 is a real
// test of ours (integrated at 1e-10) without chasing their last digits.
constexpr double kLiteratureTol = 1e-8;

Eigen::VectorXd on_section(double theta, double theta_dot, double phi_dot) {
  return vec({theta, 2 * theta, theta_dot, phi_dot});
}

FixedPointResult solve(const HybridModel& model, const Eigen::VectorXd& guess,
                       const Eigen::VectorXd& p, IntegratorOptions integrator = {}) {
  return find_fixed_point_newton(model, guess, p, NewtonOptions{}, integrator);
}

// Eigenvalues of a central-difference Jacobian of the step map at tight tolerances: an
// independent route to the multipliers.
Eigen::VectorXcd fd_multipliers(const HybridModel& model, const Eigen::VectorXd& x,
                                const Eigen::VectorXd& p) {
  IntegratorOptions tight;
  tight.abs_tol = tight.rel_tol = 1e-13;
  auto P = [&](const Eigen::VectorXd& xx) { return simulate_step(model, xx, p, tight).x_end; };
  return sort_by_modulus(
      Eigen::EigenSolver<Eigen::MatrixXd>(richardson_difference(P, x, 10.0)).eigenvalues());
}

TEST(FixedPoints, SimplestLongGaitMatchesGarcia) {
  const auto model = builtin("simplest");
  const Eigen::VectorXd p = vec({0.009});
  const auto fp = solve(*model, on_section(0.2, -0.2, -0.015), p);
  ASSERT_TRUE(fp.converged()) << fp.message;
  EXPECT_NEAR(fp.x[0], 0.20031090049483, kLiteratureTol);
  EXPECT_NEAR(fp.x[2], -0.19983247291764, kLiteratureTol);
  EXPECT_NEAR(fp.x[1], 2 * fp.x[0], 1e-14);            // on the section
  EXPECT_NEAR(fp.x[3], -0.015823, 5e-7);               // literature.md: "near -0.015823"
  EXPECT_NEAR(fp.period, 3.882, 5e-4);                 // the paper prints T = 3.882
  EXPECT_LE(fp.residual, NewtonOptions{}.tolerance);
  EXPECT_LE(fp.iterations, 6);

  const Stability s = analyze_stability(*model, fp.x, p, fp.dP_dx);
  EXPECT_TRUE(s.stable);
  // Published multipliers disagree in the third digit (-0.191 +- 0.556i, -0.193 +- 0.554i);
  // literature.md's independent check: -0.1901 +- 0.5576i.
  EXPECT_NEAR(s.multipliers[0].real(), -0.1901, 2e-4);
  EXPECT_NEAR(std::abs(s.multipliers[0].imag()), 0.5576, 2e-4);
  EXPECT_NEAR(std::abs(s.multipliers[2]), 0.0, 1e-9);  // the paper's two zeros
  EXPECT_NEAR(std::abs(s.multipliers[3]), 0.0, 1e-9);
  // The section map keeps the complex pair and one zero (massless swing leg).
  EXPECT_NEAR(std::abs(s.section_multipliers[0] - s.multipliers[0]), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(s.section_multipliers[2]), 0.0, 1e-9);
  // Exact multipliers agree with a finite-difference Jacobian's (see test_step_map).
  const Eigen::VectorXcd fd = fd_multipliers(*model, fp.x, p);
  EXPECT_NEAR(std::abs(fd[0] - s.multipliers[0]), 0.0, 1e-6);
}

TEST(FixedPoints, SimplestShortGaitIsUnstable) {
  const auto model = builtin("simplest");
  const Eigen::VectorXd p = vec({0.009});
  // literature.md: theta = 0.19393736960624, theta_dot = -0.20386692731962; guess 1e-3 off.
  const auto fp = solve(*model, on_section(0.1949, -0.2049, -0.015), p);
  ASSERT_TRUE(fp.converged()) << fp.message;
  EXPECT_NEAR(fp.x[0], 0.19393736960624, kLiteratureTol);
  EXPECT_NEAR(fp.x[2], -0.20386692731962, kLiteratureTol);
  const Stability s = analyze_stability(*model, fp.x, p, fp.dP_dx);
  EXPECT_FALSE(s.stable);
  EXPECT_NEAR(s.section_multipliers[0].real(), 4.0, 0.05);  // "about 4.0 and 0.46"
  EXPECT_NEAR(s.section_multipliers[1].real(), 0.46, 0.01);
  EXPECT_LT(fp.period, 3.882);
}

TEST(FixedPoints, IntegratorToleranceDoesNotMoveTheGait) {
  const auto model = builtin("simplest");
  const Eigen::VectorXd p = vec({0.009});
  IntegratorOptions tight;
  tight.abs_tol = tight.rel_tol = 1e-13;
  const auto a = solve(*model, on_section(0.2, -0.2, -0.015), p);
  const auto b = solve(*model, on_section(0.2, -0.2, -0.015), p, tight);
  ASSERT_TRUE(a.converged() && b.converged());
  // At 1e-10 the map is accurate to ~1e-10 over a step of ~80 integrator steps.
  EXPECT_TRUE(matrices_near(a.x, b.x, 1e-9));
  EXPECT_NEAR(a.period, b.period, 1e-9);
}

TEST(FixedPoints, CompassGoswamiGaitIsStable) {
  const auto model = builtin("compass");
  const Eigen::VectorXd p = vec({0.0523598775598299, 0.5, 0.5});
  const auto fp = solve(*model, vec({0.27, 0.54, -0.35, -0.23}), p);
  ASSERT_TRUE(fp.converged()) << fp.message;
  EXPECT_NEAR(fp.x[1], 2 * fp.x[0], 1e-14);
  const Stability s = analyze_stability(*model, fp.x, p, fp.dP_dx);
  EXPECT_TRUE(s.stable);
  // Three nonzero multipliers on the section (the legs have mass), one structural zero.
  EXPECT_GT(std::abs(s.section_multipliers[2]), 1e-3);
  EXPECT_NEAR(std::abs(s.multipliers[3]), 0.0, 1e-9);
  const Eigen::VectorXcd fd = fd_multipliers(*model, fp.x, p);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::abs(fd[i] - s.multipliers[i]), 0.0, 1e-6);
}

TEST(FixedPoints, CompassApproachesTheSimplestGaitAsLegMassVanishes) {
  const auto compass = builtin("compass");
  const auto simplest = builtin("simplest");
  const auto ref = solve(*simplest, on_section(0.2, -0.2, -0.015), vec({0.009}));
  ASSERT_TRUE(ref.converged());
  double previous = 1.0;
  for (double beta : {1e-2, 1e-3, 1e-4}) {
    const auto fp = solve(*compass, ref.x, vec({0.009, beta, 0.0}));
    ASSERT_TRUE(fp.converged()) << "beta = " << beta << ": " << fp.message;
    const double gap = (fp.x - ref.x).lpNorm<Eigen::Infinity>();
    EXPECT_LT(gap, 0.5 * previous) << "O(beta) convergence, beta = " << beta;
    previous = gap;
  }
  EXPECT_LT(previous, 1e-4);
  const auto exact = solve(*compass, ref.x, vec({0.009, 0.0, 0.0}));
  ASSERT_TRUE(exact.converged());
  EXPECT_TRUE(matrices_near(exact.x, ref.x, 1e-10));
}

TEST(FixedPoints, RimlessWheelMatchesItsClosedForm) {
  const rimless::RimlessWheelModel model;
  for (const auto& [gamma, alpha] : {std::pair{0.08, M_PI / 8}, std::pair{0.2, 0.3}}) {
    const Eigen::VectorXd p = vec({gamma, alpha});
    const auto fp = solve(model, vec({gamma - alpha, 0.5}), p);
    ASSERT_TRUE(fp.converged()) << fp.message;
    const double rate = std::sqrt(4 * std::sin(alpha) * std::sin(gamma)) / std::tan(2 * alpha);
    EXPECT_NEAR(fp.x[0], gamma - alpha, 1e-12);
    EXPECT_NEAR(fp.x[1], rate, 1e-9);
    const Stability s = analyze_stability(model, fp.x, p, fp.dP_dx);
    ASSERT_EQ(s.section_multipliers.size(), 1);
    EXPECT_NEAR(s.section_multipliers[0].real(), std::pow(std::cos(2 * alpha), 2), 1e-8);
    EXPECT_TRUE(s.stable);
  }
}

TEST(FixedPoints, FallingGuessIsAFailedResult) {
  const auto model = builtin("simplest");
  const auto fp = solve(*model, on_section(0.2, -2.0, 0.0), vec({0.009}));
  EXPECT_FALSE(fp.converged());
  EXPECT_EQ(fp.status, SolveStatus::kGuessFailed);
  EXPECT_NE(fp.message.find("fell forward"), std::string::npos) << fp.message;
}

TEST(FixedPoints, IterationLimitIsReported) {
  const auto model = builtin("simplest");
  NewtonOptions one;
  one.max_iterations = 1;
  const auto fp = find_fixed_point_newton(*model, on_section(0.2005, -0.1999, -0.015), vec({0.009}),
                                          one, IntegratorOptions{});
  EXPECT_EQ(fp.status, SolveStatus::kMaxIterations);
  EXPECT_GT(fp.residual, one.tolerance);
}

}  // namespace
}  // namespace gaitcycle::testing
