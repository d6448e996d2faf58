// The multiple-shooting NLP and its Ipopt solution: the exact sparse Jacobian against
// finite differences, convergence from rough guesses, independence of the segment count,
// agreement with Newton on the step map, and honest failures.

#include <dirent.h>

#include <chrono>
#include <optional>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/problem.hpp"
#include "gaitcycle/shooting.hpp"
#include "gaitcycle/stability.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

// Two independent solvers: Newton on the event-located step map vs multiple shooting with
// fixed-duration segments. Both integrate at 1e-10, so the fixed point each finds is
// within ~1e-10 of the exact one; 1e-9 is the agreement bar.
constexpr double kSolverAgreement = 1e-9;

Eigen::VectorXd long_gait() { return vec({0.20031090055, 0.40062180110, -0.19983247301, -0.01582300}); }

Eigen::MatrixXd dense_jacobian(const MultipleShootingProblem& nlp, const std::vector<double>& values) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(nlp.constraint_count(), nlp.variable_count());
  for (std::size_t k = 0; k < values.size(); ++k)
    J(nlp.jacobian_rows()[k], nlp.jacobian_cols()[k]) += values[k];
  return J;
}

struct JacobianCase {
  std::string label;
  std::string model;
  Eigen::VectorXd p, x0;
  double period;
  int segments;
  bool guards = true;
};

void PrintTo(const JacobianCase& c, std::ostream* os) { *os << c.label; }

class ShootingJacobian : public ::testing::TestWithParam<JacobianCase> {};

TEST_P(ShootingJacobian, MatchesFiniteDifferences) {
  const JacobianCase& c = GetParam();
  const auto model = builtin(c.model);
  IntegratorOptions tight;
  tight.abs_tol = tight.rel_tol = 1e-13;
  const MultipleShootingProblem nlp(*model, c.p, c.segments, tight, 1e-3, 30.0, {}, c.guards);
  // A point away from the solution: the rollout of a perturbed guess, perturbed again.
  Eigen::VectorXd z = nlp.initial_point(c.x0, {c.period});
  for (Eigen::Index i = 0; i < z.size(); ++i) z[i] += 1e-3 * std::sin(1.0 + i);
  Eigen::VectorXd cz;
  std::vector<double> values(nlp.jacobian_rows().size());
  ASSERT_TRUE(nlp.evaluate(z, cz, values.data()));
  EXPECT_EQ(cz.size(), nlp.constraint_count());
  EXPECT_EQ(nlp.constraint_count(), nlp.variable_count() - (c.guards ? 0 : nlp.phases()));
  auto constraints = [&](const Eigen::VectorXd& zz) {
    Eigen::VectorXd out;
    EXPECT_TRUE(nlp.evaluate(zz, out, nullptr));
    return out;
  };
  // Richardson differences of integrated segments (see test_step_map for the tolerance).
  EXPECT_TRUE(matrices_near(dense_jacobian(nlp, values), richardson_difference(constraints, z, 10.0),
                            1e-6))
      << c.label;
  // With sensitivities the error control also watches Phi, so the step sequence (not the
  // answer) changes: values agree to the integration accuracy (1e-13 per step).
  EXPECT_TRUE(matrices_near(constraints(z), cz, 1e-11));
}

INSTANTIATE_TEST_SUITE_P(
    Models, ShootingJacobian,
    ::testing::Values(JacobianCase{"simplest_single", "simplest", vec({0.009}), long_gait(), 3.9, 1},
                      JacobianCase{"simplest_three", "simplest", vec({0.009}), long_gait(), 3.9, 3},
                      JacobianCase{"compass_two", "compass", vec({0.0523598775598299, 0.5, 0.5}),
                                   vec({0.27, 0.54, -0.35, -0.23}), 2.3, 2},
                      JacobianCase{"simplest_no_guards", "simplest", vec({0.009}), long_gait(), 3.9,
                                   2, false}),
    [](const auto& info) { return info.param.label; });

ShootingResult solve(const std::string& model, const Eigen::VectorXd& guess, double period,
                     const Eigen::VectorXd& p, int segments = 4) {
  ShootingOptions options;
  options.segments = segments;
  return solve_gait_multiple_shooting(*builtin(model), guess, period, p, options, IntegratorOptions{});
}

FixedPointResult newton(const std::string& model, const Eigen::VectorXd& guess, const Eigen::VectorXd& p) {
  return find_fixed_point_newton(*builtin(model), guess, p, NewtonOptions{}, IntegratorOptions{});
}

