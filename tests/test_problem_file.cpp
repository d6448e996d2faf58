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
  EXPECT_MESSAGE_HAS(error_of("{\"model\": \"simplest\""), "malformed JSON");
  EXPECT_MESSAGE_HAS(error_of("[1, 2]"), "must be a JSON object");
  EXPECT_MESSAGE_HAS(error_of("{}"), "'model' is missing");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "biped9"})"), "unknown model 'biped9'");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "biped9"})"), "compass, curved, flat, kneed, simplest");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": 3})"), "'model' = 3: must be a string");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "tolerence": 1})"),
                     "'tolerence' is not a known field");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "params": {"beta": 1}})"),
                     "unknown parameter 'beta' for model 'simplest' (accepted: gamma)");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "params": {"gamma": "steep"}})"),
                     "'params.gamma' = \"steep\": must be a number");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "compass", "params": {"beta": -1}})"),
                     "parameter 'beta' of model 'compass' = -1 is out of range: accepted [0, inf)");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "compass", "params": {"a": 1}})"),
                     "'a' of model 'compass' = 1 is out of range: accepted [0, 1)");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "params": {"gamma": 1e999}})"),
                     "malformed JSON: [json.exception.out_of_range.406] number overflow");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "newton": {"max_iterations": 1e12}})"),
                     "'newton.max_iterations' = 1000000000000.0: must be an integer");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "newton": {"max_iterations": 99999999999}})"),
                     "must be an integer");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "guess": {"state": [0.2, 0.4]}})"),
                     "'guess.state' = [0.2,0.4]: must be an array of 4 numbers");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "guess": {"period": -3}})"),
                     "'guess.period' = -3: must be > 0");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "integrator": {"rel_tol": 0}})"),
                     "integrator option 'rel_tol' = 0: must be a finite number > 0");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest", "newton": {"max_iterations": 2.5}})"),
                     "'newton.max_iterations' = 2.5: must be an integer");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest"})", {{"gamma", 2.0}}),
                     "'gamma' of model 'simplest' = 2 is out of range");
  EXPECT_MESSAGE_HAS(error_of(R"({"model": "simplest"})", {{"slope", 0.01}}),
                     "unknown parameter 'slope'");
  // Every message starts with the file name.
  EXPECT_EQ(error_of(R"({"model": "compass", "params": {"beta": -1}})").rfind("test.json: ", 0), 0u);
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
