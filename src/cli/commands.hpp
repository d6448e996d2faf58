#pragma once
// The gaitcycle subcommands. Each returns the process exit code; InvalidInput propagates
// to main, which prints it as one line.

#include <string>
#include <vector>

namespace gaitcycle::cli {

struct FindArgs {
  std::string problem;
  std::vector<std::string> sets;
  std::string state;
  std::string solver = "ipopt";
  int segments = -1;  ///< -1: the problem file's (default 4)
  std::string warm_start;  ///< "", "guess", "ivp" or "search"
  bool all = false;
  long seed = -1;  ///< -1: the problem file's (default 1)
  bool json = false;
};
int run_find(const FindArgs& args);

struct SimulateArgs {
  std::string problem;
  std::vector<std::string> sets;
  std::string state;
  int steps = 10;
  std::string out;
  bool json = false;
};
int run_simulate(const SimulateArgs& args);

int run_models(bool json);

}  // namespace gaitcycle::cli
