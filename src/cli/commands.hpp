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
};
int run_find(const FindArgs& args);

struct SimulateArgs {
  std::string problem;
  std::vector<std::string> sets;
  std::optional<std::string> state;
  int steps = 10;
  std::optional<std::string> out;
  bool json = false;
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
};
int run_continue(const ContinueArgs& args);

int run_models(bool json);

}  // namespace gaitcycle::cli
