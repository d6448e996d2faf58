// The library's error rules, one test (or more) per rule:
//  1. an exception thrown inside a user's model reaches the caller of every solver, as it
//     was thrown (never "no gait", never an integrator or Ipopt failure);
//  2. AutoDiffModel and PhasedAutoDiffModel check the walker's ModelInfo against its
//     compile-time sizes when constructed;
//  3. every solver checks the parameters against their declared ranges (and the model's
//     parameter_conflict);
//  4. no stored reference to an argument can dangle: MultipleShootingProblem refuses a
//     temporary model at compile time (the other solvers keep nothing, or a shared_ptr).
// (That every header includes what it throws is checked by compiling each public header
// on its own: tests/CMakeLists.txt, target gaitcycle_header_check.)

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "gaitcycle/autodiff_model.hpp"
#include "gaitcycle/basin.hpp"
#include "gaitcycle/continuation.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/phased_autodiff_model.hpp"
#include "gaitcycle/shooting.hpp"
#include "gaitcycle/simulation.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

// The user's own exception type: it must arrive as itself.
struct UserModelBug : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Throws { kFlow, kGuard, kReset, kFall };

// The compass walker with a bug: one of its functions throws once the stance leg has
// rotated past `threshold` (late in a step, so solvers have started iterating).
class BuggyModel final : public HybridModel {
 public:
  BuggyModel(Throws where, double threshold) : base_(builtin("compass")), where_(where), threshold_(threshold) {}
  const ModelInfo& info() const override { return base_->info(); }
  void flow(int k, const double* x, const double* p, double* dx, double* A, double* B) const override {
    maybe_throw(Throws::kFlow, x);
    base_->flow(k, x, p, dx, A, B);
  }
  double guard(int k, const double* x, const double* p, double* gx, double* gp) const override {
    maybe_throw(Throws::kGuard, x);
    return base_->guard(k, x, p, gx, gp);
  }
  GuardDirection guard_direction(int k) const override { return base_->guard_direction(k); }
  bool event_admissible(int k, const double* x, const double* p) const override {
    return base_->event_admissible(k, x, p);
  }
  void reset(int k, const double* x, const double* p, double* xp, double* R, double* Rp) const override {
    maybe_throw(Throws::kReset, x);
    base_->reset(k, x, p, xp, R, Rp);
  }
  FallKind check_fall(int k, const double* x, const double* p) const override {
    maybe_throw(Throws::kFall, x);
    return base_->check_fall(k, x, p);
  }
  bool complete_section_state(double* x, const double* p) const override {
    return base_->complete_section_state(x, p);
  }
  int search_dimension() const override { return base_->search_dimension(); }
  bool search_point(const double* u, const double* p, double* x) const override {
    return base_->search_point(u, p, x);
  }

 private:
  void maybe_throw(Throws where, const double* x) const {
    if (where == where_ && x[0] < threshold_) throw UserModelBug("bug in my model");
  }
  std::shared_ptr<const HybridModel> base_;
  Throws where_;
  double threshold_;
};

// Goswami's compass gait and a guess near it (problems/compass_goswami.json).
Eigen::VectorXd compass_p() { return vec({0.0523598775598299, 0.5, 0.5}); }
Eigen::VectorXd compass_guess() { return vec({0.27, 0.54, -0.35, -0.23}); }

// Every solver on the buggy model must throw the user's exception, with its message.
template <class F>
void expect_user_exception(F&& call, const char* solver) {
  try {
    call();
    ADD_FAILURE() << solver << " returned instead of passing on the model's exception";
  } catch (const UserModelBug& e) {
    EXPECT_STREQ(e.what(), "bug in my model") << solver;
  } catch (const std::exception& e) {
    ADD_FAILURE() << solver << " threw something else: " << e.what();
  }
}

class ModelExceptions : public ::testing::TestWithParam<Throws> {};

TEST_P(ModelExceptions, ReachTheCallerOfEverySolver) {
  // Threshold 0: the stance leg passes vertical in every step of the compass gait, so
  // the bug fires inside the first step each solver simulates.
  const auto model = std::make_shared<BuggyModel>(GetParam(), 0.0);
  const IntegratorOptions integrator;
  expect_user_exception([&] { simulate_step(*model, compass_guess(), compass_p(), integrator); },
                        "simulate_step");
  expect_user_exception(
      [&] { simulate_walk(*model, compass_guess(), compass_p(), 3, integrator); }, "simulate_walk");
  expect_user_exception(
      [&] { find_fixed_point_newton(*model, compass_guess(), compass_p(), {}, integrator); }, "newton");
  expect_user_exception(
      [&] { solve_gait_multiple_shooting(*model, compass_guess(), 2.3, compass_p(), {}, integrator); },
      "ipopt");
  SearchOptions search;
  search.starts = 4;
  expect_user_exception([&] { find_all_gaits(*model, compass_p(), search, {}, integrator); },
                        "find_all_gaits (multistart)");
  search.algorithm = SearchAlgorithm::kMlsl;
  search.global_evaluations = 50;
  expect_user_exception([&] { find_all_gaits(*model, compass_p(), search, {}, integrator); },
                        "find_all_gaits (MLSL)");
  ContinuationOptions continuation;
  continuation.parameter = "gamma";
  continuation.from = compass_p()[0];
  continuation.to = 0.06;
  expect_user_exception([&] { continue_gait(model, compass_guess(), compass_p(), continuation, integrator); },
                        "continue_gait");
}

