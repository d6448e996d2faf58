// Event location and falls: the start-on-guard zero is skipped, the mid-stance scuff is
// not a heel strike, a guard dip inside one integrator step is found, and every way a
// step can fail is a status with its phase and time.

#include "gaitcycle/autodiff_model.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/simulation.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

// Long-period gait of the simplest walker at slope 0.009 (Garcia et al.), phi = 2 theta,
// phi_dot = 2 sin^2(theta) theta_dot on its section.
Eigen::VectorXd garcia_long() {
  const double th = 0.20031090049483, th_d = -0.19983247291764;
  return vec({th, 2 * th, th_d, 2 * std::sin(th) * std::sin(th) * th_d});
}

TEST(SimulationEvents, StepStartingOnTheGuardDoesNotEndAtTimeZero) {
  const auto model = builtin("simplest");
  const Eigen::VectorXd x0 = garcia_long();
  Eigen::VectorXd p = vec({0.009});
  ASSERT_NEAR(model->guard(0, x0.data(), p.data(), nullptr, nullptr), 0.0, 1e-15);
  const StepResult step = simulate_step(*model, x0, p, IntegratorOptions{});
  ASSERT_TRUE(step.completed()) << step.message;
  ASSERT_EQ(step.events.size(), 1u);
  EXPECT_NEAR(step.period, 3.8825, 1e-3);  // the paper's T = 3.882
  EXPECT_LT(step.events[0].x_minus[1], 0.0);
}

TEST(SimulationEvents, MidStanceScuffIsNotAHeelStrike) {
  const auto model = builtin("simplest");
  const Eigen::VectorXd p = vec({0.009});
  std::vector<std::pair<double, Eigen::VectorXd>> samples;
  const TrajectoryRecorder rec = [&](const TrajectorySample& s) {
    samples.emplace_back(s.time, Eigen::Map<const Eigen::VectorXd>(s.x, 4));
  };
  IntegratorOptions options;
  options.output_dt = 0.01;
  const StepResult step = simulate_step(*model, garcia_long(), p, options, Sensitivity::kNone, &rec);
  ASSERT_TRUE(step.completed());
  // The legs pass each other (phi changes sign) and the guard 2 theta - phi crosses zero
  // around it, well before the heel strike that ends the step.
  double scuff_time = -1, guard_upcrossing = -1;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const auto& [t0, x0] = samples[i - 1];
    const auto& [t1, x1] = samples[i];
    if (scuff_time < 0 && x0[1] > 0 && x1[1] <= 0) scuff_time = t1;
    if (guard_upcrossing < 0 && 2 * x0[0] - x0[1] < 0 && 2 * x1[0] - x1[1] >= 0)
      guard_upcrossing = t1;
  }
  ASSERT_GT(scuff_time, 0.5);
  ASSERT_GT(guard_upcrossing, 0.5);
  EXPECT_LT(scuff_time, step.period - 1.0);
  EXPECT_EQ(step.events.size(), 1u);
  EXPECT_NEAR(samples.back().first, step.period, 1e-15);
}

// x' = 1 with guard (x - 1)^2 - eps: the guard dips below zero for 2 sqrt(eps) = 2e-4
// around x = 1 and comes back. With exact steps (zero error estimate) the stepper leaps
// over the dip; both step ends see g > 0, so only the turning-point search can find it.
struct DipModel {
  static constexpr int kStateDim = 1;
  static constexpr int kParamDim = 1;
  template <class T> using State = Eigen::Matrix<T, 1, 1>;
  template <class T> using Params = Eigen::Matrix<T, 1, 1>;
  static ModelInfo info() {
    ModelInfo info;
    info.name = "dip";
    info.description = "guard that dips through zero";
    info.state_names = {"x"};
    info.phase_names = {"only"};
    info.parameters = {{"eps", "depth", 1e-8}};
    return info;
  }
  template <class T> static State<T> flow(int, const State<T>&, const Params<T>&) {
    return State<T>(T(1.0));
  }
  template <class T> static T guard(int, const State<T>& x, const Params<T>& p) {
    return (x[0] - 1.0) * (x[0] - 1.0) - p[0];
  }
  static GuardDirection guard_direction(int) { return GuardDirection::kDecreasing; }
  static bool event_admissible(int, const State<double>&, const Params<double>&) { return true; }
  template <class T> static State<T> reset(int, const State<T>& x, const Params<T>&) { return x; }
  static FallKind check_fall(int, const State<double>&, const Params<double>&) {
    return FallKind::kNone;
  }
};

