// Every bad input answered: a table of hostile problem files, flags, paths and outputs,
// each with the exit code the README promises and a fragment of the one line that
// explains it. Every answer is one line on stderr, bounded in length (a 10 MB value is
// echoed in about 80 characters), with nothing on stdout.

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace gaitcycle::testing {
namespace {

// What the case needs on disk at {file}: nothing, a file with `content`, a FIFO or a folder.
enum class Setup { kNone, kFile, kFifo, kDirectory };

struct BadInput {
  std::string name;      // the test's name
  Setup setup;           // what {file} is
  std::function<std::string()> content;  // the file's content (kFile), made when needed
  std::string args;      // the command line; {file}, {dir}, {out} (an output path of the
                         // case's own, never written) and {p} (simplest.json) substituted
  int exit_code;         // 1: no gait, 2: invalid input
  std::string fragment;  // part of the one stderr line
};

const std::string kGuess = R"("guess": {"state": [0.2, 0.4, -0.2, -0.016], "period": 3.9})";

std::string with_guess(const std::string& more) {
  return "{\"model\": \"simplest\", " + kGuess + (more.empty() ? "" : ", " + more) + "}";
}

std::string nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

std::string repeated(const std::string& item, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i ? "," : "") + item;
  return out;
}

// The content is made by `make` when the case runs (each test runs in its own process:
// a table holding tens of megabytes would be built by every one of them).
BadInput file_case(std::string name, std::function<std::string()> make, std::string command, int code,
                   std::string fragment) {
  return {std::move(name), Setup::kFile, std::move(make), command + " {file}", code, std::move(fragment)};
}
BadInput file_case(std::string name, const char* content, std::string command, int code, std::string fragment) {
  const std::string text = content;
  return file_case(std::move(name), [text] { return text; }, std::move(command), code, std::move(fragment));
}
BadInput file_case(std::string name, const std::string& content, std::string command, int code,
                   std::string fragment) {
  return file_case(std::move(name), content.c_str(), std::move(command), code, std::move(fragment));
}

BadInput flag_case(std::string name, std::string args, int code, std::string fragment) {
  return {std::move(name), Setup::kNone, nullptr, std::move(args), code, std::move(fragment)};
}

const std::vector<BadInput>& cases() {
  static const std::vector<BadInput> table = [] {
    std::vector<BadInput> t;
    const auto ten_mb = [] { return std::string(10 << 20, 'x'); };
    // --- problem files: crashes and unbounded messages -------------------------------
    t.push_back(file_case("DeepStateIsDescribedNotDumped",
                          [] { return "{\"model\": \"simplest\", \"guess\": {\"state\": " + nested(100000) + "}}"; },
                          "find", 2, "guess.state = [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[... (an array of 1 element)"));
    t.push_back(file_case("DeepDescription",
                          [] { return "{\"description\": " + nested(100000) + ", \"model\": \"simplest\"}"; }, "find", 2,
                          "description = [[[["));
    t.push_back(file_case("DeepParams", [] { return "{\"model\": \"simplest\", \"params\": " + nested(100000) + "}"; },
                          "find", 2, "params = [[[["));
    t.push_back(file_case("TenMegabyteModelName", [=] { return "{\"model\": \"" + ten_mb() + "\"}"; }, "find", 2,
                          "...\" (10485760 characters): must be one of compass, curved, flat, kneed or simplest"));
    t.push_back(file_case("MillionElementState",
                          [] { return "{\"model\": \"simplest\", \"guess\": {\"state\": [" + repeated("0.1", 1000000) + "]}}"; },
                          "find", 2, "(an array of 1000000 elements): must be an array of 4 numbers"));
    t.push_back(file_case("TenMegabyteKey", [=] { return "{\"model\": \"simplest\", \"" + ten_mb() + "\": 1}"; }, "find", 2,
                          "(10485760 characters): not a known field"));
    t.push_back(file_case("ControlCharacterInValue", "{\"model\": \"sim\\nplest\"}", "find", 2,
                          "model = \"sim\\nplest\": must be one of"));
    // --- problem files: values that hung the integrator ------------------------------
    t.push_back(file_case("AbsTolBelowDoubleRounding", with_guess(R"("integrator": {"abs_tol": 1e-25})"),
                          "simulate", 2, "integrator.abs_tol = 1e-25: must be a number in [1e-15, 1)"));
    t.push_back(file_case("RelTolBelowDoubleRounding", with_guess(R"("integrator": {"rel_tol": 1e-30})"),
                          "simulate", 2, "integrator.rel_tol = 1e-30: must be a number in [1e-15, 1)"));
    t.push_back(file_case("OutputDtBelowResolution", with_guess(R"("integrator": {"output_dt": 1e-12})"),
                          "simulate", 2, "integrator.output_dt = 1e-12: must be a number >= 0"));
    t.push_back(file_case("ZeroMaxSteps", with_guess(R"("integrator": {"max_steps": 0})"), "simulate", 2,
                          "integrator.max_steps = 0: must be an integer in [1, 100000000]"));
    t.push_back(file_case("LegMassAtTheHip", R"({"model": "compass", "params": {"a": 0.9999999}})", "find", 2,
                          "params.a = 0.9999999: must be a number in [0, 0.99] (compass: foot"));
    t.push_back(file_case("SearchStartsBeyondLimit", R"({"model": "simplest", "search": {"starts": 100000}})",
                          "find", 2, "search.starts = 100000: must be an integer in [1, 10000]"));
    t.push_back(file_case("GlobalEvaluationsBeyondLimit",
                          R"({"model": "simplest", "search": {"algorithm": "crs2", "global_evaluations": 1e9}})",
                          "find", 2, "search.global_evaluations = 1000000000: must be an integer in [1, 1000000]"));
    t.push_back(file_case("ZeroSearchTime", R"({"model": "simplest", "search": {"max_seconds": 0}})", "find", 2,
                          "search.max_seconds = 0: must be a number > 0"));
    t.push_back(file_case("NewtonToleranceBelowRounding", with_guess(R"("newton": {"tolerance": 1e-20})"),
                          "find", 2, "newton.tolerance = 1e-20: must be a number in [1e-15, 1)"));
    // --- problem files: wrong exit codes before ----------------------------------------
    t.push_back(file_case("LinearSolverIpoptCannotLoad", with_guess(R"("ipopt": {"linear_solver": "ma27"})"),
                          "find", 2, "ipopt.linear_solver = \"ma27\": must be an option and value Ipopt can use"));
    t.push_back(file_case("MinPhaseDurationAboveMax",
                          with_guess(R"("shooting": {"min_phase_duration": 2, "max_phase_duration": 1})"), "find",
                          2, "shooting.min_phase_duration = 2: must be <= shooting.max_phase_duration (1)"));
    t.push_back(file_case("MinPhaseDurationAboveMaxPhaseTime",
                          with_guess(R"("shooting": {"min_phase_duration": 40})"), "find", 2,
                          "shooting.min_phase_duration = 40: must be < integrator.max_phase_time (30)"));
    t.push_back(file_case("NegativeReferencePeriod", with_guess(R"("shooting": {"reference": {"period": -1}})"),
                          "find", 2, "shooting.reference.period = -1: must be a number > 0"));
    t.push_back(file_case("IpoptIntegerBeyond32Bits", with_guess(R"("ipopt": {"max_iter": 4294967296})"), "find", 2,
                          "ipopt.max_iter = 4294967296: must be an integer in [-2147483648, 2147483647]"));
    t.push_back(file_case("UnknownIpoptOption", with_guess(R"("ipopt": {"tolerance": 1e-9})"), "find", 2,
                          "ipopt.tolerance = 1e-09: must be an option and value Ipopt accepts"));
    t.push_back(file_case("IpoptValueOfWrongType", with_guess(R"("ipopt": {"print_level": "five"})"), "find", 2,
                          "ipopt.print_level = \"five\": must be an option and value Ipopt accepts"));
    t.push_back(file_case("IpoptValueAnArray", with_guess(R"("ipopt": {"tol": [1]})"), "find", 2,
                          "ipopt.tol = [1]: must be an integer, a number or a string"));
    t.push_back(file_case("Unsigned64ReportedAsItself",
                          with_guess(R"("newton": {"max_iterations": 18446744073709551615})"), "find", 2,
                          "newton.max_iterations = 18446744073709551615: must be an integer in [1, 1000]"));
    // --- problem files: silently ignored before ----------------------------------------
    t.push_back(file_case("DuplicateKey", R"({"model": "simplest", "model": "compass"})", "find", 2,
                          "model: given twice (each field at most once"));
    t.push_back(file_case("NestedDuplicateKey", with_guess(R"("shooting": {"reference": {"period": 3, "period": 4}})"),
                          "find", 2, "shooting.reference.period: given twice"));
    // --- problem files: types, ranges, relations ---------------------------------------
    t.push_back(file_case("ModelNotAString", R"({"model": 5})", "find", 2, ": model = 5: must be one of"));
    t.push_back(file_case("UnknownModel", R"({"model": "hexapod"})", "find", 2, "model = \"hexapod\""));
    t.push_back(file_case("MissingModel", R"({"params": {}})", "find", 2, "model: missing"));
    t.push_back(file_case("UnknownField", R"({"model": "simplest", "tolerence": 1})", "find", 2,
                          "tolerence: not a known field"));
    t.push_back(file_case("ParameterNotANumber", R"({"model": "simplest", "params": {"gamma": "steep"}})", "find",
                          2, "params.gamma = \"steep\": must be a finite number"));
    t.push_back(file_case("UnknownParameter", R"({"model": "simplest", "params": {"beta": 1}})", "find", 2,
                          "params.beta = 1: must be a parameter of model simplest (accepted: gamma)"));
    t.push_back(file_case("StateElementNotANumber", R"({"model": "simplest", "guess": {"state": [0.2, 0.4, "x", 0]}})",
                          "find", 2, "guess.state[2] = \"x\": must be a finite number"));
    t.push_back(file_case("TrailingComma", R"({"model": "simplest",})", "find", 2, "malformed JSON at line 1"));
    t.push_back(file_case("EmptyFile", "", "find", 2, "malformed JSON at line 1, column 1"));
    t.push_back(file_case("NumberBeyondDouble", R"({"model": "simplest", "params": {"gamma": 1e999}})", "find", 2,
                          "malformed JSON: number overflow"));
    t.push_back(file_case("DocumentNotAnObject", "[1, 2]", "find", 2, "the file = [1,2]: must be a JSON object"));
    t.push_back(file_case("SearchLowerWithoutUpper", R"({"model": "simplest", "search": {"lower": [0, 0, 0, 0]}})",
                          "find", 2, "search.upper: missing"));
    t.push_back(file_case("SearchBoxUpsideDown",
                          R"({"model": "simplest", "search": {"lower": [1, 0, 0, 0], "upper": [0, 1, 1, 1]}})", "find",
                          2, "search.lower[0] = 1: must be < search.upper[0] (0)"));
    t.push_back(file_case("ContinuationWithoutFrom", with_guess(R"("continuation": {"param": "gamma", "to": 0.01})"),
                          "continue", 2, "continuation.from: missing"));
    t.push_back(file_case("ContinuationUnknownParameter",
                          with_guess(R"("continuation": {"param": "slope", "from": 0.009, "to": 0.01})"), "continue", 2,
                          "continuation.param = \"slope\": must be one of gamma"));
    t.push_back(file_case("ContinuationStepsOutOfOrder",
                          with_guess(R"("continuation": {"param": "gamma", "from": 0.009, "to": 0.01, "min_step": 0.1, "max_step": 0.01})"),
                          "continue", 2, "continuation.min_step = 0.1: must be <= continuation.max_step (0.01)"));
    t.push_back(file_case("ContinuationFromOutOfRange",
                          with_guess(R"("continuation": {"param": "gamma", "from": 2, "to": 0.01})"), "continue", 2,
                          "continuation.from = 2: must be a number in [-0.78"));
    t.push_back(file_case("FileCascadeNamedAsTheFilesField",
                          with_guess(R"("continuation": {"param": "gamma", "from": 0.009, "to": 0.01, "cycle_steps": 2, "cascade": 1})"),
                          "continue", 2, ": continuation.cascade = 1: must be >= continuation.cycle_steps (2)"));
    t.push_back(file_case("IvpWithoutEvents", R"({"model": "simplest", "ivp": {"events": 0}})", "find", 2,
                          "ivp.events = 0: must be an integer in [1, 100000]"));
    t.push_back(file_case("FlagStepAboveFilesMaxStep",
                          with_guess(R"("continuation": {"param": "gamma", "from": 0.009, "to": 0.01, "max_step": 0.01})"),
                          "continue --step 0.05", 2, "--step = 0.05: must be <= continuation.max_step of "));
    t.push_back(file_case("FlagCycleStepsAboveFilesCascade",
                          with_guess(R"("continuation": {"param": "gamma", "from": 0.009, "to": 0.01, "cascade": 2})"),
                          "continue --cycle-steps 4", 2, "--cycle-steps = 4: must be <= continuation.cascade of "));
    // --- paths ---------------------------------------------------------------------------
    t.push_back(flag_case("MissingFile", "find {dir}/no_such_problem.json", 2,
                          "no_such_problem.json: cannot open this problem file (No such file or directory)"));
    t.push_back({"DirectoryAsProblem", Setup::kDirectory, nullptr, "find {file}", 2, ": is a directory, not a problem file"});
    t.push_back({"FifoAsProblem", Setup::kFifo, nullptr, "find {file}", 2, ": is a named pipe (FIFO), not a regular file"});
    t.push_back(flag_case("DeviceAsProblem", "find /dev/null", 2, "/dev/null: is not a regular file"));
    t.push_back(file_case("FileBeyond16MiB", [] { return std::string(17 << 20, ' '); }, "find", 2,
                          ": is 17825792 bytes: a problem file is at most 16 MiB"));
    // --- flags ---------------------------------------------------------------------------
    const std::string c = "continue {p} --param gamma --from 0.009 --to 0.0095";
    t.push_back(flag_case("ZeroStep", c + " --step 0", 2, "--step = 0: must be a number > 0"));
    t.push_back(flag_case("NegativeStep", c + " --step -0.001", 2, "--step = -0.001: must be a number > 0"));
    t.push_back(flag_case("NanStep", c + " --step nan", 2, "--step = \"nan\": must be a number > 0"));
    t.push_back(flag_case("NegativeMaxStep", c + " --max-step -1", 2, "--max-step = -1: must be a number > 0"));
    t.push_back(flag_case("MinStepAboveMaxStep", c + " --min-step 0.1 --max-step 0.01", 2,
                          "--min-step = 0.1: must be <= --max-step (0.01)"));
    t.push_back(flag_case("NanFrom", "continue {p} --param gamma --from nan --to 0.01", 2,
                          "--from = \"nan\": must be a finite number"));
    t.push_back(flag_case("FromEqualsTo", "continue {p} --param gamma --from 0.01 --to 0.01", 2,
                          "--to = 0.01: must be different from --from (0.01)"));
    t.push_back(flag_case("ZeroCycleSteps", c + " --cycle-steps 0", 2, "--cycle-steps = 0: must be an integer in [1, 64]"));
    t.push_back(flag_case("CascadeBelowCycleSteps", c + " --cycle-steps 2 --cascade 1", 2,
                          "--cascade = 1: must be >= --cycle-steps (2)"));
    t.push_back(flag_case("UnknownParamFlag", "continue {p} --param beta --from 0 --to 1", 2,
                          "--param = \"beta\": must be one of gamma"));
    t.push_back(flag_case("NegativeSegments", "find {p} --segments -1", 2, "--segments = -1: must be an integer in [1, 1000]"));
    // CLI11 would take the next argument as the value of an empty `--flag=`.
    t.push_back(flag_case("EmptyValueAfterEquals", "find {p} --segments= --json", 2, "--segments = \"\": must be a value after '='"));
    t.push_back(flag_case("EmptyStateAfterEquals", "find {p} --state= --solver newton", 2, "--state = \"\": must be a value after '='"));
    t.push_back(flag_case("SeedBeyond32Bits", "find {p} --all --seed 4294967296", 2,
                          "--seed = 4294967296: must be an integer in [0, 4294967295]"));
    t.push_back(flag_case("EmptyState", "find {p} --state ''", 2, "--state = \"\": must be 4 comma-separated finite numbers"));
    t.push_back(flag_case("TrailingCommaInState", "find {p} --state 0.2,0.4,-0.2,-0.016,", 2, "(component 4 is empty)"));
    t.push_back(flag_case("StateComponentOverflows", "find {p} --state 1e400,0.4,-0.2,-0.016", 2,
                          "--state component 0 = 1e400: must be a finite number"));
    t.push_back(flag_case("HugeSimulateSteps", "simulate {p} --steps 1e9", 2,
                          "--steps = 1e9: must be an integer in [1, 100000]"));
    t.push_back(flag_case("FlagGivenTwice", "simulate {p} --steps 3 --steps 4", 2, "--steps: given 2 times: must be given at most once"));
    t.push_back(flag_case("SetOutOfRange", "find {p} --set gamma=3", 2, "--set gamma = 3: must be a number in"));
    t.push_back(flag_case("SetGivenTwice", "find {p} --set gamma=0.01 --set gamma=0.02", 2, "--set gamma: given twice"));
    t.push_back(flag_case("ZeroPeriod", "find {p} --period 0", 2, "--period = 0: must be a number > 0"));
    t.push_back(flag_case("CycleStepsBeyond64", "find {p} --cycle-steps 65", 2, "--cycle-steps = 65: must be an integer in [1, 64]"));
    t.push_back(flag_case("LongFlagValueIsCut", "find {p} --solver " + std::string(100000, 'z'), 2,
                          "...\" (100000 characters): must be one of ipopt or newton"));
    // --- outputs ---------------------------------------------------------------------------
    t.push_back(flag_case("OutIntoMissingFolder", "simulate {p} --out /no/such/dir/walk.csv", 2,
                          "--out = \"/no/such/dir/walk.csv\": its folder \"/no/such/dir\" does not exist"));
    t.push_back(flag_case("OutWithUnknownExtension", "simulate {p} --out {dir}/walk.txt", 2,
                          "extension \".txt\": must end in .json (the --json object) or .csv (the table)"));
    t.push_back(flag_case("OutEmpty", "continue {p} --param gamma --from 0.009 --to 0.01 --out ''", 2,
                          "--out = \"\": no extension"));
    t.push_back({"OutIsADirectory", Setup::kDirectory, nullptr, "simulate {p} --out {file}", 2, ": is a directory: give a file name"});
    t.push_back({"OutIsAFifo", Setup::kFifo, nullptr, "simulate {p} --out {file}", 2, ": exists and is not a regular file"});
    // --- no gait -----------------------------------------------------------------------------
    // --- basin, basin-merge and plot: the same validator, the same style -------------------
    const std::string grid2 = " --grid theta_st_dot=-0.3:-0.1:10";
    const std::string b = "basin {p} --out {out}.csv";
    t.push_back(flag_case("BasinOneGrid", b + " --grid theta_st=0.1:0.2:10", 2,
                          "--grid: given 1 time(s): must be given exactly twice"));
    t.push_back(flag_case("BasinGridOfADependentCoordinate", b + " --grid phi=0.1:0.5:10" + grid2, 2,
                          "--grid = \"phi=0.1:0.5:10\": phi is fixed by the section"));
    t.push_back(flag_case("BasinGridUpsideDown", b + " --grid theta_st=0.3:0.1:10" + grid2, 2,
                          "--grid theta_st HI = 0.1: must be a number > 0.3"));
    t.push_back(flag_case("BasinGridTooFine", b + " --grid theta_st=0.1:0.3:1e9" + grid2, 2,
                          "--grid theta_st N = 1e9: must be an integer in [1, 10000]"));
    t.push_back(flag_case("BasinShardOutOfRange", b + " --grid theta_st=0.1:0.3:10" + grid2 + " --shard 3/3", 2,
                          "--shard I = 3: must be an integer in [0, 2]"));
    t.push_back(flag_case("BasinThreadsBeyond32Bits", b + " --grid theta_st=0.1:0.3:10" + grid2 + " --threads 4294967297",
                          2, "--threads = 4294967297: must be an integer in [1, 1024]"));
    t.push_back(flag_case("BasinFixNotANumber", b + " --grid theta_st=0.1:0.3:10" + grid2 + " --fix phi_dot=nan", 2,
                          "--fix phi_dot = \"nan\": must be a finite number"));
    t.push_back(flag_case("BasinOutNotATable", "basin {p} --grid theta_st=0.1:0.3:10" + grid2 + " --out {out}.json",
                          2, "the basin is a table: must end in .csv"));
    t.push_back({"BasinMergePartIsAFifo", Setup::kFifo, nullptr, "basin-merge {file} --out {out}.csv", 2,
                 ": is a named pipe (FIFO), not a regular file"});
    t.push_back(flag_case("PlotUnknownKind", "plot gait {p} --out {out}.png", 2,
                          "plot KIND = \"gait\": must be one of angles, phase, multipliers, branch, walk or basin"));
    t.push_back(flag_case("PlotZeroSteps", "plot walk {p} --steps 0 --out {out}.png", 2,
                          "--steps = 0: must be an integer in [1, 200]"));
    t.push_back(flag_case("PlotUnknownSolver", "plot angles {p} --solver bfgs --out {out}.png", 2,
                          "--solver = \"bfgs\": must be one of ipopt or newton"));
    t.push_back({"PlotInputIsAFifo", Setup::kFifo, nullptr, "plot angles {file} --out {out}.png", 2,
                 ": is a named pipe (FIFO), not a regular file"});
    t.push_back(file_case("PlotFolderIsAFile", "not a folder", "find {p} --plot", 2, ": not a folder"));
    // --- pictures of others' files (issue 21: names reach gnuplot scripts) --------------------
    const auto branch = [](const std::string& model, const std::string& parameter, const std::string& state,
                           const std::string& points) {
      const std::string point = R"({"parameter": 0.009, "fixed_point": [0.2, 0.4, -0.2, -0.016], "period": 3.9,
          "step_periods": [3.9], "eigenvalues": [[0.5, 0], [0.1, 0], [0, 0], [0, 0]],
          "max_abs_eigenvalue": 0.5, "stable": true})";
      return R"({"model": ")" + model + R"(", "params": {"gamma": 0.009}, "parameter": ")" + parameter +
             R"(", "state_names": [")" + state + R"(", "phi", "theta_st_dot", "phi_dot"], "branches": [
             {"cycle_steps": 1, "status": "start_failed", "bifurcations": [], "points": [)" +
             (points.empty() ? "" : point) + "]}]}";
    };
    t.push_back(file_case("PlotBranchModelWithANewline", branch("simplest\\nsystem('touch PWNED')", "gamma", "theta_st", "p"),
                          "plot branch --out {out}.png", 2, ": model: \"simplest\\nsystem('touch PWNED')\" is not a model gaitcycle knows"));
    t.push_back(file_case("PlotBranchParameterWithANewline", branch("simplest", "gamma\\nsystem('x')", "theta_st", "p"),
                          "plot multipliers --out {out}.png", 2, ": parameter: \"gamma\\nsystem('x')\" is not a parameter of simplest"));
    t.push_back(file_case("PlotBranchStateWithANewline", branch("simplest", "gamma", "theta_st\\nsystem('x')", "p"),
                          "plot branch --out {out}.png", 2, ": state_names[0]: \"theta_st\\nsystem('x')\" is not simplest's state \"theta_st\""));
    t.push_back(file_case("PlotBranchOfNoPoints", branch("simplest", "gamma", "theta_st", ""),
                          "plot branch --out {out}.png", 2, ": branches: no points to draw: every branch is empty (its status: \"start_failed\")"));
    t.push_back(flag_case("PlotOutNameWithANewline", "plot angles {p} --out '{out}\nsystem(1).png'", 2,
                          "the file name has a control character or bytes that are not UTF-8"));
    // --- more values ------------------------------------------------------------------------
    t.push_back(file_case("DenormalIsANumberNotANonFinite", with_guess(R"("integrator": {"abs_tol": 1e-320})"),
                          "simulate", 2, "integrator.abs_tol = 1e-320: must be a number in [1e-15, 1)"));
    t.push_back(flag_case("NegativeSimulateSteps", "simulate {p} --steps -5", 2,
                          "--steps = -5: must be an integer in [1, 100000]"));
    t.push_back(flag_case("FractionalSimulateSteps", "simulate {p} --steps 2.5", 2,
                          "--steps = 2.5: must be an integer in [1, 100000]"));
    t.push_back(flag_case("UnknownFlag", "find {p} --tolerance 1e-9", 2,
                          "--tolerance: not a flag of this command"));
    t.push_back(file_case("LegMassAtTheHipOfTheFlatFeet", R"({"model": "flat", "params": {"a": 1}})", "find", 2,
                          "params.a = 1: must be a number in [0, 0.99]"));
    t.push_back(file_case("SlopeBeyondAQuarterTurn", R"({"model": "simplest", "params": {"gamma": 1}})", "find", 2,
                          "params.gamma = 1: must be a number in [-0.78"));
    t.push_back(flag_case("FallingGuessIpopt", "find {p} --state 0.2,0.4,-2,0", 1,
                          "ipopt guess_failed: the guess falls (its step does not complete)"));
    t.push_back(flag_case("FallingGuessNewton", "find {p} --state 0.2,0.4,-2,0 --solver newton", 1,
                          "newton guess_failed: the guess falls (its step does not complete)"));
    // --- limits that hold, and flags that are not ignored (issue 21) ---------------------
    // A deadline past the steady clock's int64 nanoseconds would wrap and stop every solve.
    t.push_back(file_case("IpoptTimeBeyondTheClock", with_guess(R"("ipopt": {"max_cpu_time": 9.3e9})"), "find", 2,
                          "ipopt.max_cpu_time = 9300000000: must be a number in (0, 1000000000]"));
    // A step given alone moves the defaults around it; it must still be one that can be taken.
    // (0.0078125 and 0.01171875 are binary fractions: their range 0.00390625 is exact.)
    const std::string range = "continue {p} --param gamma --from 0.0078125 --to 0.01171875";
    t.push_back(flag_case("StepBeyondTheRange", range + " --step 1e308", 2,
                          "--step = 1e+308: must be <= 0.00390625 (the whole range from 0.0078125 to 0.01171875)"));
    t.push_back(flag_case("MinStepBeyondTheRange", range + " --min-step 0.5", 2,
                          "--min-step = 0.5: must be <= 0.00390625 (the whole range"));
    t.push_back(flag_case("MaxStepBelowRounding", range + " --max-step 1e-300", 2,
                          "--max-step = 1e-300: must be >= 4.163336342344337e-17 (16 ulp of gamma = 0.01171875"));
    t.push_back(file_case("FileStepBelowRounding",
                          with_guess(R"("continuation": {"param": "gamma", "from": 0.009, "to": 0.01, "step": 1e-300})"),
                          "continue", 2, ": continuation.step = 1e-300: must be >= "));
    t.push_back(flag_case("FindAllWithState", "find {p} --all --state 0.2,0.4,-0.2,-0.016", 2,
                          "--state = \"0.2,0.4,-0.2,-0.016\": --all searches the problem's region and starts from "
                          "no state"));
    t.push_back(flag_case("FindEmptyPlotFolder", "find {p} --plot ''", 2,
                          "--plot = \"\": must be a folder's path (made if missing), not empty"));
    t.push_back(flag_case("ContinueEmptyPlotFolder", "continue {p} --param gamma --from 0.009 --to 0.0095 --plot ''", 2,
                          "--plot = \"\": must be a folder's path (made if missing), not empty"));
    // --- basin-merge and plot basin: corrupt parts and files, names for gnuplot ----------
    // A whole 2 x 2 grid as a part of one (shard 0/1), rows as `basin` writes them; each
    // case below breaks one thing, and its fragment names that thing.
    const std::string head =
        "# gaitcycle basin\n# model: simplest\n# params: gamma = 0.0089999999999999993\n"
        "# fixed_point: 0.20031090054706141, -0.19983247300881807\n"
        "# grid: theta_st 0.15:0.25:2 (varies fastest), theta_st_dot -0.3:-0.1:2; start states on the "
        "section, the rest at the fixed point\n# walks: at most 30 steps; converged: max-norm distance\n"
        "# points: 4\n";
    const std::string columns = "theta_st,theta_st_dot,outcome,steps,distance\n";
    const std::string r0 = "0.14999999999999999,-0.29999999999999999,fell_forward,0,0.10062180109412283\n";
    const std::string r1 = "0.25,-0.29999999999999999,fell_backward,1,0.10000000000000001\n";
    const std::string r2 = "0.14999999999999999,-0.10000000000000001,converged,12,9.9999999999999995e-07\n";
    const std::string r3 = "0.25,-0.10000000000000001,walking,30,0.001\n";
    const auto part = [=](const std::string& rows) { return head + "# shard: 0/1\n" + columns + rows; };
    const std::string merge = "basin-merge --out {out}.csv";
    t.push_back(file_case("BasinMergeTornLastRow", part(r0 + r1 + r2 + "0.25,-0.10000000000000001,walk"), merge, 2,
                          "line 13: row \"0.25,-0.10000000000000001,walk\" has no line end: the file was cut short"));
    t.push_back(file_case("BasinMergeTornLastNumber", part(r0 + r1 + r2 + "0.25,-0.10000000000000001,walking,30,0.00"),
                          merge, 2, "line 13: row \"0.25,-0.10000000000000001,walking,30,0.00\" has no line end"));
    t.push_back(file_case("BasinMergeGarbageRow", part(r0 + "hello, world\n" + r2 + r3), merge, 2,
                          "line 11: row \"hello, world\": 2 field(s); accepted: 5 (theta_st,theta_st_dot,outcome,steps,distance)"));
    t.push_back(file_case("BasinMergeEmptyRow", part(r0 + "\n" + r2 + r3), merge, 2,
                          "line 11: row \"\": 1 field(s); accepted: 5"));
    t.push_back(file_case("BasinMergeNanCoordinate", part(r0 + "nan,-0.29999999999999999,fell_backward,1,0.1\n" + r2 + r3),
                          merge, 2, "line 11: row \"nan,-0.29999999999999999,fell_backward,1,0.1\": not grid point 1: "
                                    "accepted: theta_st 0.25, theta_st_dot -0.29999999999999999"));
    t.push_back(file_case("BasinMergeNanDistance", part(r0 + "0.25,-0.29999999999999999,fell_backward,1,nan\n" + r2 + r3),
                          merge, 2, "line 11: row \"0.25,-0.29999999999999999,fell_backward,1,nan\": distance \"nan\" for "
                                    "fell_backward; accepted: a finite number >= 0 in %.17g form"));
    t.push_back(file_case("BasinMergeRowsSwapped", part(r1 + r0 + r2 + r3), merge, 2,
                          "line 10: row \"0.25,-0.29999999999999999,fell_backward,1,0.10000000000000001\": not grid point 0"));
    t.push_back(file_case("BasinMergeRowRepeated", part(r0 + r0 + r2 + r3), merge, 2, "line 11: row \"0.14999999999999999,"));
    t.push_back(file_case("BasinMergeUnknownOutcome", part(r0 + "0.25,-0.29999999999999999,flew,1,0.1\n" + r2 + r3), merge, 2,
                          "line 11: row \"0.25,-0.29999999999999999,flew,1,0.1\": outcome \"flew\"; accepted: converged, "
                          "fell_forward, fell_backward, no_heel_strike, walking, off_section, integration_failed"));
    t.push_back(file_case("BasinMergeStepsBeyondK", part(r0 + r1 + r2 + "0.25,-0.10000000000000001,walking,31,0.001\n"),
                          merge, 2, "line 13: row \"0.25,-0.10000000000000001,walking,31,0.001\": steps \"31\" for walking; "
                                    "accepted: 30"));
    t.push_back(file_case("BasinMergeStepsNotAnInteger", part(r0 + "0.25,-0.29999999999999999,fell_backward,+1,0.1\n" + r2 + r3),
                          merge, 2, "steps \"+1\" for fell_backward; accepted: an integer in [0, 29]"));
    t.push_back(file_case("BasinMergeDistanceNotExact", part(r0 + "0.25,-0.29999999999999999,fell_backward,1,0.1\n" + r2 + r3),
                          merge, 2, "line 11: row \"0.25,-0.29999999999999999,fell_backward,1,0.1\": distance \"0.1\""));
    t.push_back(file_case("BasinMergeExtraRow", part(r0 + r1 + r2 + r3 + r3), merge, 2, "more lines than its 4 rows"));
    t.push_back(file_case("BasinMergeNoGridLine", "# gaitcycle basin\n# points: 4\n# shard: 0/1\n" + columns + r0, merge, 2,
                          "no '# grid:' line: not a gaitcycle basin file"));
    t.push_back(file_case("BasinMergePointsDisagreeWithGrid",
                          [=] {
                            std::string text = part(r0 + r1 + r2 + r3);
                            text.replace(text.find("# points: 4"), 11, "# points: 5");
                            return text;
                          },
                          merge, 2, "'# points: 5' but the grid has 2 x 2 = 4"));
    const std::string plot = "plot basin --out {out}.png";
    t.push_back(file_case("PlotBasinOfOneShard", head + "# shard: 1/3\n" + columns + r1, plot, 2,
                          ":8: # shard: \"1/3\": one part of a sharded basin; accepted: a whole run (join all the parts "
                          "with gaitcycle basin-merge)"));
    t.push_back(file_case("PlotBasinRowsRepeated", head + columns + r0 + r1 + r2 + r3 + r0 + r1 + r2 + r3, plot, 2,
                          ":7: '# points: 4' but the file has 8 cells (rows repeat)"));
    t.push_back(file_case("PlotBasinRowsRepeatedWithoutPointsLine",
                          columns + r0 + r1 + r2 + r3 + r0 + r1 + r2 + r3, plot, 2,
                          ":6: theta_st_dot -0.3 after -0.1: the grid's values repeat or turn back (rows repeat?)"));
    t.push_back(file_case("PlotBasinMissingRows", head + columns + r0 + r1, plot, 2,
                          ":7: '# points: 4' but the file has 2 cells and is not marked '# interrupted'"));
    t.push_back(file_case("PlotBasinUnknownModel", "# model: walker2000\n" + columns + r0 + r1 + r2 + r3, plot, 2,
                          ":1: # model: \"walker2000\": must be one of "));
    t.push_back(file_case("PlotBasinModelWithControlCharacter",
                          "# model: simplest\x1b[2J\n" + columns + r0 + r1 + r2 + r3, plot, 2,
                          ":1: \"# model: simplest\\x1b[2J\" holds a control character; accepted: printable text"));
    t.push_back(file_case("PlotBasinCoordinateNotAState",
                          "# model: simplest\ntheta_st,knee,outcome,steps,distance\n" + r0 + r1 + r2 + r3, plot, 2,
                          ":2: header coordinate 2 = \"knee\": must be a state of simplest: theta_st, phi, theta_st_dot or phi_dot"));
    t.push_back(file_case("PlotBasinCoordinateNotAName",
                          "theta_st,set output '/tmp/x',outcome,steps,distance\n" + r0 + r1 + r2 + r3, plot, 2,
                          ":1: header coordinate 2 = \"set output '/tmp/x'\": must be a name [A-Za-z_][A-Za-z0-9_]*"));
    // Found by fuzz_plot_input: a 600-character name was echoed whole by the grid's message.
    t.push_back(file_case("PlotBasinCoordinateNameTooLong",
                          "theta_st," + std::string(65, 'x') + ",outcome,steps,distance\n" + r0 + r1 + r2 + r3, plot, 2,
                          ":1: header coordinate 2 = \"xxxxxxxx"));
    t.push_back(file_case("PlotBasinCoordinateWithControlCharacter",
                          "theta_st,theta\rst_dot,outcome,steps,distance\n" + r0 + r1 + r2 + r3, plot, 2,
                          ":1: \"theta_st,theta\\rst_dot,outcome,steps,distance\" holds a control character"));
    t.push_back(file_case("PlotBasinParamsNotTheModels",
                          "# model: simplest\n# params: gamma = 0.009, system('rm') = 1\n" + columns + r0 + r1 + r2 + r3,
                          plot, 2, ":2: # params: name \"system('rm')\": must be a parameter of simplest: gamma"));
    t.push_back(file_case("PlotBasinParamsValueNotANumber",
                          "# model: simplest\n# params: gamma = 0.009'\n" + columns + r0 + r1 + r2 + r3, plot, 2,
                          ":2: # params: gamma = \"0.009'\": must be a finite number (NAME = VALUE, ...)"));
    t.push_back(file_case("PlotBasinParamsWithoutModelNotAName",
                          "# params: a b = 1\n" + columns + r0 + r1 + r2 + r3, plot, 2,
                          ":1: # params: name \"a b\": must be a name [A-Za-z_][A-Za-z0-9_]*"));
    return t;
  }();
  return table;
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

class BadInputs : public ::testing::TestWithParam<std::size_t> {};

TEST_P(BadInputs, AnsweredWithOneBoundedLine) {
  const BadInput& c = cases()[GetParam()];
  std::string path = temp_path(c.name);
  // FIFOs and folders are found by the extension-less name; outputs need one.
  if (c.args.find("--out {file}") != std::string::npos) path += c.setup == Setup::kFifo ? ".csv" : ".json";
  if (c.setup == Setup::kFile) std::ofstream(path, std::ios::binary) << c.content();
  if (c.setup == Setup::kFifo) {
    ASSERT_EQ(mkfifo(path.c_str(), 0600), 0);
  }
  if (c.setup == Setup::kDirectory) {
    ASSERT_EQ(mkdir(path.c_str(), 0700), 0);
  }
  std::string args = c.args;
  replace_all(args, "{file}", path);
  replace_all(args, "{dir}", ::testing::TempDir());
  const std::string out = temp_path(c.name + "_out");
  replace_all(args, "{out}", out);
  replace_all(args, "{p}", problem("simplest.json"));
  const CliRun r = run(args);
  if (c.setup == Setup::kDirectory)
    rmdir(path.c_str());
  else if (c.setup != Setup::kNone)
    std::remove(path.c_str());
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err.substr(0, 2000);
  EXPECT_NE(r.err.find(c.fragment), std::string::npos) << r.err.substr(0, 2000);
  // Bounded: the longest message (the file name, a field, an 80-character echo, the
  // accepted range and its reason) stays well under this.
  EXPECT_LT(r.err.size(), 500u) << r.err.substr(0, 2000);
  EXPECT_EQ(r.out, "");
  // Nothing written: no output and no temporary (".NAME_out.EXT.PID.XXXXXX.tmp").
  const std::string out_name = out.substr(out.find_last_of('/') + 1);
  if (DIR* dir = opendir(::testing::TempDir().c_str())) {
    while (const dirent* e = readdir(dir)) {
      const std::string f = e->d_name;
      EXPECT_FALSE(f.rfind(out_name, 0) == 0 || f.rfind("." + out_name, 0) == 0) << "left behind: " << f;
    }
    closedir(dir);
  }
}

INSTANTIATE_TEST_SUITE_P(Table, BadInputs, ::testing::Range<std::size_t>(0, cases().size()),
                         [](const ::testing::TestParamInfo<std::size_t>& info) { return cases()[info.param].name; });

TEST(BadInputs, TheTableHoldsAtLeastSixtyCases) { EXPECT_GE(cases().size(), 60u); }

}  // namespace
}  // namespace gaitcycle::testing
