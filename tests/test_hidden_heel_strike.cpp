// A defect the event locator (src/phase_integrator.cpp) once had, kept as its regression
// tests. It found an event when the normalised guard s goes from > 0 to <= 0 between two
// integrator step ends, or, with both ends > 0, dips through zero inside the step (a
// Brent search for the minimum when the guard's rate turns from - to +). It missed the
// mirror case: both ends <= 0 and s rising above zero and falling back inside one step
// (rate + then -); now a Brent search for the maximum finds it. That hump ends in a genuine event, the fall of s through zero. The
// simplest walker does this late in a swing whose foot has stayed below the slope since
// mid-stance (scuffing is ignored, as in the paper): the foot rises through the slope and
// lands again. With a step spanning both crossings the heel strike is missed and the walk
// is labelled a fall one step early; a basin shows it as a point that "falls" at step 0.

#include "gaitcycle/autodiff_model.hpp"
#include "gaitcycle/simulation.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

// x' = 1 with guard eps - (x - 1)^2: negative, then above zero for 2 sqrt(eps) = 2e-4
// around x = 1, then negative again. The event is its fall through zero, x = 1 + 1e-4.
struct HumpModel {
  static constexpr int kStateDim = 1;
  static constexpr int kParamDim = 1;
  template <class T> using State = Eigen::Matrix<T, 1, 1>;
  template <class T> using Params = Eigen::Matrix<T, 1, 1>;
  static ModelInfo info() {
    ModelInfo info;
    info.name = "hump";
    info.description = "guard that rises through zero and falls back";
    info.state_names = {"x"};
    info.phase_names = {"only"};
    info.parameters = {{"eps", "height", 1e-8}};
    return info;
  }
  template <class T> static State<T> flow(int, const State<T>&, const Params<T>&) {
    return State<T>(T(1.0));
  }
  template <class T> static T guard(int, const State<T>& x, const Params<T>& p) {
    return p[0] - (x[0] - 1.0) * (x[0] - 1.0);
  }
  static GuardDirection guard_direction(int) { return GuardDirection::kDecreasing; }
  static bool event_admissible(int, const State<double>&, const Params<double>&) { return true; }
  template <class T> static State<T> reset(int, const State<T>& x, const Params<T>&) { return x; }
  static FallKind check_fall(int, const State<double>& x, const Params<double>&) {
    return x[0] > 3.0 ? FallKind::kForward : FallKind::kNone;
  }
};

TEST(HiddenHeelStrike, BoundedStepsFindTheHump) {  // the reference: passes today
  const AutoDiffModel<HumpModel> model;
  IntegratorOptions options;
  options.max_dt = 5e-5;  // a quarter of the hump's width: no step holds both crossings
  const StepResult step = simulate_step(model, vec({0.0}), vec({1e-8}), options);
  ASSERT_TRUE(step.completed()) << step.message;
  // t is a sum of 2 10^4 rounded steps: a few 1e-12 of rounding in all.
  EXPECT_NEAR(step.period, 1.0 + 1e-4, 1e-10);
}

TEST(HiddenHeelStrike, HumpInsideOneIntegratorStepIsFound) {
  const AutoDiffModel<HumpModel> model;
  IntegratorOptions options;
  options.initial_dt = 0.3;  // exact steps 0.3, 1.5, ...: the second spans the whole hump
  const StepResult step = simulate_step(model, vec({0.0}), vec({1e-8}), options);
  ASSERT_TRUE(step.completed()) << step.message;  // today: "fell forward ... at t = 7.725"
  EXPECT_NEAR(step.period, 1.0 + 1e-4, 1e-12);
}

// The simplest walker at slope 0.009 from a point of the basin slice (theta_st 0.18065,
// theta_st_dot -0.19347, phi = 2 theta_st, phi_dot the long gait's): at the default
// tolerance 1e-10 one integrator step (t = 2.509 to 2.558) holds the whole excursion of
// the guard above zero (peak 1.6e-5 near t = 2.545) and the heel strike at t = 2.5526.
Eigen::VectorXd hump_start() {
  const double theta = 0.18065326633165829;
  return vec({theta, 2 * theta, -0.19346733668341706, -0.015822999949054124});
}

TEST(HiddenHeelStrike, SimplestWalkerLandsWithBoundedSteps) {  // the reference: passes today
  IntegratorOptions options;
  options.max_dt = 1e-3;
  const StepResult step = simulate_step(*builtin("simplest"), hump_start(), vec({0.009}), options);
  ASSERT_TRUE(step.completed()) << step.message;
  EXPECT_NEAR(step.period, 2.5526, 1e-4);
}

TEST(HiddenHeelStrike, SimplestWalkerLandsAtTheDefaultTolerance) {
  const StepResult step =
      simulate_step(*builtin("simplest"), hump_start(), vec({0.009}), IntegratorOptions{});
  ASSERT_TRUE(step.completed()) << step.message;  // today: "fell forward ... at t = 5.03"
  EXPECT_NEAR(step.period, 2.5526, 1e-4);
}

}  // namespace
}  // namespace gaitcycle::testing
