// gaitcycle basin: which start states on the section walk into the problem's gait.

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "atomic_file_writer.hpp"
#include "basin_csv.hpp"
#include "basin_flags.hpp"
#include "basin_summary.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "echo.hpp"
#include "default_gait.hpp"
#include "format.hpp"
#include "gaitcycle/basin.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/stability.hpp"
#include "limits.hpp"
#include "progress_reporter.hpp"
#include "report.hpp"
#include "schema.hpp"
#include "stop_signal.hpp"

namespace gaitcycle::cli {
namespace {

struct ParsedFlags {
  BasinSpec spec;
  BasinShard shard;
  int threads = 1;
};

ParsedFlags parse_flags(const BasinArgs& args, const ModelInfo& info) {
  ParsedFlags flags;
  if (args.grids.size() != 2)
    throw InvalidInput("--grid: given " + std::to_string(args.grids.size()) +
                       " time(s): must be given exactly twice, --grid NAME=LO:HI:N --grid NAME=LO:HI:N");
  flags.spec.first = parse_grid_flag(args.grids[0], info);
  flags.spec.second = parse_grid_flag(args.grids[1], info);
  if (flags.spec.first.coordinate == flags.spec.second.coordinate)
    throw InvalidInput("--grid = " + echo_text(args.grids[1]) + ": " +
                       info.state_names[flags.spec.first.coordinate] +
                       " is already the first axis: must be two different coordinates");
  for (const std::string& fix : args.fixes) {
    const auto fixed = parse_fix_flag(fix, info);
    const std::string& name = info.state_names[fixed.first];
    if (fixed.first == flags.spec.first.coordinate || fixed.first == flags.spec.second.coordinate)
      throw InvalidInput("--fix = " + echo_text(fix) + ": " + name + " is a grid axis: must be another coordinate");
    for (const auto& earlier : flags.spec.fixed)
      if (earlier.first == fixed.first) throw InvalidInput("--fix = " + echo_text(fix) + ": " + name + " is fixed twice: must be fixed once");
    flags.spec.fixed.push_back(fixed);
  }
  flags.spec.steps = static_cast<int>(schema::flag_integer("--steps", args.steps, limits::kBasinSteps));
  flags.spec.tolerance = schema::flag_number("--tolerance", args.tolerance, limits::kBasinTolerance);
  flags.threads = args.threads.empty()
                      ? available_cores()
                      : static_cast<int>(schema::flag_integer("--threads", args.threads, limits::kBasinThreads));
  if (!args.shard.empty()) flags.shard = parse_shard_flag(args.shard);
  if (args.out.empty()) throw InvalidInput("--out is required: the CSV file the rows go to");
  if (check_output_path(args.out) != OutputFormat::kCsv)
    throw InvalidInput("--out = " + echo_text(args.out) + ": the basin is a table: must end in .csv (--json prints the summary)");
  return flags;
}

void print_summary(std::ostream& out, const nlohmann::ordered_json& s) {
  char line[256];
  out << "basin of " << s["model"].get<std::string>() << " (";
  bool first = true;
  for (const auto& [name, value] : s["params"].items()) {
    out << (first ? "" : ", ") << name << " = " << format_number(value.get<double>());
    first = false;
  }
  std::snprintf(line, sizeof line, "), gait period %.10g, %s (max |multiplier| %.6f)\n",
                s["period"].get<double>(), s["stable"].get<bool>() ? "stable" : "unstable",
                s["max_abs_multiplier"].get<double>());
  out << line;
  const auto& g = s["grid"];
  out << g[0]["count"].get<int>() << " x " << g[1]["count"].get<int>() << " = "
      << s["points"].get<long>() << " points (" << g[0]["name"].get<std::string>() << " x "
      << g[1]["name"].get<std::string>() << "), at most " << s["steps"].get<int>()
      << " steps, tolerance " << format_number(s["tolerance"].get<double>()) << "\n";
  if (s["shard"]["count"].get<int>() > 1)
    out << "shard " << s["shard"]["index"].get<int>() << "/" << s["shard"]["count"].get<int>()
        << ": " << s["part_points"].get<long>() << " of the points\n";
  const long computed = s["computed"].get<long>();
  for (const auto& [name, count] : s["counts"].items()) {
    std::snprintf(line, sizeof line, "  %-20s %10ld  %6.2f%%\n", name.c_str(), count.get<long>(),
                  computed > 0 ? 100.0 * count.get<long>() / computed : 0.0);
    out << line;
  }
  std::snprintf(line, sizeof line,
                "converged area fraction %.6g\n%ld points in %.3f s on %d thread%s: %.0f points/s "
                "(%.0f per thread)\n",
                s["converged_fraction"].get<double>(), computed, s["seconds"].get<double>(),
                s["threads"].get<int>(), s["threads"].get<int>() == 1 ? "" : "s",
                s["points_per_second"].get<double>(),
                s["points_per_second_per_thread"].get<double>());
  out << line << "wrote " << s["out"].get<std::string>() << "\n";
}

// Rows as stream_basin hands them over, written in pieces of about a thousand rows.
class RowWriter {
 public:
  RowWriter(AtomicFileWriter& file, const BasinSpec& spec, const BasinShard& shard)
      : file_(file), spec_(spec), shard_(shard) {
    text_.reserve(kPiece + 256);
  }
  void add(long first, const BasinPoint* points, long count) {
    for (long j = 0; j < count; ++j) {
      append_row(text_, spec_, shard_.point(first + j), points[j]);
      if (text_.size() >= kPiece) flush();
    }
  }
  void flush() {
    file_.write(text_);
    text_.clear();
  }

