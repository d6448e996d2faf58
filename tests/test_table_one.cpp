// The paper's Table I cases (problems/table1_*.json): each converges under the default
// solver, its long gait is stable and its short gait unstable (the paper's finding for all
// three foot shapes), the long step is the slower one, and the point-feet case is Garcia's.

#include <map>

#include "gaitcycle/problem.hpp"
#include "gaitcycle/shooting.hpp"
#include "gaitcycle/stability.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

struct Found {
  Eigen::VectorXd x;
  double period;
  bool stable;
};

Found solve(const std::string& name) {
  const Problem problem = load_problem_file(std::string(GAITCYCLE_PROBLEMS) + "/table1_" + name +
                                                ".json",
                                            walkers::builtin_registry());
  const auto r = solve_gait_multiple_shooting(*problem.model, *problem.guess_state,
                                              *problem.guess_period, problem.params,
                                              problem.shooting, problem.integrator);
  EXPECT_TRUE(r.converged()) << name << ": " << r.message;
  const auto s = analyze_stability(*problem.model, r.x, problem.params, r.dP_dx);
  return {r.x, r.period, s.stable};
}

TEST(TableOne, LongGaitsAreStableAndShortGaitsUnstable) {
  for (const char* foot : {"point", "curved", "flat", "point_heavy", "curved_heavy", "flat_heavy"}) {
    const Found longer = solve(std::string(foot) + "_long");
    const Found shorter = solve(std::string(foot) + "_short");
    EXPECT_TRUE(longer.stable) << foot;
    EXPECT_FALSE(shorter.stable) << foot;
    EXPECT_GT(longer.period, shorter.period + 0.1) << foot;
    EXPECT_GT((longer.x - shorter.x).norm(), 1e-3) << foot << ": two distinct gaits";
  }
}

TEST(TableOne, PointFeetCaseIsGarciasWalker) {
  // literature.md, slope 0.009.
  const Found longer = solve("point_long"), shorter = solve("point_short");
  EXPECT_NEAR(longer.x[0], 0.20031090049483, 1e-8);
  EXPECT_NEAR(longer.x[2], -0.19983247291764, 1e-8);
  EXPECT_NEAR(shorter.x[0], 0.19393736960624, 1e-8);
  EXPECT_NEAR(shorter.x[2], -0.20386692731962, 1e-8);
}

TEST(TableOne, SmallFeetMoveTheGaitLittle) {
  // r = 0.05 and c = d = 1e-4 (at another slope) are small: the curved long gait stays
  // within a few percent of the point-feet one, as the paper's figures show.
  const Found point = solve("point_long"), curved = solve("curved_long");
  EXPECT_NEAR(curved.x[0] / point.x[0], 1.0, 0.06);
  EXPECT_GT(curved.x[0], point.x[0]);  // the paper: leg angles grow with the radius
}

}  // namespace
}  // namespace gaitcycle::testing
