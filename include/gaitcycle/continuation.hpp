#pragma once
/// @file
/// Following a gait as a named parameter changes: natural-parameter continuation (secant
/// predictor, Newton corrector at fixed parameter) or pseudo-arclength continuation, which
/// passes through folds. Both solve P(x; lambda) - x = 0 with the exact Jacobian
/// [DP - I, dP/dlambda] from the variational equations; step sizes adapt (halve on a
/// failed or slow corrector, grow on easy ones, within [min_step, max_step]).
///
/// Along the branch three test functions of the multipliers mu_i of the map on the section
/// are watched; a sign change between two points is located (TOMS 748 along the arclength
/// of the secant, each evaluation a corrector solve) to 1e-9 in arclength:
/// @verbatim
///   fold              det(B - I)   = prod(mu_i - 1)            (a multiplier at +1)
///   period doubling   det(B + I)   = prod(mu_i + 1)            (a multiplier at -1)
///   Neimark-Sacker    prod_{i<j}(mu_i mu_j - 1)                (a complex pair on |mu| = 1;
///                     a real reciprocal pair gives a zero too, and is not reported)
/// @endverbatim
/// Period-k gaits are followed as fixed points of the k-step map (RepeatedStepModel).

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/feasibility.hpp"
#include "gaitcycle/gait_measures.hpp"
#include "gaitcycle/hybrid_model.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/simulation.hpp"
#include "gaitcycle/stop.hpp"