TEST(Shooting, RoughGuessConvergesToTheLongGait) {
  // Every state component and the period 20% off.
  const Eigen::VectorXd p = vec({0.009});
  const auto r = solve("simplest", 1.2 * long_gait(), 1.2 * 3.8825, p);
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_NEAR(r.x[0], 0.20031090049483, 1e-8);  // Garcia et al. (literature.md)
  EXPECT_NEAR(r.x[2], -0.19983247291764, 1e-8);
  EXPECT_LT(r.constraint_violation, 1e-9);
  EXPECT_LT(r.residual, 1e-8);
  EXPECT_EQ(r.ipopt_status, "Solve_Succeeded");
  EXPECT_EQ(r.segment_states.size(), 4u);
  EXPECT_TRUE(analyze_stability(*builtin("simplest"), r.x, p, r.dP_dx).stable);
}

TEST(Shooting, SegmentCountDoesNotChangeTheGait) {
  const Eigen::VectorXd p = vec({0.009});
  const auto ref = newton("simplest", long_gait(), p);
  ASSERT_TRUE(ref.converged());
  for (int segments : {1, 4, 16}) {
    const auto r = solve("simplest", 1.1 * long_gait(), 3.6, p, segments);
    ASSERT_TRUE(r.converged()) << "N = " << segments << ": " << r.message;
    EXPECT_TRUE(matrices_near(r.x, ref.x, kSolverAgreement)) << "N = " << segments;
    EXPECT_NEAR(r.period, ref.period, kSolverAgreement) << "N = " << segments;
    EXPECT_EQ(static_cast<int>(r.segment_states.size()), segments);
  }
}

TEST(Shooting, KeptIpoptApplicationsGiveTheSameAnswers) {
  // Ipopt's applications are kept between solves of the same structure and options
  // (ReOptimizeTNLP): solves in between of other structures (N = 1, 16; the compass) and
  // other options leave a repeated solve bit for bit what it was.
  const Eigen::VectorXd p = vec({0.009});
  const ShootingResult first = solve("simplest", 1.1 * long_gait(), 3.6, p);
  ASSERT_TRUE(first.converged()) << first.message;
  solve("simplest", 1.1 * long_gait(), 3.6, p, 1);
  solve("simplest", vec({0.1949, 0.3898, -0.2049, -0.0152}), 3.2, p, 16);
  solve("compass", vec({0.25, 0.5, -0.32, -0.2}), 1.2, vec({0.0523598775598299, 0.5, 0.5}));
  ShootingOptions lbfgs;
  lbfgs.ipopt.push_back({"hessian_approximation", std::string("limited-memory")});
  const ShootingResult other = solve_gait_multiple_shooting(*builtin("simplest"), 1.1 * long_gait(),
                                                            3.6, p, lbfgs, IntegratorOptions{});
  ASSERT_TRUE(other.converged()) << other.message;
  for (int repeat = 0; repeat < 3; ++repeat) {
    const ShootingResult again = solve("simplest", 1.1 * long_gait(), 3.6, p);
    ASSERT_TRUE(again.converged()) << again.message;
    EXPECT_TRUE(matrices_near(again.x, first.x, 0.0)) << repeat;
    EXPECT_EQ(again.period, first.period) << repeat;
    EXPECT_EQ(again.iterations, first.iterations) << repeat;
    EXPECT_EQ(again.constraint_violation, first.constraint_violation) << repeat;
  }
}

TEST(Shooting, TheTimeLimitIsEachSolvesOwn) {
  // Ipopt 3.11 counts max_cpu_time from an application's first run; a kept application
  // then stopped every solve once that long after it (found: 399 of 458 solves in 2 s
  // with max_cpu_time 0.5). The limit is each solve's own: solves go on succeeding for
  // well over the limit (a solve takes milliseconds, under the sanitizers tens of them).
  const Eigen::VectorXd p = vec({0.009});
  ShootingOptions options;
  options.ipopt.push_back({"max_cpu_time", 1.0});
  const auto start = std::chrono::steady_clock::now();
  int solves = 0;
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(2500)) {
    const ShootingResult r =
        solve_gait_multiple_shooting(*builtin("simplest"), long_gait(), 3.9, p, options, IntegratorOptions{});
    ASSERT_TRUE(r.converged()) << "solve " << solves << ": " << r.message;
    ++solves;
  }
  EXPECT_GE(solves, 2);
  // And the limit does stop a solve: none can finish within a nanosecond.
  ShootingOptions instant;
  instant.ipopt.push_back({"max_cpu_time", 1e-9});
  const ShootingResult r =
      solve_gait_multiple_shooting(*builtin("simplest"), long_gait(), 3.9, p, instant, IntegratorOptions{});
  EXPECT_FALSE(r.converged());
  EXPECT_NE(r.message.find("Maximum_CpuTime_Exceeded"), std::string::npos) << r.message;
  ShootingOptions negative;
  negative.ipopt.push_back({"max_cpu_time", -1.0});
  EXPECT_THROW(solve_gait_multiple_shooting(*builtin("simplest"), long_gait(), 3.9, p, negative,
                                            IntegratorOptions{}),
               InvalidInput);
}

