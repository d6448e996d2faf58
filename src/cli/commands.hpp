#pragma once
// The gaitcycle subcommands. Each returns the process exit code; InvalidInput propagates
// to main, which prints it as one line. Flags arrive checked by their rules (main.cpp):
// an optional is a flag not given, so the problem file's value or the default applies.

#include <optional>
#include <string>
#include <vector>

namespace gaitcycle::cli {

struct FindArgs {
  std::string problem;
  std::vector<std::string> sets;
  std::optional<std::string> state;
  std::optional<double> period;  ///< --period: the gait's period (all K steps with --cycle-steps K)
  std::string solver = "ipopt";
  std::optional<int> segments;     ///< unset: the problem file's (default 4)
  std::string warm_start;          ///< "", "guess", "ivp" or "search"
  bool all = false;
  std::optional<unsigned> seed;    ///< unset: the problem file's (default 1)
  int cycle_steps = 1;             ///< find a period-K gait
  bool json = false;
  std::optional<std::string> plot;  ///< --plot DIR: the gait's pictures
};
int run_find(const FindArgs& args);

struct SimulateArgs {
  std::string problem;
  std::vector<std::string> sets;
  std::optional<std::string> state;
  int steps = 10;
  std::optional<std::string> out;
  bool json = false;
  bool gait = false;                 ///< find the gait (--state: its guess), walk from its fixed point
  std::optional<double> output_dt;   ///< --out's sampling (overrides integrator.output_dt)
};
int run_simulate(const SimulateArgs& args);

struct ContinueArgs {
  std::string problem;
  std::vector<std::string> sets;
  std::optional<std::string> state;
  std::optional<std::string> param;
  std::optional<double> from, to;
  std::optional<double> step, min_step, max_step;
  std::string method;               ///< "", "arclength" or "natural"
  std::optional<int> cycle_steps;
  std::optional<int> cascade;       ///< follow period doublings up to this many steps per cycle
  std::optional<std::string> out;
  bool json = false;
  std::optional<std::string> plot;  ///< --plot DIR: the branch pictures
};
int run_continue(const ContinueArgs& args);

int run_models(bool json);

struct PlotArgs {  ///< `gaitcycle plot KIND INPUT --out FILE`
  std::string kind, input, out;
  std::vector<std::string> sets;
  std::optional<std::string> state;
  std::string solver;  ///< "" (ipopt), "ipopt" or "newton"
  std::optional<int> steps;  ///< none: the kind's default
  std::string fixed_point;  ///< basin: "x,y"
};
int run_plot(const PlotArgs& args);

struct BasinArgs {  ///< strings are parsed strictly by run_basin (basin_flags.hpp)
  std::string problem;
  std::vector<std::string> sets;
  std::vector<std::string> grids;  ///< exactly two `NAME=LO:HI:N`
  std::vector<std::string> fixes;  ///< `NAME=VALUE`
  std::string steps = "30";
  std::string tolerance = "1e-6";
  std::string threads;  ///< empty: every core this process may run on
  std::string shard;    ///< empty: the whole grid
  std::string out;
  bool json = false;
  bool quiet = false;
};
int run_basin(const BasinArgs& args);

struct BasinMergeArgs {
  std::vector<std::string> parts;
  std::string out;
};
int run_basin_merge(const BasinMergeArgs& args);

}  // namespace gaitcycle::cli