namespace gaitcycle {

/// How the branch is parametrised.
enum class ContinuationMethod {
  kNatural,    ///< steps in the parameter; stops at a fold
  kArclength,  ///< pseudo-arclength in (x, lambda); passes through folds
};

/// Settings of continue_gait().
struct ContinuationOptions {
  std::string parameter;  ///< name of the parameter to vary
  double from = 0.0;      ///< parameter value at the start (the guess is solved there)
  double to = 0.0;        ///< parameter value to reach
  ContinuationMethod method = ContinuationMethod::kArclength;  ///< branch parametrisation
  double step = 1e-3;      ///< first step (arclength in (x, lambda), or in lambda if natural)
  double min_step = 1e-7;  ///< give up below this
  double max_step = 2e-2;   ///< largest step (same measure as `step`)
  int max_points = 5000;    ///< branch points to compute at most
  int corrector_iterations = 8;  ///< Newton iterations per corrector before the step halves
  double tolerance = 1e-11;  ///< max |P(x) - x| at a branch point
  bool locate_bifurcations = true;  ///< locate folds, period doublings, Neimark-Sacker points
  int cycle_steps = 1;       ///< follow a period-k gait (k-step map)
  /// Assess each point's feasibility and gait measures (BranchPoint::feasibility, measures)
  /// as it is found: step simulations per point, so a stop request (polled between points)
  /// also bounds them, and a report written after a stop costs no more steps.
  bool assess_feasibility = false;
  /// Wall-clock limit of one branch: past it the branch ends (ContinuationStatus::kTimeLimit)
  /// with the points computed. A shipped problem's branch takes well under a second.
  double max_seconds = 3600.0;
  /// Polled before every point (and inside bifurcation location); true ends the branch
  /// with the points computed (ContinuationStatus::kInterrupted), and a cascade starts no
  /// further branch. See stop.hpp.
  StopRequest should_stop;
  /// If set (size n + 1: state, parameter), the first step heads away from this point (a
  /// branch born at a period doubling starts with a nearly vertical tangent).
  Eigen::VectorXd away_from;
  void validate() const;     ///< throws InvalidInput naming the field
};

/// One point of a computed branch.
struct BranchPoint {
  double parameter = 0.0;              ///< value of the continued parameter
  Eigen::VectorXd x;                   ///< fixed point of the k-step map (first section state)
  double period = 0.0;                 ///< of the k steps
  std::vector<double> step_periods;    ///< each of the k steps
  Eigen::VectorXcd multipliers;        ///< of the k-step map on the section, by modulus
  double max_abs_multiplier = 0.0;     ///< largest |multiplier|
  bool stable = false;                 ///< every multiplier strictly inside the unit circle
  /// The multipliers' eigenvectors on the section, a column each (Stability's
  /// section_eigenvectors); empty if the step did not complete.
  Eigen::MatrixXcd eigenvectors;
  /// Set when ContinuationOptions::assess_feasibility asked for it.
  std::optional<Feasibility> feasibility;
  /// Step length, speed and costs (gait_measures.hpp), set with the feasibility.
  std::optional<GaitMeasures> measures;
};

/// Which multiplier crosses the unit circle.
enum class BifurcationType {
  kFold,            ///< a multiplier at +1
  kPeriodDoubling,  ///< a multiplier at -1
  kNeimarkSacker,   ///< a complex pair on the unit circle
};
/// "fold", "period_doubling" or "neimark_sacker".
const char* to_string(BifurcationType type);

/// A bifurcation located on a branch.
struct Bifurcation {
  BifurcationType type;  ///< what crosses the unit circle
  BranchPoint point;  ///< the located point
};

/// Why continue_gait() stopped.
enum class ContinuationStatus {
  kReachedEnd,     ///< the branch reached `to`
  kLeftRange,      ///< it turned back (a fold) and left [from, to] on the near side
  kStepTooSmall,   ///< the corrector failed down to min_step (the gait ends or falls)
  kMaxPoints,      ///< ContinuationOptions::max_points reached
  kStartFailed,    ///< no gait at `from` near the start guess
  kInterrupted,    ///< ContinuationOptions::should_stop asked to stop
  kTimeLimit,      ///< ContinuationOptions::max_seconds passed
};
/// Short identifier, e.g. "reached_end".
const char* to_string(ContinuationStatus status);

/// The branch computed by continue_gait().
struct ContinuationResult {
  ContinuationStatus status = ContinuationStatus::kStartFailed;  ///< why it stopped
  std::string message;                    ///< what happened, for people
  std::vector<BranchPoint> points;        ///< in the order computed, from `from`
  std::vector<Bifurcation> bifurcations;  ///< located between consecutive points, in order
  int corrector_failures = 0;             ///< corrector solves that failed (step then halved)
  double seconds = 0.0;                   ///< wall-clock time
};

/// Follows the gait near `guess` (size n; solved first at parameter = from) toward `to`;
/// `p` (size m) holds every parameter, the continued one's entry replaced along the
/// branch. The model is shared, not copied. Throws
/// InvalidInput on bad options or sizes; a failed start is ContinuationStatus::kStartFailed.
ContinuationResult continue_gait(std::shared_ptr<const HybridModel> model,
                                 const Eigen::VectorXd& guess, const Eigen::VectorXd& p,
                                 const ContinuationOptions& options,
                                 const IntegratorOptions& integrator);

/// Fills a branch point (multipliers, step periods) for a fixed point x of the k-step map.
BranchPoint make_branch_point(const HybridModel& k_step_model, const Eigen::VectorXd& x,
                              const Eigen::VectorXd& p, double parameter,
                              const IntegratorOptions& integrator);

/// The period-2k gait born at a period doubling of a period-k branch: Newton on the 2k-step
/// map from the k-cycle perturbed along the eigenvector of its multiplier near -1, at the
/// parameter nudged to either side by `nudge` (and 3 nudge): well short of the next doubling
/// (in a cascade the intervals shrink by Feigenbaum's 4.67). Of the genuine period-2k
/// solutions, the one whose leading multiplier is nearest +1 is taken: at its birth the
/// doubled cycle has a multiplier at +1 (the square of the flip); x is the point of its
/// orbit nearest the doubling's. ok = false (with the reason) if none.
struct BranchSwitch {
  bool ok = false;         ///< a period-2k gait was found
  std::string message;     ///< what happened (the reason if not ok)
  Eigen::VectorXd x;       ///< its fixed point of the 2k-step map (size n)
  double parameter = 0.0;  ///< the parameter value it was found at
  int cycle_steps = 0;     ///< 2k
};
/// Switches from the period-k branch at `period_doubling` to the period-2k one (see
/// BranchSwitch): `parameter_index` is the continued parameter's index in `p` (size m),
/// `cycle_steps` = k, `direction` (+1 or -1) the side of the doubling (in the parameter)
/// tried first.
BranchSwitch switch_at_period_doubling(std::shared_ptr<const HybridModel> model,
                                       const Bifurcation& period_doubling, const Eigen::VectorXd& p,
                                       int parameter_index, int cycle_steps, double direction,
                                       const IntegratorOptions& integrator, double nudge = 1e-4);

/// A period-k gait from a guess, by Newton on the k-step map. A solution whose minimal
/// period is a proper divisor d of k (a period-d gait traversed k/d times) is not one:
/// then the search restarts from that gait perturbed along the eigenvector of its d-step
/// multiplier nearest -1. `message` says what happened.
FixedPointResult find_period_k_gait(std::shared_ptr<const HybridModel> model,
                                    const Eigen::VectorXd& guess, const Eigen::VectorXd& p, int k,
                                    const NewtonOptions& newton, const IntegratorOptions& integrator);

/// Smallest d dividing k with |P^d(x) - x| <= tolerance (k itself if none smaller).
int minimal_period(const HybridModel& base, const Eigen::VectorXd& x, const Eigen::VectorXd& p,
                   int k, double tolerance, const IntegratorOptions& integrator);

}  // namespace gaitcycle