TEST(SimulationEvents, GuardDipInsideOneIntegratorStepIsFound) {
  const AutoDiffModel<DipModel> model;
  IntegratorOptions options;
  options.initial_dt = 0.3;  // steps 0.3, 1.5, ...: the second one spans the whole dip
  const StepResult step = simulate_step(model, vec({0.0}), vec({1e-8}), options);
  ASSERT_TRUE(step.completed()) << step.message;
  EXPECT_NEAR(step.period, 1.0 - 1e-4, 1e-12);
}

TEST(SimulationEvents, BoundedStepAlsoFindsTheDip) {
  const AutoDiffModel<DipModel> model;
  IntegratorOptions options;
  options.max_dt = 1e-2;
  const StepResult step = simulate_step(model, vec({0.0}), vec({1e-8}), options);
  ASSERT_TRUE(step.completed()) << step.message;
  EXPECT_NEAR(step.period, 1.0 - 1e-4, 1e-12);
}

TEST(SimulationEvents, TooSlowWalkerFallsBackward) {
  const auto model = builtin("simplest");
  const StepResult step =
      simulate_step(*model, vec({0.2, 0.4, -0.05, 0.0}), vec({0.009}), IntegratorOptions{});
  EXPECT_EQ(step.status, StepStatus::kFellBackward) << step.message;
  EXPECT_GE(step.x_end[0], M_PI / 2);
  EXPECT_GT(step.failure_time, 0.0);
  EXPECT_NE(step.message.find("fell backward in phase 0 at t = "), std::string::npos);
}

TEST(SimulationEvents, TooFastWalkerFallsForward) {
  const auto model = builtin("simplest");
  const StepResult step =
      simulate_step(*model, vec({0.2, 0.4, -2.0, 0.0}), vec({0.009}), IntegratorOptions{});
  EXPECT_EQ(step.status, StepStatus::kFellForward) << step.message;
  EXPECT_LE(step.x_end[0], -M_PI / 2);
}

TEST(SimulationEvents, NoEventWithinMaxPhaseTime) {
  const rimless::RimlessWheelModel model;
  IntegratorOptions options;
  options.max_phase_time = 0.5;
  const StepResult step = simulate_step(model, vec({0.08 - M_PI / 8, 0.35}),
                                        vec({0.08, M_PI / 8}), options);
  EXPECT_EQ(step.status, StepStatus::kNoEvent);
  EXPECT_NE(step.message.find("max_phase_time"), std::string::npos);
}

struct BlowUpModel : DipModel {
  static ModelInfo info() {
    ModelInfo info = DipModel::info();
    info.name = "blow_up";
    info.description = "x' = x^2";
    return info;
  }
  template <class T> static State<T> flow(int, const State<T>& x, const Params<T>&) {
    return State<T>(x[0] * x[0]);
  }
  template <class T> static T guard(int, const State<T>&, const Params<T>&) { return T(1.0); }
};

TEST(SimulationEvents, BlowUpIsReportedNotThrown) {
  // x(t) = 1 / (1 - t) leaves every bound at t = 1: either non-finite or step failure.
  const AutoDiffModel<BlowUpModel> model;
  const StepResult step = simulate_step(model, vec({1.0}), vec({0.0}), IntegratorOptions{});
  EXPECT_TRUE(step.status == StepStatus::kNonFinite ||
              step.status == StepStatus::kIntegrationFailed)
      << to_string(step.status);
  EXPECT_NEAR(step.failure_time, 1.0, 1e-3);
}

TEST(SimulationEvents, WalkFromTheFixedPointRepeatsItself) {
  const auto model = builtin("simplest");
  const WalkResult walk = simulate_walk(*model, garcia_long(), vec({0.009}), 10, IntegratorOptions{});
  ASSERT_TRUE(walk.completed()) << walk.message;
  EXPECT_EQ(walk.steps_completed, 10);
  EXPECT_EQ(walk.events.size(), 10u);
  // A stable fixed point (multipliers ~0.59): errors of 1e-10 stay at that level.
  EXPECT_TRUE(matrices_near(walk.x_end, garcia_long(), 1e-8));
  for (std::size_t i = 1; i < walk.events.size(); ++i)
    EXPECT_GT(walk.events[i].time, walk.events[i - 1].time);
}

TEST(SimulationEvents, InvalidInputThrows) {
  const auto model = builtin("simplest");
  EXPECT_THROW(simulate_step(*model, vec({0.1, 0.2}), vec({0.009}), IntegratorOptions{}),
               InvalidInput);
  EXPECT_THROW(simulate_step(*model, vec({0.1, NAN, 0, 0}), vec({0.009}), IntegratorOptions{}),
               InvalidInput);
  EXPECT_THROW(simulate_walk(*model, garcia_long(), vec({0.009}), 0, IntegratorOptions{}),
               InvalidInput);
  IntegratorOptions bad;
  bad.abs_tol = -1;
  EXPECT_THROW(bad.validate(), InvalidInput);
}

}  // namespace
}  // namespace gaitcycle::testing
