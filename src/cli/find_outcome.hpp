#pragma once
// What `find` computes, apart from how it is shown: find_command.cpp prints it, the Python
// bindings return it (python/src/solve_binding.cpp), so both give the same answers and the
// same messages by construction.

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "find_request.hpp"
#include "found_gait.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/problem.hpp"
#include "gaitcycle/stability.hpp"

namespace gaitcycle::cli {

/// Applies the request's seed and segments to `problem` and checks the request against
/// the problem (which warm start goes with which solver, --period, --cycle-steps, --all);
/// returns the warm start: the one asked for, else the guess if there is one, else search.
/// Throws InvalidInput naming the CLI's flags.
std::string prepare_find(Problem& problem, const FindRequest& request);

struct FindOutcome {
  bool ok = false;       ///< a gait (for `all`: at least one)
  std::string failure;   ///< why not, in the solver's or the search's words (when !ok)
  /// The gait (when ok and not `all`); on a failed solve the solver's last answer.
  std::optional<FoundGait> gait;
  /// Whose gait it is: the problem's model, or for cycle_steps K the K-step map (what
  /// the gait's JSON, report and pictures are written for; the JSON's "model" in `extra`
  /// names the walker).
  std::shared_ptr<const HybridModel> model;
  Stability stability;                 ///< the gait's
  nlohmann::ordered_json extra;        ///< members after the gait's own in its JSON
  std::string note;                    ///< what the answer's route or guess calls for, in lines
  std::string trailer;                 ///< the text report's last line, if any
  std::optional<SearchResult> search;  ///< when the search ran (`all`, or its warm start)
  nlohmann::ordered_json search_warm;  ///< the search as a warm start (JSON), when it ran
};

/// The problem as the outcome's gait is shown: `problem` with the outcome's model.
Problem shown_problem(const Problem& problem, const FindOutcome& outcome);

/// `find` on a prepared problem with the warm start prepare_find chose; `should_stop` (may
/// be empty) ends a search early (the outcome's search says so).
FindOutcome compute_find(const Problem& problem, const FindRequest& request,
                         const std::string& warm_start, const std::function<bool()>& should_stop);

}  // namespace gaitcycle::cli