TEST_P(ModelExceptions, ReachTheCallerWhenThrownOnlyFarFromTheStart) {
  // The bug only fires beyond theta_st = -0.35 (past the gait's heel strike at -0.27):
  // Ipopt's iterates and Newton's first steps do not reach it, a continuation towards
  // steeper slopes (longer steps) does. The exception still arrives, not a "no gait".
  const auto model = std::make_shared<BuggyModel>(GetParam(), -0.35);
  const IntegratorOptions integrator;
  ContinuationOptions continuation;
  continuation.parameter = "gamma";
  continuation.from = compass_p()[0];
  continuation.to = 0.3;
  expect_user_exception([&] { continue_gait(model, compass_guess(), compass_p(), continuation, integrator); },
                        "continue_gait");
}

std::string function_name(const ::testing::TestParamInfo<Throws>& info) {
  switch (info.param) {
    case Throws::kFlow: return "flow";
    case Throws::kGuard: return "guard";
    case Throws::kReset: return "reset";
    case Throws::kFall: return "check_fall";
  }
  return "unknown";
}

INSTANTIATE_TEST_SUITE_P(EveryModelFunction, ModelExceptions,
                         ::testing::Values(Throws::kFlow, Throws::kGuard, Throws::kReset, Throws::kFall),
                         function_name);

// A walker whose ModelInfo lists three state names for two state coordinates.
struct WrongNames {
  static constexpr int kStateDim = 2, kParamDim = 1;
  template <class T>
  using State = Eigen::Matrix<T, 2, 1>;
  template <class T>
  using Params = Eigen::Matrix<T, 1, 1>;
  static ModelInfo info() {
    ModelInfo info;
    info.name = "wrong_names";
    info.state_names = {"a", "b", "c"};
    info.phase_names = {"only"};
    info.parameters = {{"k", "a parameter", 1.0}};
    return info;
  }
  template <class T>
  static State<T> flow(int, const State<T>& x, const Params<T>&) { return x; }
  template <class T>
  static T guard(int, const State<T>& x, const Params<T>&) { return x[0]; }
  template <class T>
  static State<T> reset(int, const State<T>& x, const Params<T>&) { return x; }
  static GuardDirection guard_direction(int) { return GuardDirection::kDecreasing; }
  static bool event_admissible(int, const State<double>&, const Params<double>&) { return true; }
  static FallKind check_fall(int, const State<double>&, const Params<double>&) { return FallKind::kNone; }
};

TEST(ModelInfoChecks, AutoDiffModelRejectsStateNamesOfTheWrongSize) {
  try {
    AutoDiffModel<WrongNames> model;
    FAIL() << "constructed";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("state_names has 3 entries, the walker declares 2"),
              std::string::npos)
        << e.what();
  }
}

