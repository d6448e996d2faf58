#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <sstream>

#include "cli_common.hpp"
#include "echo.hpp"
#include "commands.hpp"
#include "find_outcome.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/simulation.hpp"
#include "limits.hpp"
#include "report.hpp"
#include "stop_signal.hpp"
#include "trajectory_columns.hpp"

namespace gaitcycle::cli {
namespace {

void append_csv_number(std::string& out, double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  out += text;
}

// Row by row: the writer asks its StopRequest at every row (a signal while writing).
void write_trajectory_csv(AtomicFileWriter& out, const std::vector<std::string>& columns,
                          const std::vector<std::vector<double>>& rows, const WalkResult& walk) {
  std::string text;
  for (std::size_t c = 0; c < columns.size(); ++c) text += (c ? "," : "") + columns[c];
  text += "\n";
  out.write(text);
  for (const auto& row : rows) {  // a coordinate the phase lacks is empty
    text.clear();
    append_csv_number(text, row[0]);
    text += "," + std::to_string(static_cast<int>(row[1])) + "," + std::to_string(static_cast<int>(row[2]));
    for (std::size_t c = 3; c < row.size(); ++c) {
      text += ",";
      if (!std::isnan(row[c])) append_csv_number(text, row[c]);
    }
    text += "\n";
    out.write(text);
  }
  // Marked, so that an interrupted walk is never mistaken for a whole one.
  if (walk.interrupted)
    out.write(std::string("# interrupted (") + StopOnSignal::signal_name() + "): " + walk.message + "\n");
  out.commit();
}

// The summary with "trajectory": {"columns": [...], "rows": [[...], ...]} last, a row a line.
void write_trajectory_json(AtomicFileWriter& out, const nlohmann::ordered_json& summary,
                           const std::vector<std::string>& columns,
                           const std::vector<std::vector<double>>& rows) {
  std::string text = summary.dump(1);
  text.erase(text.find_last_of('}'));  // reopened for the trajectory
  while (!text.empty() && text.back() == '\n') text.pop_back();
  text += ",\n \"trajectory\": {\n  \"columns\": " + nlohmann::ordered_json(columns).dump() + ",\n  \"rows\": [";
  out.write(text);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    text = r ? ",\n   [" : "\n   [";
    for (std::size_t c = 0; c < rows[r].size(); ++c) {  // a coordinate the phase lacks is null
      if (c) text += ",";
      const double v = rows[r][c];
      text += std::isnan(v) ? std::string("null") : nlohmann::ordered_json(v).dump();
    }
    text += "]";
    out.write(text);
  }
  out.write("\n  ]\n }\n}\n");
  out.commit();
}

// --gait: the fixed point of the gait `find` would report (--state as its guess), or
// nullopt after saying on stderr why there is none.
std::optional<Eigen::VectorXd> found_fixed_point(Problem problem, const SimulateArgs& args) {
  FindRequest request;
  if (args.state) request.state = parse_state(*args.state, problem.model->info().state_dim(), "--state");
  const std::string warm_start = prepare_find(problem, request);
  const FindOutcome found = compute_find(problem, request, warm_start, nullptr);
  throw_if_interrupted();  // a solve cut short by the signal is not an answer
  if (found.ok) return found.gait->x;
  std::cerr << "gaitcycle simulate: no gait: " << echo_path(problem.source) << ": " << found.failure << "\n";
  return std::nullopt;
}

}  // namespace

int run_simulate(const SimulateArgs& args) {
  // Ctrl-C ends the walk after the step it is taking; the steps taken are written, marked.
  StopOnSignal stop_on_signal;
  // Checked before any work; meaningful only with --out.
  const OutputFormat format = args.out ? check_output_path(*args.out) : OutputFormat::kJson;
  Problem problem = load_problem_file(args.problem, cli_registry(), parse_overrides(args.sets));
  if (args.output_dt) {
    if (!args.out)
      throw InvalidInput("--output-dt = " + format_number(*args.output_dt) +
                         ": samples the trajectory that --out writes; give --out FILE.csv or FILE.json");
    problem.integrator.output_dt = *args.output_dt;
  }
  std::optional<Eigen::VectorXd> start;
  if (args.gait) {
    start = found_fixed_point(problem, args);
    if (!start) return kExitNoGait;
  }
  const Eigen::VectorXd x0 = start ? *start : initial_state(problem, args.state);
  const ModelInfo& info = problem.model->info();

  // A coordinate the phase lacks is empty (CSV) or null (JSON).
  const TrajectoryColumns table = trajectory_columns(info, {"time", "step", "phase"});
  const std::vector<std::string>& columns = table.names;
  const double missing = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::vector<double>> rows;
  const TrajectoryRecorder recorder = [&](const TrajectorySample& s) {
    if (static_cast<long>(rows.size()) == limits::kMaxTrajectoryRows)
      throw InvalidInput("--out = " + echo_text(*args.out) + ": the walk has more than " +
                         std::to_string(limits::kMaxTrajectoryRows) +
                         " trajectory rows (~260 MB of CSV, all kept in memory): give fewer "
                         "--steps or a larger integrator.output_dt");
    std::vector<double> row(columns.size(), missing);
    row[0] = s.time;
    row[1] = s.step;
    row[2] = s.phase;
    for (int i = 0; i < s.dim; ++i) row[table.of_phase[s.phase][i]] = s.x[i];
    rows.push_back(std::move(row));
  };
  const WalkResult walk = simulate_walk(*problem.model, x0, problem.params, args.steps,
                                        problem.integrator, args.out ? &recorder : nullptr,
                                        StopOnSignal::stop_request());
  // The steps taken are written whole; a signal from here on leaves no file.
  const StopRequest writing_stop = StopOnSignal::stop_request_for_writing();
  const nlohmann::ordered_json summary = walk_json(problem, x0, walk);
  if (args.out) {
    AtomicFileWriter file(*args.out, "--out", writing_stop);
    if (format == OutputFormat::kJson)
      write_trajectory_json(file, summary, columns, rows);
    else
      write_trajectory_csv(file, columns, rows, walk);
  }
  if (args.json)
    std::cout << summary.dump(2) << "\n";
  else
    print_walk(std::cout, problem, x0, walk);
  if (walk.interrupted) return StopOnSignal::exit_code();
  // A fall is a result of the simulation, not an error: exit 0 and say so in the output.
  return kExitOk;
}

}  // namespace gaitcycle::cli
