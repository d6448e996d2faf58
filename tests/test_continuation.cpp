// Continuation and bifurcations: against hybrid systems whose bifurcations are known in
// closed form (a fold, the quadratic map's period doublings at 3/4 and 5/4, a Neimark-
// Sacker circle), against the period-one solver at sample points of the walker's branches,
// against the small-slope asymptotics of Garcia et al., and the walker's cascade.

#include "gaitcycle/autodiff_model.hpp"
#include "gaitcycle/continuation.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/newton.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

// A clock z' = 1 ticking to z = 1, where the reset applies the map F to w (in R^2): the
// step map is (0, w) -> (0, F(w)), with the same bifurcations as F.
template <class Map>
struct TickMap {
  static constexpr int kStateDim = 3;
  static constexpr int kParamDim = 1;
  template <class T> using State = Eigen::Matrix<T, 3, 1>;
  template <class T> using Params = Eigen::Matrix<T, 1, 1>;
  static ModelInfo info() {
    ModelInfo info;
    info.name = "tick";
    info.description = "a clock whose tick applies a map";
    info.state_names = {"z", "w1", "w2"};
    info.phase_names = {"tick"};
    info.parameters = {{"mu", "map parameter", 0.0, -10.0, 10.0, true, true}};
    return info;
  }
  template <class T> static State<T> flow(int, const State<T>&, const Params<T>&) {
    return State<T>(T(1.0), T(0.0), T(0.0));
  }
  template <class T> static T guard(int, const State<T>& x, const Params<T>&) { return x[0] - 1.0; }
  static GuardDirection guard_direction(int) { return GuardDirection::kIncreasing; }
  static bool event_admissible(int, const State<double>&, const Params<double>&) { return true; }
  template <class T> static State<T> reset(int, const State<T>& x, const Params<T>& p) {
    State<T> out;
    out[0] = T(0.0);
    Map::apply(x[1], x[2], p[0], out[1], out[2]);
    return out;
  }
  static FallKind check_fall(int, const State<double>&, const Params<double>&) { return FallKind::kNone; }
};

struct FoldMap {  // w1 -> w1 + mu - w1^2: fixed points +-sqrt(mu), fold at mu = 0
  template <class T> static void apply(const T& a, const T& b, const T& mu, T& a2, T& b2) {
    a2 = a + mu - a * a;
    b2 = 0.5 * b;
  }
};
struct QuadraticMap {  // w1 -> mu - w1^2: period doublings at mu = 3/4, then 5/4
  template <class T> static void apply(const T& a, const T& b, const T& mu, T& a2, T& b2) {
    a2 = mu - a * a;
    b2 = 0.5 * b;
  }
};
struct RotationMap {  // w -> (1 + mu) R(1) w - |w|^2 w: a Neimark-Sacker at mu = 0
  template <class T> static void apply(const T& a, const T& b, const T& mu, T& a2, T& b2) {
    using std::cos;
    using std::sin;
    const T r2 = a * a + b * b;
    a2 = (1.0 + mu) * (cos(1.0) * a - sin(1.0) * b) - r2 * a;
    b2 = (1.0 + mu) * (sin(1.0) * a + cos(1.0) * b) - r2 * b;
  }
};

// Located to 1e-9 in arclength (|d mu / ds| <= 1), so 1e-8 in the parameter.
constexpr double kLocated = 1e-8;

ContinuationOptions along(const std::string& param, double from, double to) {
  ContinuationOptions o;
  o.parameter = param;
  o.from = from;
  o.to = to;
  return o;
}

