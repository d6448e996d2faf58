// Bounded work in the library: the integrator's step cap and tolerance floors, the
// search's and the continuation's time limits, the StopRequest hook of every long loop,
// Ipopt options checked by Ipopt, and the walkers' leg-mass range; and the CLI's walk GIF,
// whose frames are bounded whatever --steps asks.

#include <atomic>
#include <regex>

#include "gaitcycle/cascade.hpp"
#include "gaitcycle/continuation.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/feasibility.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/shooting.hpp"
#include "cli_runner.hpp"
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

// The stop is polled once before each point, and a point's feasibility is assessed before
// the next poll: stopped after k polls, the branch holds the start and k points, each
// assessed (so that the command has nothing slow left to do before writing them).
TEST(Limits, TheContinuationAssessesEachPointBeforeItPollsTheStop) {
  ContinuationOptions o = branch_to(0.014);
  o.method = ContinuationMethod::kNatural;  // no bifurcation on the way: nothing else polls
  o.step = o.max_step = 1e-4;
  o.assess_feasibility = true;
  const auto polls = std::make_shared<std::atomic<int>>(0);
  o.should_stop = stop_after(5, polls);
  const ContinuationResult r = continue_gait(simplest(), kLongGait, slope(0.009), o, {});
  EXPECT_EQ(r.status, ContinuationStatus::kInterrupted);
  EXPECT_EQ(r.corrector_failures, 0);
  EXPECT_EQ(*polls, 6);
  ASSERT_EQ(r.points.size(), 6u);
  for (const BranchPoint& b : r.points) {
    ASSERT_TRUE(b.feasibility.has_value());
    // The same figures as assessing the point afresh: the one computation, bit for bit.
    const Feasibility again = assess_feasibility(*simplest(), b.x, slope(b.parameter), b.period, {});
    EXPECT_TRUE(b.feasibility->available);
    EXPECT_EQ(b.feasibility->min_normal_force, again.min_normal_force);
    EXPECT_EQ(b.feasibility->min_swing_foot_height, again.min_swing_foot_height);
    EXPECT_EQ(b.feasibility->valid, again.valid);
  }
  o.assess_feasibility = false;  // the library's default: not asked, not paid for
  o.should_stop = stop_after(1);
  EXPECT_FALSE(continue_gait(simplest(), kLongGait, slope(0.009), o, {}).points.back().feasibility);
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

// A solve's deadline is its start plus max_cpu_time on the steady clock (int64
// nanoseconds, 9.2e9 s from boot): the largest limit accepted still lets a solve run, and
// one the clock cannot hold is refused instead of wrapping into a deadline already past.
TEST(Limits, IpoptTimeLimitsStayWithinTheClock) {
  ShootingOptions largest;
  largest.ipopt.push_back({"max_cpu_time", 1e9});
  const ShootingResult r =
      solve_gait_multiple_shooting(*simplest(), kLongGait, 3.9, slope(0.009), largest, IntegratorOptions{});
  EXPECT_TRUE(r.converged()) << r.message;
  EXPECT_EQ(error_of([] { check_ipopt_options({{"max_cpu_time", 9.3e9}}); }),
            "ipopt.max_cpu_time = 9300000000: must be a number in (0, 1000000000] (wall-clock seconds per "
            "solve; 1e9 s is 31 years, the clock holds 9.2e9 s)");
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

// --steps 200 (its maximum) is 776 time units of walking: 6200 frames in real time, minutes
// of gnuplot. The GIF plays it faster in about 400 frames (poses at least half a frame's
// spacing apart, plus the heel strikes), and still draws every step, to the last one.
TEST(Limits, AWalkGifDrawsEveryStepInABoundedNumberOfFrames) {
  const std::string gif = temp_path("long_walk.gif"), stem = gif.substr(0, gif.size() - 4);
  const CliRun r = run("plot walk " + problem("simplest.json") + " --out " + gif + " --steps 200");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string script = slurp(stem + ".gp"), data = slurp(stem + ".dat");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(script, m, std::regex("poses = (\\d+)")));
  const int frames = std::stoi(m[1]);
  EXPECT_GE(frames, 400);
  EXPECT_LE(frames, 2 * 400 + 200 + 1);
  EXPECT_NE(script.find("played 15.5x real time"), std::string::npos);  // 776.5 / 400 frames of 0.1253
  // The last pose is the 200th heel strike: 200 periods of 3.8825 (Garcia et al.'s gait).
  std::string last_time;
  const std::regex pose_time("pose \\d+ at time ([0-9.e+-]+)");
  for (std::sregex_iterator it(data.begin(), data.end(), pose_time), end; it != end; ++it) last_time = (*it)[1];
  ASSERT_FALSE(last_time.empty());
  EXPECT_NEAR(std::stod(last_time), 200 * 3.8825, 200 * 1e-4);
  for (const char* ext : {".gif", ".gp", ".dat"}) std::remove((stem + ext).c_str());
}

}  // namespace
}  // namespace gaitcycle::testing
