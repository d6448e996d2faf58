// The figures papers report of a gait (step length, speed, Froude number, costs of
// transport) and the multipliers' eigenvectors, each against a computation of its own:
// the walker's geometry along a step simulated here, the step map's Jacobian simulated
// here, closed forms where the walker has them.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"
#include "gaitcycle/gait_measures.hpp"
#include "gaitcycle/problem.hpp"
#include "gaitcycle/simulation.hpp"
#include "gaitcycle/stability.hpp"
#include "gaitcycle/walkers/builtin_models.hpp"

namespace gaitcycle::testing {
namespace {

using Json = nlohmann::json;

constexpr double kEps = std::numeric_limits<double>::epsilon();

Eigen::VectorXd vector_of(const Json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v[static_cast<Eigen::Index>(i)] = j[i].get<double>();
  return v;
}

Eigen::VectorXcd complex_of(const Json& pairs) {
  Eigen::VectorXcd v(static_cast<Eigen::Index>(pairs.size()));
  for (std::size_t i = 0; i < pairs.size(); ++i)
    v[static_cast<Eigen::Index>(i)] = {pairs[i][0].get<double>(), pairs[i][1].get<double>()};
  return v;
}

Problem load(const std::string& file) {
  return load_problem_file(problem(file), walkers::builtin_registry());
}

Json find_json(const std::string& args) {
  const CliRun r = run("find " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return Json::parse(r.out);
}

// The walk along one step from x, measured from the walker's own drawing and mass centre,
// phase by phase (each phase in its own frame, so no frame shift is used): the hip's
// advance (the top of the swing leg's outline) and gravity's work.
struct Geometry {
  double hip_advance = 0.0;
  double hip_rise = 0.0;
  double gravity_work_per_weight = 0.0;
};

Geometry walked(const HybridModel& model, const Eigen::VectorXd& x, const Eigen::VectorXd& p,
                const IntegratorOptions& integrator) {
  const StepResult step = simulate_step(model, x, p, integrator);
  EXPECT_TRUE(step.completed()) << step.message;
  Eigen::VectorXd start(model.info().phase_dim(0));
  model.enter(x.data(), p.data(), start.data(), nullptr, nullptr);
  Geometry g;
  for (const Event& e : step.events) {
    BodyState a, b;
    EXPECT_TRUE(model.body_state(e.phase, start.data(), p.data(), a));
    EXPECT_TRUE(model.body_state(e.phase, e.x_minus.data(), p.data(), b));
    const Eigen::Vector2d hip = b.outline.at(1).front() - a.outline.at(1).front();
    g.hip_advance += hip.x();
    g.hip_rise += hip.y();
    g.gravity_work_per_weight += a.gravity.dot(b.com - a.com) / a.gravity.norm();
    start = e.x_plus;
  }
  return g;
}

// The default problem of each built-in walker.
class GaitMeasuresOfWalker : public ::testing::TestWithParam<const char*> {};

TEST_P(GaitMeasuresOfWalker, AgreeWithTheWalkersGeometry) {
  const std::string file = GetParam();
  const Json j = find_json(problem(file));
  const Problem pb = load(file);
  const Eigen::VectorXd x = vector_of(j["fixed_point"]);
  const double period = j["period"].get<double>();
  const Geometry g = walked(*pb.model, x, pb.params, pb.integrator);
  const double sin_gamma = std::sin(j["params"]["gamma"].get<double>());
  // The gait closes to its residual (~1e-11) and the integration to its tolerance (1e-10
  // default): positions along the step agree to ~1e-10; 1e-8 leaves a factor 100.
  const double tol = 1e-8;
  EXPECT_NEAR(g.hip_rise, 0.0, tol) << "not a periodic gait";
  const double step_length = j["step_length"].get<double>();
  EXPECT_NEAR(step_length, g.hip_advance, tol);
  EXPECT_GT(step_length, 0.0);
  // speed = distance / period; l = g = 1 for the built-in walkers: Froude = speed^2.
  const double speed = j["speed"].get<double>();
  EXPECT_NEAR(speed, step_length / period, 4 * kEps * speed);
  EXPECT_NEAR(j["froude_number"].get<double>(), speed * speed, 4 * kEps * speed * speed);
  // Passive on its slope: no actuator work, and gravity supplies m g sin(gamma) per unit
  // distance; the geometry's own work agrees with both.
  EXPECT_EQ(j["cost_of_transport"].get<double>(), 0.0);
  const double gravity_cost = j["gravity_cost_of_transport"].get<double>();
  EXPECT_NEAR(gravity_cost, sin_gamma, tol / step_length);
  EXPECT_NEAR(g.gravity_work_per_weight / g.hip_advance, sin_gamma, tol / step_length);
  // The library's own entry point gives what the CLI printed.
  const GaitMeasures m = measure_gait(*pb.model, x, pb.params, period, pb.integrator);
  EXPECT_TRUE(m.available);
  EXPECT_EQ(m.step_length, step_length);
}

INSTANTIATE_TEST_SUITE_P(DefaultProblems, GaitMeasuresOfWalker,
                         ::testing::Values("simplest.json", "compass_goswami.json",
                                           "table1_curved_long.json", "table1_flat_long.json",
                                           "kneed_hsu_chen.json"),
                         [](const auto& info) {
                           std::string name = info.param;
                           return name.substr(0, name.find('.'));
                         });

TEST(GaitMeasures, SimplestWalkerSpeedIsTwoSinThetaOverPeriod) {
  // Point feet, legs of length 1 meeting the slope symmetrically at heel strike: the feet
  // are 2 sin(theta*) apart (Garcia et al.).
  const Json j = find_json(problem("simplest.json"));
  const double theta = j["fixed_point"][0].get<double>(), period = j["period"].get<double>();
  // The step ends at P(x*), x* to the find's residual: |d(2 sin theta)/d theta| <= 2, and
  // a factor 2 for the rounding of both.
  const double tol = 4 * j["residual"].get<double>();
  EXPECT_NEAR(j["step_length"].get<double>(), 2 * std::sin(theta), tol);
  EXPECT_NEAR(j["speed"].get<double>(), 2 * std::sin(theta) / period, tol / period);
}

TEST(GaitMeasures, PeriodTwoCycleReportsTheCycleTotals) {
  // The simplest walker's period-two gait (README, --cycle-steps): two different steps,
  // each 2 sin(theta_k) long, in the cycle's period.
  const Json j = find_json(problem("simplest.json") + " --set gamma=0.016 --cycle-steps 2");
  const Json& states = j["section_states"];
  ASSERT_EQ(states.size(), 2u);
  const double theta1 = states[0][0].get<double>(), theta2 = states[1][0].get<double>();
  EXPECT_GT(std::abs(theta1 - theta2), 1e-3) << "not a period-two gait";
  const double distance = 2 * std::sin(theta1) + 2 * std::sin(theta2);
  // Each step closes to the solve's residual and the integrator's tolerance (~1e-10).
  EXPECT_NEAR(j["step_length"].get<double>(), distance, 1e-8);
  EXPECT_NEAR(j["speed"].get<double>(), distance / j["period"].get<double>(), 1e-8);
  EXPECT_NEAR(j["gravity_cost_of_transport"].get<double>(), std::sin(0.016), 1e-8);
}

TEST(GaitMeasures, HumanSummaryHasTheLine) {
  const CliRun r = run("find " + problem("simplest.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nstep length 0.3979, speed 0.1025 (Froude 0.01051), cost of transport 0 "
                       "(gravity supplies 0.009)\n"),
            std::string::npos)
      << r.out;
}

// Each eigenvector satisfies J v = mu v with J the step map's Jacobian simulated here.
// The eigensolver is backward stable: the residual is ~ n eps |J|; 100 n eps |J| (and the
// JSON's 17 digits, exact to eps) leave room.
void expect_eigen_pairs(const Json& gait, const Eigen::MatrixXd& J, const std::string& what) {
  const Eigen::VectorXcd mu = complex_of(gait["eigenvalues"]);
  ASSERT_EQ(gait["eigenvectors"].size(), static_cast<std::size_t>(mu.size())) << what;
  const double tol = 100 * J.rows() * kEps * std::max(1.0, J.norm());
  for (Eigen::Index i = 0; i < mu.size(); ++i) {
    const Eigen::VectorXcd v = complex_of(gait["eigenvectors"][static_cast<std::size_t>(i)]);
    ASSERT_EQ(v.size(), J.rows()) << what;
    EXPECT_NEAR(v.norm(), 1.0, 1e-14) << what << " vector " << i;
    const double residual = (J.cast<std::complex<double>>() * v - mu[i] * v).norm();
    EXPECT_LE(residual, tol) << what << " multiplier " << mu[i] << " residual " << residual;
  }
}

Eigen::MatrixXd step_jacobian(const Problem& pb, const Eigen::VectorXd& x) {
  const StepResult step = simulate_step(*pb.model, x, pb.params, pb.integrator, Sensitivity::kState);
  EXPECT_TRUE(step.completed()) << step.message;
  return step.dP_dx;
}

TEST(StabilityEigenvectors, FromTheFlowsBasisToo) {
  // A map that kills the flow direction f, DP = A (I - f f^T / |f|^2), as a step map does;
  // analyze_stability(dP_dx, f) is the route for states that do not complete a step.
  Eigen::MatrixXd A(4, 4);
  A << 0.3, -0.2, 0.5, 0.1, 0.7, 0.1, -0.4, 0.2, -0.1, 0.6, 0.2, -0.3, 0.4, 0.05, 0.3, 0.8;
  const Eigen::Vector4d f(0.2, -0.5, 0.1, 0.3);
  const Eigen::MatrixXd J = A * (Eigen::Matrix4d::Identity() - f * f.transpose() / f.squaredNorm());
  const Stability s = analyze_stability(J, f);
  const double tol = 100 * 4 * kEps * J.norm();  // the eigensolver's backward error, as below
  const Eigen::MatrixXcd Jc = J.cast<std::complex<double>>();
  for (Eigen::Index i = 0; i < 4; ++i)
    EXPECT_LE((Jc * s.eigenvectors.col(i) - s.multipliers[i] * s.eigenvectors.col(i)).norm(), tol) << i;
  for (Eigen::Index i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.section_eigenvectors.col(i).norm(), 1.0, 1e-14);
    EXPECT_LE((Jc * s.section_eigenvectors.col(i) - s.section_multipliers[i] * s.section_eigenvectors.col(i)).norm(),
              tol) << i;
  }
}

TEST(GaitMeasures, EigenvectorsOfEveryWalkersMultipliers) {
  for (const char* file : {"simplest.json", "compass_goswami.json", "table1_curved_long.json",
                           "table1_flat_long.json", "kneed_hsu_chen.json"}) {
    const Json j = find_json(problem(file));
    const Problem pb = load(file);
    expect_eigen_pairs(j, step_jacobian(pb, vector_of(j["fixed_point"])), file);
  }
}

TEST(GaitMeasures, EveryGaitOfTheSearchHasThem) {
  const Json j = find_json(problem("simplest.json") + " --all");
  const Problem pb = load("simplest.json");
  ASSERT_GE(j["gaits"].size(), 1u);
  for (const Json& g : j["gaits"]) {
    const Eigen::VectorXd x = vector_of(g["fixed_point"]);
    // The step ends at P(x), x to the gait's residual (~1e-11); 2 sin has slope <= 2.
    EXPECT_NEAR(g["step_length"].get<double>(), 2 * std::sin(x[0]), 4 * g["residual"].get<double>());
    EXPECT_NEAR(g["gravity_cost_of_transport"].get<double>(), std::sin(0.009), 1e-8);
    expect_eigen_pairs(g, step_jacobian(pb, x), "search gait");
  }
}

TEST(GaitMeasures, TheSearchsTableHasStepLengthAndSpeed) {
  const CliRun r = run("find " + problem("simplest.json") + " --all");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("phi_dot        step     speed     max|mult|  stable\n"), std::string::npos) << r.out;
  // The long gait (README): 2 sin(0.2003109) = 0.397948 in 3.882464.
  EXPECT_NE(r.out.find(" 0.397948  0.102499   0.58911  yes\n"), std::string::npos) << r.out;
}

TEST(GaitMeasures, ContinuationPointsHaveThem) {
  const CliRun r = run("continue " + problem("simplest.json") +
                       " --param gamma --from 0.009 --to 0.0095 --step 2.5e-4 --max-step 2.5e-4 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::parse(r.out);
  Problem pb = load("simplest.json");
  int points = 0;
  for (const Json& branch : j["branches"])
    for (const Json& point : branch["points"]) {
      const double gamma = point["parameter"].get<double>();
      // The slope changes along the branch: gravity's cost follows sin(gamma).
      EXPECT_NEAR(point["gravity_cost_of_transport"].get<double>(), std::sin(gamma), 1e-8);
      EXPECT_EQ(point["cost_of_transport"].get<double>(), 0.0);
      const Eigen::VectorXd x = vector_of(point["fixed_point"]);
      // The corrector closes each point to ~1e-15 here; 1e-10 is the bound of find's
      // gaits (residual ~1e-11, 2 sin's slope <= 2) with room.
      EXPECT_NEAR(point["step_length"].get<double>(), 2 * std::sin(x[0]), 1e-10);
      pb.params[0] = gamma;
      // Continuation's eigenvalues are the section's: their eigenvectors are DP's too.
      expect_eigen_pairs(point, step_jacobian(pb, x), "gamma " + std::to_string(gamma));
      ++points;
    }
  EXPECT_GE(points, 3);
}

}  // namespace
}  // namespace gaitcycle::testing