TEST(Continuation, FoldIsPassedAndLocated) {
  const auto model = std::make_shared<AutoDiffModel<TickMap<FoldMap>>>();
  const auto r = continue_gait(model, vec({0.0, 0.5, 0.0}), vec({0.25}), along("mu", 0.25, -0.1), {});
  EXPECT_EQ(r.status, ContinuationStatus::kLeftRange) << r.message;  // turned back at the fold
  ASSERT_EQ(r.bifurcations.size(), 1u) << r.message;
  EXPECT_EQ(r.bifurcations[0].type, BifurcationType::kFold);
  EXPECT_NEAR(r.bifurcations[0].point.parameter, 0.0, kLocated);
  EXPECT_NEAR(r.bifurcations[0].point.x[1], 0.0, 1e-4);  // w = +-sqrt(mu): sqrt(1e-8)
  EXPECT_LT(r.points.back().x[1], 0.0) << "came back on the other branch";
  // The natural method cannot pass it: it stops at the fold.
  ContinuationOptions natural = along("mu", 0.25, -0.1);
  natural.method = ContinuationMethod::kNatural;
  const auto n = continue_gait(model, vec({0.0, 0.5, 0.0}), vec({0.25}), natural, {});
  EXPECT_EQ(n.status, ContinuationStatus::kStepTooSmall) << n.message;
  EXPECT_NEAR(n.points.back().parameter, 0.0, 1e-3);
}

TEST(Continuation, QuadraticMapCascade) {
  const auto model = std::make_shared<AutoDiffModel<TickMap<QuadraticMap>>>();
  const auto r = continue_gait(model, vec({0.0, 0.366, 0.0}), vec({0.5}), along("mu", 0.5, 1.4), {});
  ASSERT_EQ(r.status, ContinuationStatus::kReachedEnd) << r.message;
  ASSERT_EQ(r.bifurcations.size(), 1u) << r.message;
  EXPECT_EQ(r.bifurcations[0].type, BifurcationType::kPeriodDoubling);
  EXPECT_NEAR(r.bifurcations[0].point.parameter, 0.75, kLocated);
  EXPECT_NEAR(r.bifurcations[0].point.multipliers[0].real(), -1.0, 1e-6);
  const BranchSwitch sw = switch_at_period_doubling(model, r.bifurcations[0], vec({0.5}), 0, 1, 1.0, {});
  ASSERT_TRUE(sw.ok) << sw.message;
  ContinuationOptions doubled = along("mu", sw.parameter, 1.4);
  doubled.cycle_steps = 2;
  doubled.away_from = vec({r.bifurcations[0].point.x[0], r.bifurcations[0].point.x[1],
                           r.bifurcations[0].point.x[2], r.bifurcations[0].point.parameter});
  const auto r2 = continue_gait(model, sw.x, vec({0.5}), doubled, {});
  ASSERT_EQ(r2.status, ContinuationStatus::kReachedEnd) << r2.message;
  ASSERT_EQ(r2.bifurcations.size(), 1u) << r2.message;
  EXPECT_NEAR(r2.bifurcations[0].point.parameter, 1.25, kLocated);
  // The 2-cycle of mu - w^2: w^2 - w + 1 - mu = 0, i.e. w = (1 +- sqrt(4 mu - 3)) / 2.
  const BranchPoint& end = r2.points.back();
  const double w = end.x[1], expected = (1 + std::sqrt(4 * 1.4 - 3)) / 2;
  EXPECT_NEAR(std::min(std::abs(w - expected), std::abs(w - (1 - expected))), 0.0, 1e-9);
}

TEST(Continuation, NeimarkSackerIsLocated) {
  const auto model = std::make_shared<AutoDiffModel<TickMap<RotationMap>>>();
  const auto r = continue_gait(model, vec({0.0, 0.0, 0.0}), vec({-0.3}), along("mu", -0.3, 0.3), {});
  ASSERT_EQ(r.status, ContinuationStatus::kReachedEnd) << r.message;
  ASSERT_EQ(r.bifurcations.size(), 1u) << r.message;
  EXPECT_EQ(r.bifurcations[0].type, BifurcationType::kNeimarkSacker);
  EXPECT_NEAR(r.bifurcations[0].point.parameter, 0.0, kLocated);
  EXPECT_NEAR(std::abs(r.bifurcations[0].point.multipliers[0]), 1.0, 1e-8);
  EXPECT_NEAR(std::arg(r.bifurcations[0].point.multipliers[0]), 1.0, 1e-8);  // the rotation
}