TEST(Shooting, ShortGaitFromAGuessNearIt) {
  const Eigen::VectorXd p = vec({0.009});
  const auto r = solve("simplest", vec({0.1949, 0.3898, -0.2049, -0.0152}), 3.2, p);
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_NEAR(r.x[0], 0.19393736960624, 1e-8);
  EXPECT_NEAR(r.x[2], -0.20386692731962, 1e-8);
  const Stability s = analyze_stability(*builtin("simplest"), r.x, p, r.dP_dx);
  EXPECT_FALSE(s.stable);
  EXPECT_NEAR(s.max_abs_multiplier, 4.0, 0.05);
}

TEST(Shooting, CompassGoswamiAgreesWithNewton) {
  const Eigen::VectorXd p = vec({0.0523598775598299, 0.5, 0.5});
  const Eigen::VectorXd guess = vec({0.25, 0.5, -0.32, -0.2});
  const auto r = solve("compass", guess, 2.1, p);
  const auto ref = newton("compass", guess, p);
  ASSERT_TRUE(r.converged()) << r.message;
  ASSERT_TRUE(ref.converged()) << ref.message;
  EXPECT_TRUE(matrices_near(r.x, ref.x, kSolverAgreement));
  EXPECT_NEAR(r.period, ref.period, kSolverAgreement);
}

TEST(Shooting, BothSolversAgreeOnEveryShippedProblem) {
  const ModelRegistry registry = walkers::builtin_registry();
  DIR* dir = opendir(GAITCYCLE_PROBLEMS);
  ASSERT_NE(dir, nullptr);
  int checked = 0;
  while (const dirent* entry = readdir(dir)) {
    const std::string name = entry->d_name;
    if (name.size() < 5 || name.substr(name.size() - 5) != ".json") continue;
    const Problem problem = load_problem_file(std::string(GAITCYCLE_PROBLEMS) + "/" + name, registry);
    ASSERT_TRUE(problem.guess_state && problem.guess_period) << name;
    const auto a = find_fixed_point_newton(*problem.model, *problem.guess_state, problem.params,
                                           problem.newton, problem.integrator);
    const auto b = solve_gait_multiple_shooting(*problem.model, *problem.guess_state,
                                                *problem.guess_period, problem.params,
                                                problem.shooting, problem.integrator);
    ASSERT_TRUE(a.converged()) << name << ": " << a.message;
    ASSERT_TRUE(b.converged()) << name << ": " << b.message;
    EXPECT_TRUE(matrices_near(a.x, b.x, kSolverAgreement)) << name;
    ++checked;
  }
  closedir(dir);
  EXPECT_GE(checked, 2);
}

TEST(Shooting, UnconvergedSolveIsNotAGait) {
  ShootingOptions options;
  options.ipopt.push_back({"max_iter", 1});
  const auto r = solve_gait_multiple_shooting(*builtin("simplest"), 1.2 * long_gait(), 4.6,
                                              vec({0.009}), options, IntegratorOptions{});
  EXPECT_EQ(r.status, ShootingStatus::kNotConverged);
  EXPECT_EQ(r.ipopt_status, "Maximum_Iterations_Exceeded");
  EXPECT_NE(r.message.find("max |c| = "), std::string::npos) << r.message;
  EXPECT_GT(r.constraint_violation, 1e-6);
}

TEST(Shooting, CollapseToAZeroLengthStepIsNotAGait) {
  // From a standing start the NLP drifts to the degenerate "step" of minimal duration at
  // the upright state (guard and reset nearly satisfied); it must not come back as a gait.
  const auto r = solve("simplest", vec({0.0, 0.0, 0.0, 0.0}), 0.01, vec({0.009}));
  EXPECT_FALSE(r.converged());
  EXPECT_TRUE(r.status == ShootingStatus::kNotConverged || r.status == ShootingStatus::kSpurious)
      << to_string(r.status);
}

