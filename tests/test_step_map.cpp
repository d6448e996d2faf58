// The exact step-map Jacobians (variational equations + saltation at the events) against
// central differences of the simulated step map, for every model.

#include "gaitcycle/simulation.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

IntegratorOptions tight() {
  IntegratorOptions o;
  o.abs_tol = o.rel_tol = 1e-13;
  return o;
}

// The simulated map is smooth in x but carries integration error ~1e-13. Richardson
// differences with h ~ 6e-5 (10x the pure-function optimum) have truncation ~ h^4 |P^(5)|
// (negligible) and noise ~ 1e-13 / h ~ 2e-9 (times the entries' scale, up to ~80 here),
// so 1e-6 separates a right Jacobian from a wrong one (a missing saltation term is O(1)).
constexpr double kStepMapTol = 1e-6;
constexpr double kFdScale = 10.0;

class StepMapJacobian : public ::testing::TestWithParam<ModelCase> {};

Eigen::VectorXd section_start(const ModelCase& c) {
  // A state on (or near) the post-impact section, where a step of every model starts.
  if (c.label == "rimless_wheel") return vec({c.p[0] - c.p[1], 0.36});
  if (c.label == "compass_goswami" || c.label == "curved") return vec({0.27, 0.54, -0.349, -0.228});
  if (c.label == "compass_heavy_legs") return vec({0.17, 0.34, -0.35, -0.07});
  if (c.label == "kneed") return vec({0.24, -0.24, -0.355, -0.02});
  return vec({0.2, 0.4, -0.2, -0.0158});
}

TEST_P(StepMapJacobian, MatchesFiniteDifferences) {
  const ModelCase& c = GetParam();
  const HybridModel& model = *c.model;
  const Eigen::VectorXd x0 = section_start(c);
  const StepResult step = simulate_step(model, x0, c.p, tight(), Sensitivity::kStateAndParameters);
  ASSERT_TRUE(step.completed()) << c.label << ": " << step.message;

  auto P_and_T_of_x = [&](const Eigen::VectorXd& x) {
    const StepResult s = simulate_step(model, x, c.p, tight());
    EXPECT_TRUE(s.completed());
    Eigen::VectorXd out(x.size() + 1);
    out << s.x_end, s.period;
    return out;
  };
  auto P_and_T_of_p = [&](const Eigen::VectorXd& p) {
    const StepResult s = simulate_step(model, x0, p, tight());
    EXPECT_TRUE(s.completed());
    Eigen::VectorXd out(x0.size() + 1);
    out << s.x_end, s.period;
    return out;
  };
  const Eigen::MatrixXd fd_x = richardson_difference(P_and_T_of_x, x0, kFdScale);
  const Eigen::Index n = x0.size();
  EXPECT_TRUE(matrices_near(step.dP_dx, fd_x.topRows(n), kStepMapTol)) << c.label << " dP/dx";
  EXPECT_TRUE(matrices_near(step.dT_dx, fd_x.bottomRows(1), kStepMapTol)) << c.label << " dT/dx";
  // d/dp column by column, for the parameters that can change alone (the kneed walker's
  // segment lengths must keep adding up to the leg: HybridModel::parameter_conflict).
  int columns = 0;
  for (Eigen::Index j = 0; j < c.p.size(); ++j) {
    Eigen::VectorXd moved = c.p;
    moved[j] += 1e-3;
    if (!model.parameter_conflict(moved.data()).empty()) continue;
    ++columns;
    auto of_pj = [&](const Eigen::VectorXd& pj) {
      Eigen::VectorXd pp = c.p;
      pp[j] = pj[0];
      return P_and_T_of_p(pp);
    };
    const Eigen::MatrixXd fd_p = richardson_difference(of_pj, c.p.segment(j, 1), kFdScale);
    EXPECT_TRUE(matrices_near(step.dP_dp.col(j), fd_p.topRows(n), kStepMapTol)) << c.label << " dP/dp_" << j;
    EXPECT_TRUE(matrices_near(step.dT_dp.col(j), fd_p.bottomRows(1), kStepMapTol)) << c.label << " dT/dp_" << j;
  }
  EXPECT_GE(columns, 1);

  // State-only sensitivities give the same dP/dx.
  const StepResult state_only = simulate_step(model, x0, c.p, tight(), Sensitivity::kState);
  EXPECT_TRUE(matrices_near(state_only.dP_dx, step.dP_dx, 1e-12));
  // The integrator's error is controlled on the state alone: its steps, the event and so
  // the step itself are the same bit for bit whatever sensitivities ride along.
  const StepResult plain = simulate_step(model, x0, c.p, tight());
  for (const StepResult* s : {&state_only, &step}) {
    EXPECT_TRUE(matrices_near(s->x_end, plain.x_end, 0.0)) << c.label;
    EXPECT_EQ(s->period, plain.period) << c.label;
  }
  // No hidden state: the same call twice gives bit-identical results.
  const StepResult again = simulate_step(model, x0, c.p, tight(), Sensitivity::kStateAndParameters);
  EXPECT_TRUE(matrices_near(again.dP_dx, step.dP_dx, 0.0));
  EXPECT_EQ(again.period, step.period);
}

TEST_P(StepMapJacobian, FlowDirectionIsInTheKernel) {
  // A shift along the flow only delays the step: DP f(x0) = 0 for any start x0.
  const ModelCase& c = GetParam();
  // Only where phase 0 uses the section's coordinates (no entry map), so that a shift
  // along phase 0's flow stays a section-sized state.
  if (c.model->info().phase_dim(0) != c.model->info().state_dim()) GTEST_SKIP();
  const Eigen::VectorXd x0 = section_start(c);
  const StepResult step = simulate_step(*c.model, x0, c.p, tight(), Sensitivity::kState);
  ASSERT_TRUE(step.completed());
  Eigen::VectorXd f(x0.size());
  c.model->flow(0, x0.data(), c.p.data(), f.data(), nullptr, nullptr);
  EXPECT_LT((step.dP_dx * f).lpNorm<Eigen::Infinity>(), 1e-10 * f.lpNorm<Eigen::Infinity>());
  // ... and dT f = -1 (starting later along the same orbit shortens the step).
  EXPECT_NEAR(step.dT_dx.dot(f), -1.0, 1e-10);
}

std::vector<ModelCase> step_map_cases() {
  std::vector<ModelCase> cases;
  for (auto& c : model_cases())
    if (c.label != "compass_beta0_a0") cases.push_back(c);  // same map as simplest
  return cases;
}

INSTANTIATE_TEST_SUITE_P(AllModels, StepMapJacobian, ::testing::ValuesIn(step_map_cases()),
                         [](const auto& info) { return info.param.label; });

}  // namespace
}  // namespace gaitcycle::testing