Eigen::VectorXd long_guess() { return vec({0.2003, 0.4006, -0.1998, -0.0158}); }

TEST(Continuation, WalkerBranchPointsAreGaitsOfThePeriodOneSolver) {
  const auto model = builtin("simplest");
  for (ContinuationMethod method : {ContinuationMethod::kArclength, ContinuationMethod::kNatural}) {
    ContinuationOptions o = along("gamma", 0.009, 0.014);
    o.method = method;
    o.max_step = 1e-3;
    const auto r = continue_gait(model, long_guess(), vec({0.009}), o, {});
    ASSERT_EQ(r.status, ContinuationStatus::kReachedEnd) << r.message;
    EXPECT_TRUE(r.bifurcations.empty());
    EXPECT_EQ(r.points.back().parameter, 0.014);
    for (std::size_t i = 0; i < r.points.size(); i += r.points.size() / 4) {
      const BranchPoint& b = r.points[i];
      const auto fp = find_fixed_point_newton(*model, long_guess(), vec({b.parameter}), {}, {});
      ASSERT_TRUE(fp.converged());
      EXPECT_TRUE(matrices_near(b.x, fp.x, 1e-9)) << "gamma = " << b.parameter;
      EXPECT_TRUE(b.stable);
    }
  }
}

TEST(Continuation, WalkerPeriodDoublingIsLocatedTheSameAtAnyStep) {
  const auto model = builtin("simplest");
  std::vector<double> located;
  for (double max_step : {2e-2, 2e-3, 5e-4}) {
    ContinuationOptions o = along("gamma", 0.009, 0.016);
    o.max_step = max_step;
    o.step = std::min(o.step, max_step);
    const auto r = continue_gait(model, long_guess(), vec({0.009}), o, {});
    ASSERT_EQ(r.bifurcations.size(), 1u) << r.message;
    EXPECT_EQ(r.bifurcations[0].type, BifurcationType::kPeriodDoubling);
    EXPECT_NEAR(r.bifurcations[0].point.multipliers[0].real(), -1.0, 1e-6);
    located.push_back(r.bifurcations[0].point.parameter);
  }
  EXPECT_NEAR(located[0], located[1], kLocated);
  EXPECT_NEAR(located[0], located[2], kLocated);
  EXPECT_NEAR(located[0], 0.015, 2e-4);  // literature.md: stability lost near 0.015
}

TEST(Continuation, WalkerBranchesReachSlopeZeroWithoutMeeting) {
  // Garcia et al.'s small-slope asymptotics of the long gait:
  //   theta* ~ 0.970956 gamma^(1/3) - 0.270837 gamma (next term O(gamma^(5/3)) ~ 5e-9 here).
  const auto model = builtin("simplest");
  ContinuationOptions o = along("gamma", 0.009, 1e-5);
  const auto longer = continue_gait(model, long_guess(), vec({0.009}), o, {});
  ASSERT_EQ(longer.status, ContinuationStatus::kReachedEnd) << longer.message;
  EXPECT_NEAR(longer.points.back().x[0], 0.970956 * std::cbrt(1e-5) - 0.270837e-5, 1e-6);
  const auto shorter = continue_gait(model, vec({0.1939, 0.3879, -0.2039, -0.0151}), vec({0.009}), o, {});
  ASSERT_EQ(shorter.status, ContinuationStatus::kReachedEnd) << shorter.message;
  // No fold on either branch between 1e-5 and 0.3: they do not meet there.
  for (double to : {1e-5, 0.3}) {
    for (const Eigen::VectorXd& start : {long_guess(), vec({0.1939, 0.3879, -0.2039, -0.0151})}) {
      const auto r = continue_gait(model, start, vec({0.009}), along("gamma", 0.009, to), {});
      EXPECT_EQ(r.status, ContinuationStatus::kReachedEnd) << r.message;
      for (const auto& b : r.bifurcations) EXPECT_NE(b.type, BifurcationType::kFold);
    }
  }
  EXPECT_GT(longer.points.back().x[0] - shorter.points.back().x[0], 0.0);
}