TEST(Shooting, ReferenceObjectiveAndGradient) {
  ShootingReference ref;
  ref.state = vec({0.2, 0.4, -0.2, -0.016});
  ref.period = 3.1;
  ref.weight = 2.0;
  const auto model = builtin("simplest");  // the problem keeps a reference to it
  const MultipleShootingProblem nlp(*model, vec({0.009}), 3, IntegratorOptions{}, 1e-3, 30.0, ref);
  const Eigen::VectorXd z = nlp.initial_point(long_gait(), {3.9});
  Eigen::VectorXd grad;
  nlp.objective_gradient(z, grad);
  auto f = [&](const Eigen::VectorXd& zz) { return vec({nlp.objective(zz)}); };
  EXPECT_TRUE(matrices_near(grad.transpose(), central_difference(f, z), 1e-8));
  EXPECT_NEAR(nlp.objective(z), 0.5 * 2.0 * ((long_gait() - *ref.state).squaredNorm() + 0.8 * 0.8), 1e-12);
  // A guess at a gait stays there with a reference at that gait.
  ShootingOptions options;
  options.reference = ref;
  options.reference.period = 3.88;
  const auto r = solve_gait_multiple_shooting(*builtin("simplest"), long_gait(), 3.9, vec({0.009}),
                                              options, IntegratorOptions{});
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_NEAR(r.x[0], 0.20031090049483, 1e-8);
}

// From a guess midway between the two gaits, the reference decides which one is found
// (reference stage without guards, then the square problem).
TEST(Shooting, TheGaitThatFitsTheGuessBestAnswersIt) {
  // Found by an adversarial sweep: a guess 1% off the short gait (T = 3.0885) of the
  // simplest walker at this slope, 4.1e-3 from it (max norm) and 1.8e-2 from the long gait
  // (T = 3.8932). The square problem alone, and the anchored solve too, converge to the
  // long gait; Newton from the guess reaches the short one, which fits the guess better,
  // so the answer is the short gait, solved again by the square problem from Newton's.
  const Eigen::VectorXd p = vec({0.011067317415328546});
  const Eigen::VectorXd guess =
      vec({0.20946157366044388, 0.4106276394531474, -0.2146573080150365, -0.018201467914207254});
  ShootingOptions square_only;
  square_only.anchor_to_guess = false;
  const auto square = solve_gait_multiple_shooting(*builtin("simplest"), guess, p, square_only, {});
  ASSERT_TRUE(square.converged()) << square.message;
  EXPECT_NEAR(square.period, 3.8932, 1e-3);
  const auto r = solve_gait_multiple_shooting(*builtin("simplest"), guess, p, {}, {});
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_NEAR(r.period, 3.0885, 1e-3);
  EXPECT_LT((r.x - guess).lpNorm<Eigen::Infinity>(), 5e-3);
  EXPECT_NE(r.message.find("Newton's gait (the best fit)"), std::string::npos) << r.message;
  const auto newton = find_fixed_point_newton(*builtin("simplest"), guess, p, {}, {});
  ASSERT_TRUE(newton.converged());
  EXPECT_LT((r.x - newton.x).lpNorm<Eigen::Infinity>(), 1e-7);  // two solves of one gait
}

TEST(Shooting, ReferenceSelectsTheGait) {
  const Eigen::VectorXd midway = vec({0.197, 0.394, -0.2016, -0.0155});
  const Eigen::VectorXd short_state = vec({0.1939, 0.3879, -0.2039, -0.0152});
  struct Case {
    const char* label;
    std::optional<Eigen::VectorXd> state;
    std::optional<double> period;
    double expected_theta;
  };
  for (const Case& c : {Case{"short state and period", short_state, 3.1, 0.19393736960624},
                        Case{"short period", std::nullopt, 3.1, 0.19393736960624},
                        Case{"long period", std::nullopt, 3.88, 0.20031090049483},
                        Case{"short state", short_state, std::nullopt, 0.19393736960624},
                        Case{"long state", long_gait(), std::nullopt, 0.20031090049483}}) {
    ShootingOptions options;
    options.reference.state = c.state;
    options.reference.period = c.period;
    const auto r = solve_gait_multiple_shooting(*builtin("simplest"), midway, 3.5, vec({0.009}),
                                                options, IntegratorOptions{});
    ASSERT_TRUE(r.converged()) << c.label << ": " << r.message;
    EXPECT_NEAR(r.x[0], c.expected_theta, 1e-8) << c.label;
    EXPECT_NE(r.message.find("reference stage: Solve_Succeeded"), std::string::npos) << r.message;
  }
}

TEST(Shooting, InvalidOptionsAreInvalidInput) {
  ShootingOptions bad;
  bad.ipopt.push_back({"no_such_option", 3});
  EXPECT_THROW(solve_gait_multiple_shooting(*builtin("simplest"), long_gait(), 3.9, vec({0.009}),
                                            bad, IntegratorOptions{}),
               InvalidInput);
  ShootingOptions zero;
  zero.segments = 0;
  EXPECT_THROW(zero.validate(), InvalidInput);
  EXPECT_THROW(solve_gait_multiple_shooting(*builtin("simplest"), long_gait(), -1.0, vec({0.009}),
                                            ShootingOptions{}, IntegratorOptions{}),
               InvalidInput);
}

}  // namespace
}  // namespace gaitcycle::testing
