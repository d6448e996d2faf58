// Whether a solver's answer is the gait the guess pointed at, for period-K cycles: a cycle
// is the same gait whichever of its K steps it starts from.

#include <memory>

#include "gaitcycle/guess_check.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/repeated_step_model.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

TEST(GuessCheck, ACycleStartedAtAnotherOfItsStepsIsTheSameGait) {
  // The simplest walker's period-2 gait at slope 0.016 (Cli.FindPeriodTwoGait), and a guess
  // next to its second section state: the answer starting at the first state is that gait.
  const auto base = builtin("simplest");
  const auto cycle = std::make_shared<RepeatedStepModel>(base, 2);
  const Eigen::VectorXd p = vec({0.016});
  const auto fp = find_fixed_point_newton(*cycle, vec({0.2405, 0.481, -0.2338, -0.0265}), p, {}, {});
  ASSERT_TRUE(fp.converged()) << fp.message;
  const StepResult first = simulate_step(*base, fp.x, p, {});
  ASSERT_TRUE(first.completed());
  const Eigen::VectorXd second = first.x_end;
  ASSERT_GT((second - fp.x).lpNorm<Eigen::Infinity>(), 1e-3) << "two distinct steps";
  // On the section (phi = 2 theta_st), 1e-4 off the second state in the stance rate.
  Eigen::VectorXd guess = second;
  guess[2] += 1e-4;
  const GuessComparison shifted = compare_with_guess(*cycle, guess, fp.x, fp.period, p, std::nullopt, {});
  EXPECT_FALSE(shifted.far) << shifted.note;
  EXPECT_NEAR(shifted.distance, 1e-4, 1e-9) << "the distance to the nearest of the cycle's states";
  EXPECT_EQ(shifted.note, "");
  // The period-one gait (a fixed point of the 2-step map too) is another gait: far.
  const auto one = find_fixed_point_newton(*base, second, p, {}, {});
  ASSERT_TRUE(one.converged()) << one.message;
  const GuessComparison other = compare_with_guess(*cycle, guess, one.x, 2 * one.period, p, std::nullopt, {});
  EXPECT_TRUE(other.far) << other.distance << " vs " << other.expected;
}

}  // namespace
}  // namespace gaitcycle::testing
