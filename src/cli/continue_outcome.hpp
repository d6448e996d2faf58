#pragma once
// What `continue` computes, apart from how it is shown: continue_command.cpp prints and
// writes it, the Python bindings return it (python/src/branch_binding.cpp). Checks and
// messages name the CLI's flags; the bindings write them as keywords.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gaitcycle/cascade.hpp"
#include "gaitcycle/continuation.hpp"
#include "gaitcycle/problem.hpp"
#include "gaitcycle/stop.hpp"

namespace gaitcycle::cli {

/// What `continue` is asked, its flags parsed (unset: the problem file's, else the default).
struct ContinueRequest {
  std::optional<std::string> param;
  std::optional<double> from, to;
  std::optional<double> step, min_step, max_step;
  std::string method;  ///< "", "arclength" or "natural"
  std::optional<int> cycle_steps;
  std::optional<int> cascade;  ///< follow period doublings up to this many steps per cycle
  std::optional<Eigen::VectorXd> state;  ///< the start guess (else the file's guess.state)
};

struct PreparedContinuation {
  ContinuationOptions options;
  int cascade = 1;
};

/// The problem's "continuation" section overridden by the request, checked; sets the
/// continued parameter of `problem` to its start value. Throws InvalidInput.
PreparedContinuation prepare_continuation(Problem& problem, const ContinueRequest& request);

struct ContinueOutcome {
  bool ok = false;      ///< a branch started
  std::string failure;  ///< why not (no start gait), when !ok
  /// A stop ended the search for the start gait (no branch) or a branch early.
  bool interrupted = false;
  std::vector<CascadeBranch> branches;
};

/// The start gait (near the guess, else the search's last stable one), then the cascade
/// of branches; `should_stop` (may be empty) ends either early.
ContinueOutcome compute_continuation(const Problem& problem, const ContinueRequest& request,
                                     PreparedContinuation prepared, const StopRequest& should_stop);

/// `continue --json`'s object: every branch with its points and bifurcations.
nlohmann::ordered_json branches_json(const Problem& problem, const std::vector<CascadeBranch>& branches,
                                     const std::string& parameter);

/// The branches as CSV rows (`continue --out FILE.csv`).
std::string branches_csv(const Problem& problem, const std::vector<CascadeBranch>& branches,
                         const std::string& parameter);

}  // namespace gaitcycle::cli
