#pragma once
// Shared pieces of the gaitcycle subcommands: exit codes, flag parsing, the initial state.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "gaitcycle/model_registry.hpp"
#include "gaitcycle/problem.hpp"
#include "atomic_file_writer.hpp"
#include "output_path.hpp"

namespace gaitcycle::cli {

enum ExitCode : int {
  kExitOk = 0,
  kExitNoGait = 1,        ///< the solver did not converge, or the guess falls
  kExitInvalidInput = 2,  ///< bad flag, file, field or value
  kExitInternal = 3,      ///< a bug: please report it
  // 130 and 143 (interrupted by SIGINT, SIGTERM): stop_signal.hpp
};

/// The registry the CLI resolves model names with (the built-in walkers).
const ModelRegistry& cli_registry();

/// Parses repeated `--set NAME=VALUE` arguments (each value a finite number).
ParameterOverrides parse_overrides(const std::vector<std::string>& sets);

/// Parses `--state x1,x2,...`: exactly n comma-separated finite numbers, none empty.
Eigen::VectorXd parse_state(const std::string& text, int n, const std::string& flag);

/// The initial state: `--state` if given, else the problem file's guess.state.
Eigen::VectorXd initial_state(const Problem& problem, const std::optional<std::string>& state_flag);

/// `--plot DIR` as given: InvalidInput if DIR is empty (the folder's checks follow).
void require_plot_folder(const std::string& dir);

}  // namespace gaitcycle::cli
