// gaitcycle: find, simulate and list the periodic gaits of passive walkers.

#include <malloc.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "echo.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/version.hpp"
#include "stop_signal.hpp"
#include "limits.hpp"
#include "schema.hpp"

namespace {

using namespace gaitcycle;

// `--set NAME=VALUE`, repeatable, one value per occurrence (so it never swallows the
// positional problem file).
void add_set_option(CLI::App& command, std::vector<std::string>& sets) {
  command.add_option("--set", sets, "override a parameter: NAME=VALUE (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

// A flag taken as text and checked by `parse` (the schema): CLI11's own conversions would
// turn 4294967296 into 0 for an unsigned, or let "nan" through for a double. Given twice,
// a flag is an error (which one was meant?).
template <class T, class Parse>
CLI::Option* add_checked(CLI::App& command, const std::string& name, T& target, Parse parse,
                         const std::string& help) {
  return command
      .add_option_function<std::string>(
          name, [&target, parse, name](const std::string& text) { target = parse(name, text); }, help)
      ->multi_option_policy(CLI::MultiOptionPolicy::Throw);
}

auto number(schema::RealRule rule) {
  return [rule](const std::string& flag, const std::string& text) {
    return schema::flag_number(flag, text, rule);
  };
}
auto integer(schema::IntRule rule) {
  return [rule](const std::string& flag, const std::string& text) {
    return static_cast<int>(schema::flag_integer(flag, text, rule));
  };
}
auto choice(std::vector<std::string> choices) {
  return [choices](const std::string& flag, const std::string& text) {
    return schema::flag_choice(flag, text, choices);
  };
}
std::string text(const std::string&, const std::string& value) { return value; }

// CLI11's words for a flag given twice ("--steps: At Most 1 required but received 2"), in
// the schema's style.
// and for an unknown flag ("The following arguments were not expected: 1e-9 --tolerance"),
// in the schema's style.
std::string parse_error_message(const std::string& message) {
  const std::string twice = ": At Most 1 required but received ";
  if (const auto at = message.find(twice); at != std::string::npos)
    return message.substr(0, at) + ": given " + message.substr(at + twice.size()) +
           " times: must be given at most once (which value was meant?)";
  const std::string unexpected = " not expected: ";
  if (const auto at = message.find(unexpected); at != std::string::npos) {
    std::stringstream rest(message.substr(at + unexpected.size()));
    for (std::string token; rest >> token;)
      if (token.size() > 1 && token[0] == '-')
        return echo_plain(token, kEchoLimit) + ": not a flag of this command (its --help lists them)";
    return "unexpected argument " + echo_plain(message.substr(at + unexpected.size()), kEchoLimit) +
           ": not one this command takes";
  }
  return message;
}

// One line of valid UTF-8, however long the message (CLI11's own errors echo what was
// typed, raw).
std::string one_line(const std::string& message) { return gaitcycle::echo_plain(message, 1000); }

int report_interrupted() {
  std::cerr << "gaitcycle: interrupted (" << gaitcycle::cli::StopOnSignal::signal_name()
            << ") before anything was finished; nothing was written\n";
  return gaitcycle::cli::StopOnSignal::exit_code();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gaitcycle::cli;
  // glibc returns freed memory above 128 KB to the kernel at once (and maps big blocks
  // afresh every time): MUMPS allocates and frees its working space at every
  // factorisation, and each new page is a fault. Keeping what was freed took a `find` of
  // the default problem from 28-29 to 24 ms of CPU (README, Benchmarks).
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TOP_PAD, 4 << 20);
  namespace L = gaitcycle::limits;
  CLI::App app{"gaitcycle: periodic gaits of passive dynamic walkers"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] { return gaitcycle::version_report(); },
                       "print the version, the commit and the Ipopt, MUMPS and BLAS in use");

  FindArgs find;
  auto* find_cmd = app.add_subcommand("find", "find a period-one gait from a guess");
  find_cmd->add_option("problem", find.problem, "problem file (JSON)")->required();
  add_set_option(*find_cmd, find.sets);
  add_checked(*find_cmd, "--state", find.state, text,
              "initial guess x1,x2,... (overrides guess.state)");
  add_checked(*find_cmd, "--period", find.period, number(L::kPeriodFlag),
              "period of the gait sought (with --cycle-steps K: of all K steps); "
              "default: guess.period with guess.state, else the guess's simulated step");
  add_checked(*find_cmd, "--solver", find.solver, choice({"ipopt", "newton"}),
              "ipopt (multiple shooting, default) or newton (on the step map)");
  add_checked(*find_cmd, "--segments", find.segments, integer(L::kSegments),
              "shooting segments per phase (default 4)");
  add_checked(*find_cmd, "--warm-start", find.warm_start, choice({"guess", "ivp", "search"}),
              "guess (the problem's guess), ivp (the paper's IVP route) or search "
              "(global search); default: guess if there is one, else search");
  find_cmd->add_flag("--all", find.all, "list every period-one gait the search finds");
  add_checked(*find_cmd, "--seed", find.seed,
              [](const std::string& flag, const std::string& value) {
                return static_cast<unsigned>(schema::flag_integer(flag, value, L::kSeed));
              },
              "seed of the search (reproducible; default 1)");
  add_checked(*find_cmd, "--cycle-steps", find.cycle_steps, integer(L::kCycleSteps),
              "find a period-K gait (default 1)");
  find_cmd->add_flag("--json", find.json, "print one JSON object");
  find_cmd->add_option("--plot", find.plot, "write the gait's pictures into this folder");

  SimulateArgs sim;
  auto* sim_cmd = app.add_subcommand("simulate", "simulate steps from a state, with events");
  sim_cmd->add_option("problem", sim.problem, "problem file (JSON)")->required();
  add_checked(*sim_cmd, "--steps", sim.steps, integer(L::kSimulateSteps),
              "number of steps (default 10, at most 100000)");
  add_checked(*sim_cmd, "--state", sim.state, text, "initial state x1,x2,... (default guess.state)");
  add_checked(*sim_cmd, "--out", sim.out, text,
              "write the walk: FILE.csv (time,step,phase,state) or FILE.json");
  add_set_option(*sim_cmd, sim.sets);
  sim_cmd->add_flag("--json", sim.json, "print the summary as one JSON object");
  sim_cmd->add_flag("--gait", sim.gait,
                    "find the gait as `find` does (--state: its guess) and walk from its fixed point");
  add_checked(*sim_cmd, "--output-dt", sim.output_dt,
              [](const std::string& flag, const std::string& value) {
                const double dt = schema::flag_number(flag, value, L::kOutputDt);
                if (dt != 0.0 && dt < L::kFinestOutputDt) schema::reject(flag, format_number(dt), L::kOutputDt.accepted());
                return dt;
              },
              "--out's time between rows (default integrator.output_dt; 0: every integrator step)");

  ContinueArgs cont;
  auto* cont_cmd = app.add_subcommand("continue", "follow a gait as a parameter changes");
  cont_cmd->add_option("problem", cont.problem, "problem file (JSON)")->required();
  add_checked(*cont_cmd, "--param", cont.param, text, "parameter to vary, e.g. gamma (or the file's)");
  add_checked(*cont_cmd, "--from", cont.from, number(schema::RealRule{}), "start value (or the file's)");
  add_checked(*cont_cmd, "--to", cont.to, number(schema::RealRule{}), "end value (or the file's)");
  add_checked(*cont_cmd, "--step", cont.step, number(L::kContinuationStep), "first step (default 1e-3)");
  add_checked(*cont_cmd, "--min-step", cont.min_step, number(L::kContinuationStep),
              "smallest step (default 1e-7)");
  add_checked(*cont_cmd, "--max-step", cont.max_step, number(L::kContinuationStep),
              "largest step (default 2e-2)");
  add_checked(*cont_cmd, "--method", cont.method, choice({"arclength", "natural"}),
              "arclength (default, passes folds) or natural");
  add_checked(*cont_cmd, "--cycle-steps", cont.cycle_steps, integer(L::kCycleSteps),
              "follow a period-K gait (default 1)");
  add_checked(*cont_cmd, "--cascade", cont.cascade, integer(L::kCycleSteps),
              "switch onto period-doubled branches up to this period (default: off)");
  add_checked(*cont_cmd, "--state", cont.state, text, "start guess x1,x2,... (default guess.state)");
  add_set_option(*cont_cmd, cont.sets);
  add_checked(*cont_cmd, "--out", cont.out, text, "write the branches: FILE.csv or FILE.json");
  cont_cmd->add_flag("--json", cont.json, "print the branches as one JSON object");
  cont_cmd->add_option("--plot", cont.plot, "write the branch pictures into this folder");

  PlotArgs plot;
  auto* plot_cmd = app.add_subcommand("plot", "draw a picture with gnuplot (data and script beside it)");
  plot_cmd->add_option("kind", plot.kind, "angles, phase, multipliers, branch, walk or basin")->required();
  plot_cmd->add_option("input", plot.input,
                       "problem file (angles, phase, walk, multipliers), continue JSON (branch, "
                       "multipliers) or basin CSV (basin)")->required();
  add_checked(*plot_cmd, "--out", plot.out, text, "the image: .png, .svg, .pdf (.gif: walk animated)")
      ->required();
  add_checked(*plot_cmd, "--steps", plot.steps, integer(L::kPlotSteps), "steps drawn (angles 3, phase 1, walk 4; a walk GIF of more than 400 frames plays faster)");
  add_set_option(*plot_cmd, plot.sets);
  add_checked(*plot_cmd, "--state", plot.state, text, "guess x1,x2,... (overrides guess.state)");
  add_checked(*plot_cmd, "--solver", plot.solver, choice({"ipopt", "newton"}), "ipopt (default) or newton, as in find");
  add_checked(*plot_cmd, "--fixed-point", plot.fixed_point, text, "basin: the fixed point x,y to mark");

  BasinArgs basin;
  auto* basin_cmd = app.add_subcommand("basin", "which start states walk into the gait (a grid)");
  basin_cmd->add_option("problem", basin.problem, "problem file (JSON); the gait as `find` finds it")
      ->required();
  basin_cmd->add_option("--grid", basin.grids, "grid axis NAME=LO:HI:N (exactly two; the first varies fastest)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  basin_cmd->add_option("--fix", basin.fixes, "set a free coordinate: NAME=VALUE (default: the gait's)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  basin_cmd->add_option("--steps", basin.steps, "most steps walked from each start (default 30)");
  basin_cmd->add_option("--tolerance", basin.tolerance,
                        "converged: max-norm distance to the fixed point below this (default 1e-6)");
  basin_cmd->add_option("--threads", basin.threads, "worker threads (default: every available core)");
  basin_cmd->add_option("--shard", basin.shard, "compute part I of N: the points i with i mod N = I");
  basin_cmd->add_option("--out", basin.out, "CSV file of the rows (required)");
  add_set_option(*basin_cmd, basin.sets);
  basin_cmd->add_flag("--json", basin.json, "print the summary as one JSON object");
  basin_cmd->add_flag("--quiet", basin.quiet, "no progress on stderr");

  BasinMergeArgs merge;
  auto* merge_cmd = app.add_subcommand("basin-merge", "join the parts of a sharded basin into one file");
  merge_cmd->add_option("parts", merge.parts, "the part files, one per shard (any order)")->required();
  merge_cmd->add_option("--out", merge.out, "merged CSV file (required)");

  bool models_json = false;
  auto* models_cmd = app.add_subcommand("models", "list the walker models and their parameters");
  models_cmd->add_flag("--json", models_json, "print JSON");

  // `--segments=` with nothing after '=' would make CLI11 take the next argument as the
  // value ("--segments = "--json"" naming the wrong thing): refused as itself.
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    if (arg.size() > 3 && arg.rfind("--", 0) == 0 && arg.find('=') == arg.size() - 1) {
      const std::string flag = gaitcycle::echo_plain(arg.substr(0, arg.size() - 1), gaitcycle::kEchoLimit);
      std::cerr << "gaitcycle: error: " << flag << " = \"\": must be a value after '=' (e.g. " << flag
                << "=VALUE, or " << flag << " VALUE)\n";
      return kExitInvalidInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what();  // the report's lines end in '\n'
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    std::cerr << "gaitcycle: error: " << one_line(parse_error_message(e.what())) << " (see gaitcycle --help)\n";
    return kExitInvalidInput;
  } catch (const gaitcycle::InvalidInput& e) {  // a flag's value, checked while parsing
    std::cerr << "gaitcycle: error: " << one_line(e.what()) << "\n";
    return kExitInvalidInput;
  }

  int code = kExitInvalidInput;
  // A signal removes the temporaries before it ends the process; the long commands take
  // SIGINT and SIGTERM as "stop and keep what is done" instead (StopOnSignal, inside).
  const EndOnSignal end_on_signal;
  try {
    if (*find_cmd) code = run_find(find);
    if (*sim_cmd) code = run_simulate(sim);
    if (*cont_cmd) code = run_continue(cont);
    if (*models_cmd) code = run_models(models_json);
    if (*plot_cmd) code = run_plot(plot);
    if (*basin_cmd) code = run_basin(basin);
    if (*merge_cmd) code = run_basin_merge(merge);
  } catch (const Interrupted&) {
    return report_interrupted();
  } catch (const gaitcycle::InvalidInput& e) {
    if (StopOnSignal::requested()) return report_interrupted();  // e.g. gnuplot got the Ctrl-C too
    std::cerr << "gaitcycle: error: " << one_line(e.what()) << "\n";
    return kExitInvalidInput;
  } catch (const std::exception& e) {
    if (StopOnSignal::requested()) return report_interrupted();
    std::cerr << "gaitcycle: internal error: " << one_line(e.what()) << "\n";
    return kExitInternal;
  }
  std::cout.flush();
  if (!std::cout) {  // e.g. > /dev/full: the result did not arrive
    std::cerr << "gaitcycle: error: writing standard output failed\n";
    return kExitInvalidInput;
  }
  // A signal that arrived while the last piece of work finished: whatever was written is
  // whole, and the exit code still says that the run was interrupted.
  if (StopOnSignal::requested() && (code == kExitOk || code == kExitNoGait)) {
    std::cerr << "gaitcycle: interrupted (" << StopOnSignal::signal_name() << ")\n";
    return StopOnSignal::exit_code();
  }
  return code;
}
