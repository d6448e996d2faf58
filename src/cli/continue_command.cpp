// `gaitcycle continue`: the computation is continue_outcome.cpp's (shared with the Python
// bindings); this prints and writes it, and handles the signal and the pictures.

#include <complex>
#include <cstdio>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "continue_outcome.hpp"
#include "echo.hpp"
#include "gaitcycle/errors.hpp"
#include "plot_sets.hpp"
#include "stop_signal.hpp"

namespace gaitcycle::cli {
namespace {

// The summary's numbers at the precision of find's report (states, periods and
// multipliers to 10 decimals), not to the 17 digits that read back exactly (--json has those).
std::string decimals(double v, int digits = 10) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

// Multipliers below this modulus print as 0 (rounding of a rank-deficient DP), as find's do.
constexpr double kZeroMultiplier = 1e-9;

}  // namespace

int run_continue(const ContinueArgs& flags) {
  // Ctrl-C ends the continuation with the points finished, written whole and marked.
  StopOnSignal stop_on_signal;
  // Checked before any work; meaningful only with --out.
  const OutputFormat format = flags.out ? check_output_path(*flags.out) : OutputFormat::kJson;
  if (flags.plot) {
    require_plot_folder(*flags.plot);
    prepare_plot_directory(*flags.plot);
  }
  Problem problem = load_problem_file(flags.problem, cli_registry(), parse_overrides(flags.sets));
  const std::string file = echo_path(problem.source);
  ContinueRequest request;
  request.param = flags.param;
  request.from = flags.from;
  request.to = flags.to;
  request.step = flags.step;
  request.min_step = flags.min_step;
  request.max_step = flags.max_step;
  request.method = flags.method;
  request.cycle_steps = flags.cycle_steps;
  request.cascade = flags.cascade;
  if (flags.state) request.state = parse_state(*flags.state, problem.model->info().state_dim(), "--state");
  const PreparedContinuation prepared = prepare_continuation(problem, request);
  const ContinuationOptions& options = prepared.options;
  const ContinueOutcome out =
      compute_continuation(problem, request, prepared, StopOnSignal::stop_request());
  if (!out.ok) {
    throw_if_interrupted();  // no branch was started: nothing to keep
    std::cerr << "gaitcycle continue: no gait: " << file << ": " << out.failure << "\n";
    return kExitNoGait;
  }
  // Interrupted: the points finished are written whole, and marked. A signal from here on
  // leaves no file.
  const StopRequest writing_stop = StopOnSignal::stop_request_for_writing();
  const std::vector<CascadeBranch>& branches = out.branches;
  const bool stopped = StopOnSignal::requested() || out.interrupted;
  nlohmann::ordered_json result = branches_json(problem, branches, options.parameter);
  if (stopped) result["interrupted"] = true;
  if (flags.plot) write_branch_pictures(result, problem.source, *flags.plot);
  if (flags.out) {
    std::string content = format == OutputFormat::kJson ? result.dump(2) + "\n"
                                                         : branches_csv(problem, branches, options.parameter);
    if (stopped && format == OutputFormat::kCsv)
      content += std::string("# interrupted (") + StopOnSignal::signal_name() +
                 "): the branches above end where it stopped\n";
    write_file_atomically(*flags.out, content, "--out", writing_stop);
  }
  const int code = stopped ? StopOnSignal::exit_code() : kExitOk;
  if (flags.json) {
    std::cout << result.dump(2) << "\n";
    return code;
  }
  for (const CascadeBranch& fb : branches) {
    const auto& r = fb.result;
    std::cout << "period-" << fb.cycle_steps << " branch: " << to_string(r.status) << ": "
              << r.message << ", " << decimals(r.seconds, 3) << " s\n";
    if (!r.points.empty())
      std::cout << "  from " << options.parameter << " = " << decimals(r.points.front().parameter)
                << " (theta_st " << decimals(r.points.front().x[0]) << ") to "
                << decimals(r.points.back().parameter) << " (theta_st "
                << decimals(r.points.back().x[0]) << ")\n";
    for (const Bifurcation& b : r.bifurcations) {
      std::cout << "  " << to_string(b.type) << " at " << options.parameter << " = "
                << decimals(b.point.parameter) << ", multipliers:";
      for (Eigen::Index i = 0; i < b.point.multipliers.size(); ++i) {
        const std::complex<double> z = b.point.multipliers[i];
        std::cout << " " << (std::abs(z) < kZeroMultiplier ? std::string("0") : decimals(z.real()))
                  << (z.imag() != 0 && std::abs(z) >= kZeroMultiplier
                          ? (z.imag() > 0 ? "+" : "-") + decimals(std::abs(z.imag())) + "i"
                          : "");
      }
      std::cout << "\n";
    }
  }
  return code;
}

}  // namespace gaitcycle::cli
