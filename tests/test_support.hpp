#pragma once
// Shared test helpers: one central-difference Jacobian, one matrix comparison that prints
// both matrices on failure, and the models every generic test runs over.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "gaitcycle/hybrid_model.hpp"
#include "gaitcycle/simulation.hpp"
#include "gaitcycle/walkers/builtin_models.hpp"
#include "rimless_wheel.hpp"

namespace gaitcycle::testing {

/// Central differences: truncation error ~ h^2 f''' and rounding ~ eps |f| / h balance at
/// h = eps^(1/3) (about 6e-6, scaled by |x|), where both are ~ eps^(2/3) (about 4e-11).
inline double fd_step(double x) {
  return std::cbrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(x));
}

/// d fn / d x by central differences; fn maps R^n to R^k.
inline Eigen::MatrixXd central_difference(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& fn, const Eigen::VectorXd& x,
    double step_scale = 1.0) {
  const Eigen::VectorXd f0 = fn(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const double h = step_scale * fd_step(x[j]);
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    J.col(j) = (fn(xp) - fn(xm)) / (2 * h);
  }
  return J;
}

/// Richardson extrapolation of central differences, (4 D(h/2) - D(h)) / 3: error O(h^4).
/// For maps computed by integration, whose third derivatives can be large (the step
/// period's sensitivity to the stance angle is ~80 for the simplest walker), plain central
/// differences are truncation-limited at any step above their rounding noise.
inline Eigen::MatrixXd richardson_difference(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& fn, const Eigen::VectorXd& x,
    double step_scale) {
  return (4.0 * central_difference(fn, x, step_scale / 2) - central_difference(fn, x, step_scale)) /
         3.0;
}

inline ::testing::AssertionResult matrices_near(const Eigen::MatrixXd& actual,
                                                const Eigen::MatrixXd& expected, double tol) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols())
    return ::testing::AssertionFailure() << "size " << actual.rows() << "x" << actual.cols()
                                         << " vs " << expected.rows() << "x" << expected.cols();
  const double err = (actual - expected).lpNorm<Eigen::Infinity>();
  if (err <= tol) return ::testing::AssertionSuccess();
  Eigen::IOFormat fmt(12, 0, ", ", "\n", "  [", "]");
  return ::testing::AssertionFailure() << "max abs difference " << err << " > " << tol
                                       << "\nactual:\n" << actual.format(fmt) << "\nexpected:\n"
                                       << expected.format(fmt);
}

/// A model and a representative state and parameter vector for the generic tests.
struct ModelCase {
  std::string label;
  std::shared_ptr<const HybridModel> model;
  Eigen::VectorXd x;  ///< near the model's gait, inside a step
  Eigen::VectorXd p;
  /// Models whose phases have their own sizes: a state inside each phase (else x for all).
  std::vector<Eigen::VectorXd> phase_x = {};

  /// A state of phase k.
  const Eigen::VectorXd& state_of_phase(int k) const { return phase_x.empty() ? x : phase_x[k]; }
};

inline void PrintTo(const ModelCase& c, std::ostream* os) { *os << c.label; }

inline Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double d : v) out[i++] = d;
  return out;
}

inline std::vector<ModelCase> model_cases() {
  const auto registry = walkers::builtin_registry();
  return {
      {"simplest", registry.create("simplest"), vec({0.19, 0.35, -0.21, -0.03}), vec({0.009})},
      {"compass_goswami", registry.create("compass"), vec({0.25, 0.5, -0.35, -0.2}),
       vec({0.0523598775598299, 0.5, 0.5})},
      {"compass_heavy_legs", registry.create("compass"), vec({-0.1, 0.3, -0.5, 0.4}),
       vec({0.03, 2.0, 0.3})},
      {"compass_beta0_a0", registry.create("compass"), vec({0.19, 0.35, -0.21, -0.03}),
       vec({0.009, 0.0, 0.0})},
      {"curved", registry.create("curved"), vec({0.25, 0.5, -0.35, -0.2}),
       vec({0.0523598775598299, 0.5, 0.5, 0.05})},
      {"flat", registry.create("flat"), vec({0.2, 0.4, -0.3, -0.05}),
       vec({0.03, 0.5, 0.5, 0.05, 0.08})},
      {"rimless_wheel", std::make_shared<rimless::RimlessWheelModel>(), vec({0.1, 0.4}),
       vec({0.08, M_PI / 8})},
      // Mid-swing with the knee bent, then locked (Hsu Chen's walker, kneed_hsu_chen.json).
      {"kneed", registry.create("kneed"), vec({0.1, -0.1, -0.35, 0.02}),
       vec({0.5, 0.5, 0.05, 0.375, 0.125, 0.175, 0.325, 0.0504}),
       {vec({0.1, -0.1, -0.4, -0.35, 0.5, 1.5}), vec({-0.05, 0.2, -0.3, 0.4})}},
  };
}

inline std::shared_ptr<const HybridModel> builtin(const std::string& name) {
  return walkers::builtin_registry().create(name);
}

/// How many times a biped's legs pass each other (phi changes sign) during the step from
/// x: 1 for a single-swing gait, 3 or more when the swing leg swings back and forth before
/// heel strike. Sampled every 1e-3, far below the swing's time scale (~1).
inline int legs_pass(const HybridModel& model, const Eigen::VectorXd& x, const Eigen::VectorXd& p) {
  int passes = 0;
  double previous = x[1];
  const TrajectoryRecorder recorder = [&](const TrajectorySample& s) {
    if ((s.x[1] > 0) != (previous > 0)) ++passes;
    previous = s.x[1];
  };
  IntegratorOptions options;
  options.output_dt = 1e-3;
  simulate_step(model, x, p, options, Sensitivity::kNone, &recorder);
  return passes;
}

}  // namespace gaitcycle::testing