// Two phases: 3 coordinates, then 2 (the section's); phase 1's names have the wrong size.
struct PhaseA {
  static constexpr int kDim = 3, kNextDim = 2;
  template <class T>
  static Eigen::Matrix<T, 3, 1> flow(const Eigen::Matrix<T, 3, 1>& x, const Eigen::Matrix<T, 1, 1>&) { return x; }
  template <class T>
  static T guard(const Eigen::Matrix<T, 3, 1>& x, const Eigen::Matrix<T, 1, 1>&) { return x[0]; }
  template <class T>
  static Eigen::Matrix<T, 2, 1> reset(const Eigen::Matrix<T, 3, 1>& x, const Eigen::Matrix<T, 1, 1>&) {
    return x.template head<2>();
  }
  static GuardDirection guard_direction() { return GuardDirection::kDecreasing; }
  static bool event_admissible(const Eigen::Matrix<double, 3, 1>&, const Eigen::Matrix<double, 1, 1>&) { return true; }
  static FallKind check_fall(const Eigen::Matrix<double, 3, 1>&, const Eigen::Matrix<double, 1, 1>&) {
    return FallKind::kNone;
  }
};
struct PhaseB {
  static constexpr int kDim = 2, kNextDim = 2;
  template <class T>
  static Eigen::Matrix<T, 2, 1> flow(const Eigen::Matrix<T, 2, 1>& x, const Eigen::Matrix<T, 1, 1>&) { return x; }
  template <class T>
  static T guard(const Eigen::Matrix<T, 2, 1>& x, const Eigen::Matrix<T, 1, 1>&) { return x[0]; }
  template <class T>
  static Eigen::Matrix<T, 2, 1> reset(const Eigen::Matrix<T, 2, 1>& x, const Eigen::Matrix<T, 1, 1>&) { return x; }
  static GuardDirection guard_direction() { return GuardDirection::kDecreasing; }
  static bool event_admissible(const Eigen::Matrix<double, 2, 1>&, const Eigen::Matrix<double, 1, 1>&) { return true; }
  static FallKind check_fall(const Eigen::Matrix<double, 2, 1>&, const Eigen::Matrix<double, 1, 1>&) {
    return FallKind::kNone;
  }
};
struct TwoSizes {
  static constexpr int kSectionDim = 2, kParamDim = 1;
  using Phases = std::tuple<PhaseA, PhaseB>;
  static ModelInfo info() {
    ModelInfo info;
    info.name = "two_sizes";
    info.state_names = {"a", "b"};
    info.phase_names = {"first", "second"};
    info.phase_state_names = {{"a", "b", "c"}, {"a", "b", "c"}};
    info.parameters = {{"k", "a parameter", 1.0}};
    return info;
  }
  template <class T>
  static Eigen::Matrix<T, 3, 1> enter(const Eigen::Matrix<T, 2, 1>& x, const Eigen::Matrix<T, 1, 1>&) {
    return Eigen::Matrix<T, 3, 1>(x[0], x[1], x[1]);
  }
};

TEST(ModelInfoChecks, PhasedAutoDiffModelRejectsPhaseStateNamesOfTheWrongSize) {
  try {
    PhasedAutoDiffModel<TwoSizes> model;
    FAIL() << "constructed";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("phase_state_names[1] has 3 entries, the walker declares 2"),
              std::string::npos)
        << e.what();
  }
}

// Every solver checks the parameters against their declared ranges before any work.
TEST(ParameterRanges, EverySolverRejectsAParameterOutsideItsRange) {
  const auto model = builtin("simplest");
  const Eigen::VectorXd p = vec({2.0});  // gamma = 2: accepted [-pi/4, pi/4]
  const Eigen::VectorXd x = vec({0.2, 0.4, -0.2, -0.02});
  const IntegratorOptions integrator;
  auto expect_range_error = [](auto&& call, const char* solver) {
    try {
      call();
      ADD_FAILURE() << solver << " accepted gamma = 2";
    } catch (const InvalidInput& e) {
      // The parameter, its value and the accepted range (the schema's message form).
      EXPECT_TRUE(std::string(e.what()).find("gamma = 2: must be a number in") != std::string::npos ||
                  std::string(e.what()).find("a = 1: must be a number in") != std::string::npos)
          << solver << ": " << e.what();
    }
  };
  expect_range_error([&] { simulate_step(*model, x, p, integrator); }, "simulate_step");
  expect_range_error([&] { simulate_walk(*model, x, p, 2, integrator); }, "simulate_walk");
  expect_range_error([&] { find_fixed_point_newton(*model, x, p, {}, integrator); }, "newton");
  expect_range_error([&] { solve_gait_multiple_shooting(*model, x, 3.0, p, {}, integrator); }, "ipopt");
  expect_range_error([&] { find_all_gaits(*model, p, {}, {}, integrator); }, "find_all_gaits");
  const auto compass = builtin("compass");
  const Eigen::VectorXd pc = vec({0.05, 0.5, 1.0});  // a = 1: accepted [0, 1)
  expect_range_error([&] { find_fixed_point_newton(*compass, x, pc, {}, integrator); }, "newton (a)");
}

TEST(ParameterRanges, ContinuationRejectsAnOtherParameterOutsideItsRange) {
  const auto compass = builtin("compass");
  ContinuationOptions continuation;
  continuation.parameter = "gamma";
  continuation.from = 0.05;
  continuation.to = 0.06;
  try {
    continue_gait(compass, vec({0.27, 0.54, -0.35, -0.23}), vec({0.05, -1.0, 0.5}), continuation, {});
    FAIL() << "accepted beta = -1";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("beta = -1: must be"), std::string::npos) << e.what();
  }
}

// Rule 4: MultipleShootingProblem keeps a reference to its model; from a temporary it
// would dangle, so that constructor is deleted.
static_assert(!std::is_constructible_v<MultipleShootingProblem, AutoDiffModel<WrongNames>&&,
                                       Eigen::VectorXd, int, IntegratorOptions, double, double>,
              "a temporary model must not bind to MultipleShootingProblem");
static_assert(std::is_constructible_v<MultipleShootingProblem, const AutoDiffModel<WrongNames>&,
                                      Eigen::VectorXd, int, IntegratorOptions, double, double>,
              "a named model does");

}  // namespace
}  // namespace gaitcycle::testing
