// The swing foot's clearance (Feasibility::min_swing_foot_height) against an independent
// dense sampling of the height along the step: within 1e-7 (README), and never below the
// true minimum where the height has a kink (the flat walker's toe strike).

#include <algorithm>
#include <vector>

#include "gaitcycle/feasibility.hpp"
#include "gaitcycle/newton.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

// The lowest interior local minimum of the swing foot's height over the step (0 if it has
// none below 0), from samples every T / 400000: at a smooth minimum the sampled value is
// within |h''| dt^2 / 8 ~ 1e-12 of the true one; at a kink, the event's own sample is it.
double dense_minimum(const HybridModel& model, const Eigen::VectorXd& x,
                     const Eigen::VectorXd& p, double period) {
  std::vector<double> heights;
  const TrajectoryRecorder record = [&](const TrajectorySample& s) {
    BodyState b;
    model.body_state(s.phase, s.x, p.data(), b);
    heights.push_back(b.swing_foot_height);
  };
  IntegratorOptions dense;
  dense.output_dt = period / 400000;
  const StepResult step = simulate_step(model, x, p, dense, Sensitivity::kNone, &record);
  EXPECT_TRUE(step.completed()) << step.message;
  double lowest = 0.0;
  for (std::size_t i = 1; i + 1 < heights.size(); ++i)
    if (heights[i - 1] > heights[i] && heights[i] <= heights[i + 1])
      lowest = std::min(lowest, heights[i]);
  return lowest;
}

TEST(SwingClearance, FlatFeetMatchDenseSamplingAtTheToeStrikeKink) {
  const auto model = builtin("flat");
  struct Case {
    Eigen::VectorXd p, guess;
  };
  // gamma, beta, a, c, d. The first three have their lowest point at the stance foot's
  // toe strike, where a parabola across the event undershot by up to 7.6e-7.
  const std::vector<Case> cases = {
      {vec({0.01, 0, 0, 0.0779, 0.0779}), vec({0.29067, 0.58133, -0.23159, -0.02814})},
      {vec({0.0179, 0, 0, 0.0779, 0.0779}), vec({0.33503, 0.67006, -0.26893, -0.04514})},
      {vec({0.005, 0, 0, 0.0779, 0.0779}), vec({0.23345, 0.46691, -0.19833, -0.01427})},
      {vec({0.009, 0, 0, 0.05, 0.05}), vec({0.24599, 0.49198, -0.22614, -0.02119})},
      {vec({0.0179, 0, 0, 0.0077, 0.0779}), vec({0.26025, 0.60189, -0.25694, -0.04403})},
      {vec({0.0179, 0, 0, 0.0077, 0.0779}), vec({0.23734, 0.55719, -0.27437, -0.04038})},
      {vec({0.001, 0, 0, 0.0001, 0.0001}), vec({0.097, 0.194, -0.1003, -0.0019})},
      {vec({0.001, 0, 0, 0.0001, 0.0001}), vec({0.0942, 0.1885, -0.1018, -0.0018})},
      {vec({0.001, 0.5, 0.5, 0.0001, 0.0001}), vec({0.0717, 0.1434, -0.1166, -0.0048})},
      {vec({0.001, 0.5, 0.5, 0.0001, 0.0001}), vec({0.0498, 0.0995, -0.0855, 0.0038})},
  };
  for (const Case& c : cases) {
    const auto fp = find_fixed_point_newton(*model, c.guess, c.p, {}, {});
    ASSERT_TRUE(fp.converged()) << fp.message;
    const Feasibility f = assess_feasibility(*model, fp.x, c.p, fp.period, {});
    ASSERT_TRUE(f.available);
    const double dense = dense_minimum(*model, fp.x, c.p, fp.period);
    EXPECT_NEAR(f.min_swing_foot_height, dense, 1e-7) << c.p.transpose();
  }
}

}  // namespace
}  // namespace gaitcycle::testing
