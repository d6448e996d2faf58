// Problem-file parsing: valid files load; every kind of bad input is InvalidInput whose
// message names the file, the field, the value and what is accepted.

#include <fstream>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/problem.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

const ModelRegistry& registry() {
  static const ModelRegistry r = walkers::builtin_registry();
  return r;
}

// The InvalidInput message for `text`, or "" if it parsed.
std::string error_of(const std::string& text, const ParameterOverrides& overrides = {}) {
  try {
    parse_problem(text, "test.json", registry(), overrides);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_MESSAGE_HAS(message, part) \
  EXPECT_NE((message).find(part), std::string::npos) << "message: " << (message)

TEST(ProblemFile, ShippedProblemsLoad) {
  for (const char* name : {"simplest.json", "compass_goswami.json"}) {
    const Problem p = load_problem_file(std::string(GAITCYCLE_PROBLEMS) + "/" + name, registry());
    EXPECT_TRUE(p.guess_state.has_value()) << name;
  }
  const Problem simplest =
      load_problem_file(std::string(GAITCYCLE_PROBLEMS) + "/simplest.json", registry());
  EXPECT_EQ(simplest.model->info().name, "simplest");
  EXPECT_EQ(simplest.params[0], 0.009);
}

TEST(ProblemFile, DefaultsAndOverrides) {
  const Problem p = parse_problem(R"({"model": "compass", "params": {"beta": 2}})", "t",
                                  registry(), {{"a", 0.25}});
  EXPECT_EQ(p.params[0], 0.0523598775598299);  // default gamma
  EXPECT_EQ(p.params[1], 2.0);
  EXPECT_EQ(p.params[2], 0.25);
  EXPECT_FALSE(p.guess_state.has_value());
  EXPECT_EQ(p.integrator.abs_tol, 1e-10);
}

TEST(ProblemFile, OptionsAreRead) {
  const Problem p = parse_problem(
      R"({"model": "simplest", "integrator": {"abs_tol": 1e-12, "max_dt": 0.05},
          "newton": {"max_iterations": 7}, "guess": {"state": [0.2, 0.4, -0.2, 0], "period": 3}})",
      "t", registry());
  EXPECT_EQ(p.integrator.abs_tol, 1e-12);
  EXPECT_EQ(p.integrator.max_dt, 0.05);
  EXPECT_EQ(p.newton.max_iterations, 7);
  EXPECT_EQ(*p.guess_period, 3.0);
}

TEST(ProblemFile, BadInputNamesTheProblem) {
  EXPECT_MESSAGE_HAS(error_of("{\"model\": \"simplest\""), "malformed JSON at line 1, column 21");
  EXPECT_MESSAGE_HAS(error_of("[1, 2]"), "the file = [1,2]: must be a JSON object");
  EXPECT_MESSAGE_HAS(error_of("{}"), "model: missing (accepted: one of compass, curved, flat, kneed or simplest)");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "biped9"})"),
                     "model = \"biped9\": must be one of compass, curved, flat, kneed or simplest");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": 3})"), "model = 3: must be one of");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "tolerence": 1})"),
                     "tolerence: not a known field");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "params": {"beta": 1}})"),
                     "params.beta = 1: must be a parameter of model simplest (accepted: gamma)");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "params": {"gamma": "steep"}})"),
                     "params.gamma = \"steep\": must be a finite number");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "compass", "params": {"beta": -1}})"),
                     "params.beta = -1: must be a number in [0, inf) (compass: leg mass");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "compass", "params": {"a": 1}})"),
                     "params.a = 1: must be a number in [0, 0.99] (compass:");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "params": {"gamma": 1e999}})"),
                     "malformed JSON: number overflow parsing '1e999'");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "newton": {"max_iterations": 1e12}})"),
                     "newton.max_iterations = 1000000000000: must be an integer in [1, 1000]");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "newton": {"max_iterations": 99999999999}})"),
                     "newton.max_iterations = 99999999999: must be an integer in [1, 1000]");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "guess": {"state": [0.2, 0.4]}})"),
                     "guess.state = [0.2,0.4]: must be an array of 4 numbers (theta_st, phi, "
                     "theta_st_dot, phi_dot)");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "guess": {"period": -3}})"),
                     "guess.period = -3: must be a number > 0");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "integrator": {"rel_tol": 0}})"),
                     "integrator.rel_tol = 0: must be a number in [1e-15, 1)");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "newton": {"max_iterations": 2.5}})"),
                     "newton.max_iterations = 2.5: must be an integer in [1, 1000]");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest"})", {{"gamma", 2.0}}),
                     "--set gamma = 2: must be a number in");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest"})", {{"slope", 0.01}}),
                     "--set slope = 0.01: must be a parameter of model simplest");
  // Every message about the file's own fields starts with the file name, once.
  const std::string m = error_of(R"({"model": "compass", "params": {"beta": -1}})");
  EXPECT_EQ(m.rfind("test.json: ", 0), 0u);
  EXPECT_EQ(m.find("test.json", 1), std::string::npos) << m;
  // An integral number is an integer (1e2 = 100).
  EXPECT_EQ(parse_problem(R"({"model": "simplest", "newton": {"max_iterations": 1e2}})", "t", registry())
                .newton.max_iterations,
            100);
}

TEST(ProblemFile, MissingFile) {
  try {
    load_problem_file("/nonexistent/problem.json", registry());
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_MESSAGE_HAS(std::string(e.what()), "/nonexistent/problem.json: cannot open");
  }
}

}  // namespace
}  // namespace gaitcycle::testing