TEST(Continuation, WalkerPeriodTwoBranchAndItsDoubling) {
  const auto model = builtin("simplest");
  const auto r = continue_gait(model, long_guess(), vec({0.009}), along("gamma", 0.009, 0.016), {});
  ASSERT_EQ(r.bifurcations.size(), 1u);
  const BranchSwitch sw = switch_at_period_doubling(model, r.bifurcations[0], vec({0.009}), 0, 1, 1.0, {});
  ASSERT_TRUE(sw.ok) << sw.message;
  EXPECT_EQ(minimal_period(*model, sw.x, vec({sw.parameter}), 2, 1e-7, {}), 2);
  ContinuationOptions o = along("gamma", sw.parameter, 0.0179);
  o.cycle_steps = 2;
  o.away_from = vec({r.bifurcations[0].point.x[0], r.bifurcations[0].point.x[1],
                     r.bifurcations[0].point.x[2], r.bifurcations[0].point.x[3],
                     r.bifurcations[0].point.parameter});
  const auto r2 = continue_gait(model, sw.x, vec({0.009}), o, {});
  ASSERT_EQ(r2.status, ContinuationStatus::kReachedEnd) << r2.message;
  ASSERT_EQ(r2.bifurcations.size(), 1u) << r2.message;
  EXPECT_EQ(r2.bifurcations[0].type, BifurcationType::kPeriodDoubling);
  EXPECT_NEAR(r2.bifurcations[0].point.parameter, 0.0176693749, 1e-8);
  // A sample of the period-2 branch against the period-2 solver started from the period-1
  // gait (which it must recognise and leave along the flip direction).
  const BranchPoint* sample = nullptr;
  for (const auto& b : r2.points)
    if (!sample || std::abs(b.parameter - 0.017) < std::abs(sample->parameter - 0.017)) sample = &b;
  // The long period-1 gait there (from near it: Garcia's guess at 0.009 would reach the short).
  const auto one = find_fixed_point_newton(*model, vec({0.2466, 0.4931, -0.2397, -0.0286}),
                                           vec({sample->parameter}), {}, {});
  ASSERT_TRUE(one.converged());
  const auto two = find_period_k_gait(model, one.x, vec({sample->parameter}), 2, {}, {});
  ASSERT_TRUE(two.converged()) << two.message;
  EXPECT_NE(two.message.find("gave a period-1 gait"), std::string::npos) << two.message;
  const auto step = simulate_step(*model, two.x, vec({sample->parameter}), {});
  const double gap = std::min((two.x - sample->x).lpNorm<Eigen::Infinity>(),
                              (step.x_end - sample->x).lpNorm<Eigen::Infinity>());
  EXPECT_LT(gap, 1e-9) << "the same 2-cycle (either of its two section states)";
  EXPECT_TRUE(sample->stable);
  EXPECT_EQ(sample->step_periods.size(), 2u);
}

TEST(Continuation, OptionsAreChecked) {
  const auto model = builtin("simplest");
  EXPECT_THROW(continue_gait(model, long_guess(), vec({0.009}), along("slope", 0.009, 0.01), {}),
               InvalidInput);
  EXPECT_THROW(continue_gait(model, long_guess(), vec({0.009}), along("gamma", 0.009, 0.009), {}),
               InvalidInput);
  EXPECT_THROW(continue_gait(model, long_guess(), vec({0.009}), along("gamma", 0.009, 2.0), {}),
               InvalidInput);
  const auto none = continue_gait(model, vec({0.0, 0.0, 0.0, 0.0}), vec({0.009}),
                                  along("gamma", 0.009, 0.01), {});
  EXPECT_EQ(none.status, ContinuationStatus::kStartFailed);
}

}  // namespace
}  // namespace gaitcycle::testing