 private:
  static constexpr std::size_t kPiece = 1 << 16;  // bytes
  AtomicFileWriter& file_;
  const BasinSpec& spec_;
  const BasinShard& shard_;
  std::string text_;
};

}  // namespace

int run_basin(const BasinArgs& args) {
  Problem problem = load_problem_file(args.problem, cli_registry(), parse_overrides(args.sets));
  const ModelInfo& info = problem.model->info();
  const ParsedFlags flags = parse_flags(args, info);
  AtomicFileWriter file(args.out);  // fails now, not after the computation
  StopOnSignal stop_on_signal;

  std::string warm_start, failure;
  const std::optional<FoundGait> gait = default_gait(problem, warm_start, failure);
  if (!gait) {
    std::cerr << "gaitcycle basin: no gait: " << problem.source << ": " << failure << "\n";
    return kExitNoGait;
  }
  const Stability stability = analyze_stability(*problem.model, gait->x, problem.params, gait->dP_dx);
  check_tolerance_floor("--tolerance", flags.spec.tolerance, *gait, stability);
  if (!stability.stable && !args.quiet)
    std::cerr << "gaitcycle basin: note: the gait is unstable (max |multiplier| "
              << format_number(stability.max_abs_multiplier)
              << "): only starts on its stable manifold converge\n";

  std::atomic<long> done{0};
  BasinRunOptions options;
  options.threads = flags.threads;
  options.shard = flags.shard;
  options.should_stop = StopOnSignal::stop_request();
  options.points_done = &done;
  file.write(basin_description(problem, flags.spec, gait->x));
  if (!args.shard.empty()) file.write(shard_line(flags.shard));
  file.write(column_line(info, flags.spec));
  RowWriter rows(file, flags.spec, flags.shard);
  BasinRun run;
  {
    ProgressReporter progress("basin", done, flags.shard.size(flags.spec.point_count()),
                              ProgressReporter::style_for_stderr(args.quiet));
    run = stream_basin(*problem.model, problem.params, gait->x, flags.spec, problem.integrator,
                       options, [&](long first, const BasinPoint* points, long count) {
                         rows.add(first, points, count);
                       });
  }
  rows.flush();
  if (run.interrupted) file.write(interrupted_line(run.computed, run.part_size));
  file.commit();

  const auto summary = basin_summary_json(problem, flags.spec, flags.shard, flags.threads, *gait,
                                          stability, run, args.out);
  if (args.json)
    std::cout << summary.dump(2) << "\n";
  else
    print_summary(std::cout, summary);
  if (run.interrupted) {
    std::cerr << "gaitcycle basin: interrupted: wrote the first " << run.computed << " of "
              << run.part_size << " points to " << args.out << "\n";
    return StopOnSignal::exit_code();
  }
  return kExitOk;
}

}  // namespace gaitcycle::cli
