// gaitcycle: find, simulate and list the periodic gaits of passive walkers.

#include <malloc.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gaitcycle/errors.hpp"

namespace {

// `--set NAME=VALUE`, repeatable, one value per occurrence (so it never swallows the
// positional problem file).
void add_set_option(CLI::App& command, std::vector<std::string>& sets) {
  command.add_option("--set", sets, "override a parameter: NAME=VALUE (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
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
  CLI::App app{"gaitcycle: periodic gaits of passive dynamic walkers"};
  app.require_subcommand(1);

  FindArgs find;
  auto* find_cmd = app.add_subcommand("find", "find a period-one gait from a guess");
  find_cmd->add_option("problem", find.problem, "problem file (JSON)")->required();
  add_set_option(*find_cmd, find.sets);
  find_cmd->add_option("--state", find.state, "initial guess x1,x2,... (overrides guess.state)");
  find_cmd->add_option("--period", find.period,
                       "period of the gait sought (with --cycle-steps K: of all K steps); "
                       "default: guess.period with guess.state, else the guess's simulated step");
  find_cmd->add_option("--solver", find.solver,
                       "ipopt (multiple shooting, default) or newton (on the step map)");
  find_cmd->add_option("--segments", find.segments, "shooting segments per phase (default 4)");
  find_cmd->add_option("--warm-start", find.warm_start,
                       "guess (the problem's guess), ivp (the paper's IVP route) or search "
                       "(global search); default: guess if there is one, else search");
  find_cmd->add_flag("--all", find.all, "list every period-one gait the search finds");
  find_cmd->add_option("--seed", find.seed, "seed of the search (reproducible; default 1)");
  find_cmd->add_option("--cycle-steps", find.cycle_steps, "find a period-K gait (default 1)");
  find_cmd->add_flag("--json", find.json, "print one JSON object");
  find_cmd->add_option("--plot", find.plot, "write the gait's pictures into this folder");

  SimulateArgs sim;
  auto* sim_cmd = app.add_subcommand("simulate", "simulate steps from a state, with events");
  sim_cmd->add_option("problem", sim.problem, "problem file (JSON)")->required();
  sim_cmd->add_option("--steps", sim.steps, "number of steps (default 10)");
  sim_cmd->add_option("--state", sim.state, "initial state x1,x2,... (default guess.state)");
  sim_cmd->add_option("--out", sim.out, "write the trajectory as CSV: time,step,phase,state");
  add_set_option(*sim_cmd, sim.sets);
  sim_cmd->add_flag("--json", sim.json, "print the summary as one JSON object");

  ContinueArgs cont;
  auto* cont_cmd = app.add_subcommand("continue", "follow a gait as a parameter changes");
  cont_cmd->add_option("problem", cont.problem, "problem file (JSON)")->required();
  cont_cmd->add_option("--param", cont.param, "parameter to vary, e.g. gamma (or the file's)");
  cont_cmd->add_option("--from", cont.from, "start value (or the file's)");
  cont_cmd->add_option("--to", cont.to, "end value (or the file's)");
  cont_cmd->add_option("--step", cont.step, "first step (default 1e-3)");
  cont_cmd->add_option("--min-step", cont.min_step, "smallest step (default 1e-7)");
  cont_cmd->add_option("--max-step", cont.max_step, "largest step (default 2e-2)");
  cont_cmd->add_option("--method", cont.method, "arclength (default, passes folds) or natural");
  cont_cmd->add_option("--cycle-steps", cont.cycle_steps, "follow a period-K gait (default 1)");
  cont_cmd->add_option("--cascade", cont.cascade,
                       "switch onto period-doubled branches up to this period (default: off)");
  cont_cmd->add_option("--state", cont.state, "start guess x1,x2,... (default guess.state)");
  add_set_option(*cont_cmd, cont.sets);
  cont_cmd->add_option("--out", cont.out, "write the branch points as CSV");
  cont_cmd->add_flag("--json", cont.json, "print the branches as one JSON object");
  cont_cmd->add_option("--plot", cont.plot, "write the branch pictures into this folder");

  PlotArgs plot;
  auto* plot_cmd = app.add_subcommand("plot", "draw a picture with gnuplot (data and script beside it)");
  plot_cmd->add_option("kind", plot.kind, "angles, phase, multipliers, branch, walk or basin")->required();
  plot_cmd->add_option("input", plot.input,
                       "problem file (angles, phase, walk, multipliers), continue JSON (branch, "
                       "multipliers) or basin CSV (basin)")->required();
  plot_cmd->add_option("--out", plot.out, "the image: .png, .svg, .pdf (.gif: walk animated)")->required();
  int plot_steps = 0;
  auto* plot_steps_opt = plot_cmd->add_option("--steps", plot_steps, "steps drawn (angles 3, phase 1, walk 4)");
  add_set_option(*plot_cmd, plot.sets);
  plot_cmd->add_option("--state", plot.state, "guess x1,x2,... (overrides guess.state)");
  plot_cmd->add_option("--solver", plot.solver, "ipopt (default) or newton, as in find");
  plot_cmd->add_option("--fixed-point", plot.fixed_point, "basin: the fixed point x,y to mark");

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

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "gaitcycle: error: " << e.what() << " (see gaitcycle --help)\n";
    return kExitInvalidInput;
  }

  try {
    if (*find_cmd) return run_find(find);
    if (*sim_cmd) return run_simulate(sim);
    if (*cont_cmd) return run_continue(cont);
    if (*models_cmd) return run_models(models_json);
    if (*plot_cmd) {
      if (plot_steps_opt->count() > 0) plot.steps = plot_steps;
      return run_plot(plot);
    }
    if (*basin_cmd) return run_basin(basin);
    if (*merge_cmd) return run_basin_merge(merge);
  } catch (const gaitcycle::InvalidInput& e) {
    std::cerr << "gaitcycle: error: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "gaitcycle: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitInvalidInput;
}
