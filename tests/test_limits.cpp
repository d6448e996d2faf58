// Bounded work in the library: the integrator's step cap and tolerance floors, the
// search's and the continuation's time limits, the StopRequest hook of every long loop,
// Ipopt options checked by Ipopt, and the walkers' leg-mass range.

#include <atomic>

#include "gaitcycle/cascade.hpp"
#include "gaitcycle/continuation.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/shooting.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

std::shared_ptr<const HybridModel> simplest() { return walkers::builtin_registry().create("simplest"); }

const Eigen::Vector4d kLongGait(0.200310900547, 0.400621801094, -0.199832473009, -0.015822999949);

Eigen::VectorXd slope(double gamma) { return Eigen::VectorXd::Constant(1, gamma); }

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

// Returns true from its `after`-th call on.
StopRequest stop_after(int after, std::shared_ptr<std::atomic<int>> calls = std::make_shared<std::atomic<int>>(0)) {
  return [after, calls] { return ++*calls > after; };
}

TEST(Limits, TheIntegratorStopsAtMaxStepsWithAMessage) {
  IntegratorOptions o;
  o.max_steps = 10;
  const StepResult step = simulate_step(*simplest(), kLongGait, slope(0.009), o);
  EXPECT_EQ(step.status, StepStatus::kIntegrationFailed);
  EXPECT_NE(step.message.find("integrator took max_steps = 10 steps in phase 0"), std::string::npos)
      << step.message;
}

TEST(Limits, TolerancesFinerThanDoubleArithmeticAreRejected) {
  IntegratorOptions o;
  o.rel_tol = 1e-16;
  EXPECT_NE(error_of([&] { o.validate(); }).find("integrator.rel_tol = 1e-16: must be a number in [1e-15, 1)"),
            std::string::npos);
  // The finest accepted tolerances walk (measured: ~200 integrator steps per time unit).
  o.rel_tol = o.abs_tol = 1e-15;
  EXPECT_TRUE(simulate_step(*simplest(), kLongGait, slope(0.009), o).completed());
}

TEST(Limits, TheSearchStopsAtItsTimeLimitAndWhenAsked) {
  SearchOptions o;
  o.max_seconds = 1e-9;
  const SearchResult timed = find_all_gaits(*simplest(), slope(0.009), o, {}, {});
  EXPECT_TRUE(timed.time_limit_reached);
  EXPECT_EQ(timed.local_searches, 0);
  EXPECT_EQ(timed.message.rfind("stopped at the time limit (search.max_seconds = 1e-09)", 0), 0u) << timed.message;
  o.max_seconds = 600;
  o.should_stop = stop_after(8);
  const SearchResult stopped = find_all_gaits(*simplest(), slope(0.009), o, {}, {});
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_FALSE(stopped.time_limit_reached);
  EXPECT_LT(stopped.newton_starts + stopped.local_searches, 64);
  EXPECT_EQ(stopped.message.rfind("interrupted: ", 0), 0u) << stopped.message;
}

ContinuationOptions branch_to(double to) {
  ContinuationOptions o;
  o.parameter = "gamma";
  o.from = 0.009;
  o.to = to;
  return o;
}

TEST(Limits, TheContinuationStopsWhenAskedWithItsPoints) {
  ContinuationOptions o = branch_to(0.014);
  o.should_stop = stop_after(5);
  const ContinuationResult r = continue_gait(simplest(), kLongGait, slope(0.009), o, {});
  EXPECT_EQ(r.status, ContinuationStatus::kInterrupted);
  EXPECT_STREQ(to_string(r.status), "interrupted");
  EXPECT_GE(r.points.size(), 2u);
  // A cascade starts no branch after the stop: past the doubling at 0.0151 it would.
  ContinuationOptions c = branch_to(0.016);
  c.should_stop = stop_after(3);
  const auto branches = continue_cascade(simplest(), kLongGait, slope(0.009), c, 2, {});
  ASSERT_EQ(branches.size(), 1u);
  EXPECT_EQ(branches[0].result.status, ContinuationStatus::kInterrupted);
}

TEST(Limits, TheContinuationStopsAtItsTimeLimit) {
  ContinuationOptions o = branch_to(0.014);
  o.max_seconds = 1e-9;
  const ContinuationResult r = continue_gait(simplest(), kLongGait, slope(0.009), o, {});
  EXPECT_EQ(r.status, ContinuationStatus::kTimeLimit);
  EXPECT_EQ(r.points.size(), 1u);  // the start point, solved before the first check
  EXPECT_NE(r.message.find("continuation.max_seconds = 1e-09"), std::string::npos) << r.message;
}

TEST(Limits, AWalkStopsBeforeTheStepWhenAsked) {
  const WalkResult w = simulate_walk(*simplest(), kLongGait, slope(0.009), 10, {}, nullptr, stop_after(3));
  EXPECT_TRUE(w.interrupted);
  EXPECT_EQ(w.steps_completed, 3);
  EXPECT_EQ(w.status, StepStatus::kCompleted);
  EXPECT_EQ(w.message, "interrupted after 3 of 10 steps");
}

TEST(Limits, IpoptJudgesIpoptOptions) {
  EXPECT_NO_THROW(check_ipopt_options({{"tol", 1e-10}, {"max_iter", 50}}));
  EXPECT_NE(error_of([] { check_ipopt_options({{"tolerance", 1e-9}}); }).find("ipopt.tolerance = 1e-09"),
            std::string::npos);
  // Accepted by the option list, refused only when the solve starts: still named.
  EXPECT_NE(error_of([] { check_ipopt_options({{"tol", 1e-10}, {"linear_solver", std::string("ma27")}}); })
                .find("ipopt.linear_solver = \"ma27\": must be an option and value Ipopt can use"),
            std::string::npos);
}

TEST(Limits, TheLegMassStopsShortOfTheHip) {
  const auto compass = walkers::builtin_registry().create("compass");
  const ParameterSpec& a = compass->info().parameters[2];
  ASSERT_EQ(a.name, "a");
  EXPECT_TRUE(a.accepts(0.99));
  EXPECT_FALSE(a.accepts(0.995));
  EXPECT_NE(error_of([&] { validate_parameter(a, 0.999, "compass"); })
                .find("a = 0.999: must be a number in [0, 0.99] (compass: foot"),
            std::string::npos);
}

}  // namespace
}  // namespace gaitcycle::testing
