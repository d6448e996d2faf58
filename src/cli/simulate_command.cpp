#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "echo.hpp"
#include "commands.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/simulation.hpp"
#include "interrupt.hpp"
#include "limits.hpp"
#include "report.hpp"

namespace gaitcycle::cli {
namespace {

std::string trajectory_csv(const std::vector<std::string>& columns,
                           const std::vector<std::vector<double>>& rows, const WalkResult& walk) {
  std::ostringstream csv;
  csv.precision(17);
  for (std::size_t c = 0; c < columns.size(); ++c) csv << (c ? "," : "") << columns[c];
  csv << "\n";
  for (const auto& row : rows) {
    csv << row[0] << "," << static_cast<int>(row[1]) << "," << static_cast<int>(row[2]);
    for (std::size_t c = 3; c < row.size(); ++c) csv << "," << row[c];
    csv << "\n";
  }
  // Marked, so that an interrupted walk is never mistaken for a whole one.
  if (walk.interrupted) csv << "# interrupted (" << interrupt_name() << "): " << walk.message << "\n";
  return csv.str();
}

}  // namespace

int run_simulate(const SimulateArgs& args) {
  // Checked before any work; meaningful only with --out.
  const OutputFormat format = args.out ? check_output_path(*args.out) : OutputFormat::kJson;
  const Problem problem =
      load_problem_file(args.problem, cli_registry(), parse_overrides(args.sets));
  const Eigen::VectorXd x0 = initial_state(problem, args.state);
  const ModelInfo& info = problem.model->info();

  std::vector<std::string> columns = {"time", "step", "phase"};
  columns.insert(columns.end(), info.state_names.begin(), info.state_names.end());
  std::vector<std::vector<double>> rows;
  const TrajectoryRecorder recorder = [&](const TrajectorySample& s) {
    if (static_cast<long>(rows.size()) == limits::kMaxTrajectoryRows)
      throw InvalidInput("--out = " + echo_text(*args.out) + ": the walk has more than " +
                         std::to_string(limits::kMaxTrajectoryRows) +
                         " trajectory rows (~260 MB of CSV, all kept in memory): give fewer "
                         "--steps or a larger integrator.output_dt");
    std::vector<double> row = {s.time, static_cast<double>(s.step), static_cast<double>(s.phase)};
    row.insert(row.end(), s.x, s.x + info.state_dim());
    rows.push_back(std::move(row));
  };
  const WalkResult walk = simulate_walk(*problem.model, x0, problem.params, args.steps,
                                        problem.integrator, args.out ? &recorder : nullptr,
                                        stop_request());
  const nlohmann::ordered_json summary = walk_json(problem, x0, walk);
  if (args.out && format == OutputFormat::kJson) {
    nlohmann::ordered_json file = summary;
    file["trajectory"] = {{"columns", columns}, {"rows", rows}};
    write_output_file(*args.out, file.dump(1) + "\n");
  } else if (args.out) {
    write_output_file(*args.out, trajectory_csv(columns, rows, walk));
  }
  if (args.json)
    std::cout << summary.dump(2) << "\n";
  else
    print_walk(std::cout, problem, x0, walk);
  if (walk.interrupted) return interrupt_exit_code();
  // A fall is a result of the simulation, not an error: exit 0 and say so in the output.
  return kExitOk;
}

}  // namespace gaitcycle::cli
