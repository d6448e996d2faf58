#pragma once
/// @file
/// Every period-one gait in a box, without a hand-made guess.
///
/// Minima of the periodicity defect of the step map, |P(x) - x|^2 (a fall scores a large
/// penalty that shrinks the longer the step lasted), are sought over a box of states with
/// NLopt: by default a multistart of BOBYQA from a scrambled Sobol set (deterministic for a
/// given seed), or NLopt's MLSL (low-discrepancy) or CRS2 global algorithms. Every local
/// minimum whose defect is small is polished with the Ipopt multiple-shooting solver, whose
/// answer is checked by the event simulation as always; duplicates (the same fixed point
/// within a tolerance) are dropped, and the distinct gaits are returned by period.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/hybrid_model.hpp"
#include "gaitcycle/shooting.hpp"
#include "gaitcycle/simulation.hpp"
#include "gaitcycle/stability.hpp"
#include "gaitcycle/stop.hpp"

namespace gaitcycle {

/// How the state box is searched for minima of the periodicity defect.
enum class SearchAlgorithm {
  kMultistartBobyqa,      ///< Sobol starts, BOBYQA from each (default)
  kMultistartNelderMead,  ///< Sobol starts, Nelder-Mead from each
  kMlsl,                  ///< NLopt GN_MLSL_LDS with BOBYQA as its local optimiser
  kCrs2,                  ///< NLopt GN_CRS2_LM, its best point then polished
};

/// "multistart-bobyqa", "multistart-neldermead", "mlsl", "crs2"; parse throws InvalidInput.
const char* to_string(SearchAlgorithm algorithm);
/// The algorithm named by to_string(); throws InvalidInput listing the names otherwise.
SearchAlgorithm parse_search_algorithm(const std::string& name);

/// Settings of find_all_gaits().
struct SearchOptions {
  /// Box of states (size n each); empty: the model's ModelInfo::search_lower/upper.
  std::vector<double> lower;
  std::vector<double> upper;  ///< upper corner of the box (size n, or empty, like `lower`)
  SearchAlgorithm algorithm = SearchAlgorithm::kMultistartBobyqa;  ///< how the box is searched
  int starts = 64;               ///< start points (multistart) or samples per MLSL round
  /// Step-map evaluations per local search: enough for BOBYQA to converge onto strongly
  /// unstable gaits (|mu| ~ 10), whose defect is steep across their small basin; a search
  /// stopped short hands Newton a point from which it runs to a neighbouring gait.
  int local_evaluations = 600;
  int global_evaluations = 4000; ///< budget of the NLopt global algorithms
  unsigned seed = 1;             ///< which Sobol points / NLopt's random stream
  /// Threads for the multistart's starts (the calling thread among them; 0: as many as
  /// the hardware runs at once). The result is the same for any count. Ipopt polishes
  /// take turns whatever the count (its lock, shooting.hpp); MLSL and CRS2 run on one.
  int threads = 0;
  /// Local minima with max |P(x) - x| below this are polished.
  double candidate_defect = 2e-2;
  /// Two gaits are the same when their fixed points differ by less than this (max norm).
  double duplicate_tolerance = 1e-6;
  /// Wall-clock limit: past it no further start or polish begins, and the gaits found so
  /// far are returned (SearchResult::time_limit_reached). The default search takes
  /// 0.2-2 s; ten minutes bounds a search whose options would run for hours.
  double max_seconds = 600.0;
  /// Polled before every start and polish; true stops the search with the gaits found so
  /// far (SearchResult::interrupted). See stop.hpp.
  StopRequest should_stop;
  void validate(int state_dim) const;  ///< throws InvalidInput naming the field
};

/// A verified period-one gait.
struct Gait {
  Eigen::VectorXd x;  ///< fixed point on the section (size n)
  double period = 0.0;                  ///< step period (dimensionless time)
  std::vector<double> phase_durations;  ///< one per phase, summing to `period`
  double residual = 0.0;  ///< max |P(x) - x| of the event simulation
  Eigen::MatrixXd dP_dx;  ///< n x n step-map Jacobian at x
  Stability stability;    ///< multipliers of dP_dx
};

/// The gaits found by find_all_gaits() and what the search did.
struct SearchResult {
  std::vector<Gait> gaits;  ///< distinct, by increasing period
  int newton_starts = 0;    ///< starts from which Newton converged directly
  int local_searches = 0;   ///< local minimisations run
  int map_evaluations = 0;  ///< step simulations by the search
  int falls = 0;            ///< of which fell or failed
  int candidates = 0;       ///< minima below candidate_defect
  int polished = 0;         ///< candidates handed to Ipopt (the rest were next to a gait)
  int polish_failures = 0;  ///< polished candidates that did not become a gait
  int duplicates = 0;       ///< candidates that gave a gait already found
  double seconds = 0.0;     ///< wall-clock time
  std::string message;      ///< e.g. "no period-one gait found" with the statistics
  /// Stopped by SearchOptions::should_stop: `gaits` holds those verified before the stop.
  bool interrupted = false;
  /// Stopped at SearchOptions::max_seconds: `gaits` holds those verified before it.
  bool time_limit_reached = false;
};

/// What a search region without states means, first in words for people (the built-in
/// walkers' regions are empty where the slope supplies no energy).
inline constexpr const char* kEmptySearchRegion =
    "no passive gait exists at these parameters (for the walkers: a level or uphill slope, "
    "which supplies no energy): the search region holds no state";

/// Whether the search region of `options` (the box given, else the model's own, else its
/// static box) holds any section state at parameters p (size m); true when the model has
/// no region (nothing is known). Throws InvalidInput on a p of the wrong size.
bool search_region_holds_states(const HybridModel& model, const Eigen::VectorXd& p,
                                const SearchOptions& options);

/// Every period-one gait of `model` at parameters `p` (size m) in the box of `options`
/// (see the file's description); each candidate is polished by
/// solve_gait_multiple_shooting() with `polish`. Deterministic for a given seed, also when
/// several searches run concurrently (MLSL and CRS2 then take turns, as Ipopt polishes do).
/// Throws InvalidInput on bad options; finding nothing is an empty `gaits`.
SearchResult find_all_gaits(const HybridModel& model, const Eigen::VectorXd& p,
                            const SearchOptions& options, const ShootingOptions& polish,
                            const IntegratorOptions& integrator);

}  // namespace gaitcycle
