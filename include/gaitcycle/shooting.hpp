#pragma once
/// @file
/// A period-one gait as a multiple-shooting nonlinear program, and its solution by Ipopt.
///
/// Variables z: for each phase k = 0..K-1 and segment j = 0..N-1 the segment's initial
/// state s_kj (n_k values; s_00 is the section state, n values, and phase 0 starts from its
/// entry map E(s_00)), then the K phase durations tau_k (each segment of phase k lasts
/// tau_k / N). Constraints c(z) = 0, per phase k, in this order:
/// @verbatim
///   continuity  phi_k(s_kj, tau_k / N) - s_k,j+1 = 0        j = 0..N-2   (n_k each)
///   guard       g_k(x_k)                       = 0        x_k = phi_k(s_k,N-1, tau_k / N)
///   reset       Delta_k(x_k) - s_k+1,0         = 0        (n_k+1; phase K closes onto s_00)
/// @endverbatim
/// so there are exactly as many constraints as variables; the cycle closes through the
/// impact map. Jacobian blocks come from the segments' variational equations
/// (d phi / d s = Phi, d phi / d tau_k = f / N) and the AutoDiff Jacobians of guards and
/// resets; the sparsity pattern is fixed. Objective: none by default, or a least-squares
/// pull toward a reference state and/or period that selects among several gaits.
///
/// The NLP does not know the event semantics (direction, admissibility, "first crossing").
/// A solution is therefore checked afterwards by the event-locating simulator: the step
/// from s_00 must end at the same period and state; if it does not (the NLP found a guard
/// zero that is not the first admissible heel strike, e.g. through the mid-stance scuff),
/// the solution is reported as spurious, never as a gait.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/hybrid_model.hpp"
#include "gaitcycle/simulation.hpp"

namespace gaitcycle {

/// Optional least-squares objective: weight/2 (|s_00 - state|^2 + (sum tau - period)^2).
struct ShootingReference {
  std::optional<Eigen::VectorXd> state;  ///< pull s_00 toward this
  std::optional<double> period;          ///< pull sum(tau) toward this
  double weight = 1.0;  ///< weight of the pull (> 0)
};

/// Layout, bounds, constraints and exact sparse Jacobian of the shooting NLP. Independent
/// of any NLP solver (the Ipopt adapter lives in src/). Its const methods keep no state,
/// so they may be called concurrently; it refers to `model`, which must outlive it (a
/// temporary model is refused at compile time).
class MultipleShootingProblem {
 public:
  /// The optional objective's reference.
  using Reference = ShootingReference;

  /// With `guards` false the guard rows are left out: K degrees of freedom remain (the
  /// phase durations of closed flow-then-reset orbits), for the objective to choose from.
  MultipleShootingProblem(const HybridModel& model, Eigen::VectorXd params, int segments,
                          IntegratorOptions integrator, double min_phase_duration,
                          double max_phase_duration, Reference reference = {},
                          bool guards = true);
  /// The problem refers to its model: a temporary would dangle, so it is refused.
  MultipleShootingProblem(const HybridModel&& model, Eigen::VectorXd params, int segments,
                          IntegratorOptions integrator, double min_phase_duration,
                          double max_phase_duration, Reference reference = {},
                          bool guards = true) = delete;

  /// K, the phases per step.
  int phases() const { return phases_; }
  /// N, the segments per phase.
  int segments() const { return segments_; }
  /// n, the section's state dimension (of s_00, the fixed point).
  int state_dim() const { return n_; }
  /// Size of z: the segment states (s_00 in the section's n coordinates, every other one
  /// in its phase's n_k) and the K durations.
  int variable_count() const { return variable_count_; }
  /// Size of c(z): the variable count, less K without the guard rows.
  int constraint_count() const { return variable_count() - (guards_ ? 0 : phases_); }
  /// Index in z of s_(phase, segment), the first of its segment_dim entries.
  int state_index(int phase, int segment) const { return offsets_[phase * segments_ + segment]; }
  /// Size of s_(phase, segment): n for s_00 (phase 0 starts from its entry map), else n_k.
  int segment_dim(int phase, int segment) const {
    return dims_[phase * segments_ + segment];
  }
  /// Index in z of tau_phase.
  int duration_index(int phase) const { return variable_count_ - phases_ + phase; }

  /// Variable bounds (state bounds of the model, duration bounds), each of the variable
  /// count; -/+infinity where unbounded.
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;

  /// Row of every Jacobian entry, in the order evaluate() fills values.
  const std::vector<int>& jacobian_rows() const { return rows_; }
  /// Column of every Jacobian entry, in the same order.
  const std::vector<int>& jacobian_cols() const { return cols_; }

  /// c(z) and (if jacobian != nullptr) the Jacobian values. Returns false, with `error`
  /// set, when a segment cannot be integrated (the solver should shorten its step).
  bool evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& c, double* jacobian,
                std::string* error = nullptr) const;

  /// The least-squares objective at z (0 without a reference).
  double objective(const Eigen::VectorXd& z) const;
  /// Its gradient at z (resized to the variable count).
  void objective_gradient(const Eigen::VectorXd& z, Eigen::VectorXd& grad) const;
  /// Whether a reference state or period is set.
  bool has_objective() const { return reference_.state || reference_.period; }

  /// Initial variables from a guess: roll the phases out from `x0` (phase k for
  /// durations[k]), the segment starts sampled along the way.
  Eigen::VectorXd initial_point(const Eigen::VectorXd& x0,
                                const std::vector<double>& durations) const;

  /// The objective's reference.
  const Reference& reference() const { return reference_; }

 private:
  const HybridModel& model_;
  Eigen::VectorXd p_;
  int n_, phases_, segments_;
  IntegratorOptions integrator_;
  double min_duration_, max_duration_;
  Reference reference_;
  bool guards_;
  std::vector<int> rows_, cols_;
  std::vector<int> slots_;  ///< value slot of every entry evaluate() emits, in order
  std::vector<int> offsets_, dims_;  ///< of every segment start, phase-major
  int variable_count_ = 0;
};

/// A value for an Ipopt option, passed through by name (e.g. {"tol", 1e-10}).
using IpoptOptionValue = std::variant<int, double, std::string>;

/// Settings of solve_gait_multiple_shooting().
struct ShootingOptions {
  int segments = 4;                 ///< N per phase; 1 is single shooting
  double min_phase_duration = 1e-3; ///< lower bound on every tau_k
  double max_phase_duration = 0.0;  ///< upper bound (0: IntegratorOptions::max_phase_time)
  /// Accept the NLP solution when the event simulation from s_00 reproduces it to this
  /// (max |P(x) - x| and |T_event - sum tau|).
  double verify_tolerance = 1e-8;
  ShootingReference reference;      ///< optional pull toward a state and/or period
  /// The guess is the question. First Newton on the step map and the square problem alone
  /// (at most 10 Ipopt iterations) from the guess: when they reach the same gait, not far
  /// from the guess (compare_with_guess) nor off the period asked for, that is the answer. Otherwise the solve is anchored: the reference pull toward the guess's
  /// state and period (the two-stage solve: the closed orbit nearest the guess, then the
  /// square problem from it); and of the gaits found the one that fits the guess best
  /// answers (period within 5% of the one asked for, then distance; Newton's gait solved
  /// again by the square problem, and only in place of a worse gait Ipopt found). The
  /// message names the route. Measured over the sweep reference (173 single-swing gaits,
  /// guesses 1% off, SweepReach.*): the square solve alone reached 152, mostly landing on
  /// the neighbouring gait; always anchored, 170; these routes, 173 (the first answering
  /// for 151). Not used when `reference` is set (the user's own pull); false: the square
  /// solve alone.
  bool anchor_to_guess = true;
  /// Ipopt options applied after gaitcycle's defaults (tol and constr_viol_tol 1e-12,
  /// acceptable_tol and acceptable_constr_viol_tol 1e-9, max_iter 200, max_cpu_time 60
  /// (wall clock, the solve's Ipopt runs together; a solve takes milliseconds: this bounds a pathological one), print_level 0,
  /// mumps_mem_percent 100, min_refinement_steps 0 (see README, Benchmarks),
  /// hessian_approximation exact, where "exact" is the objective's Hessian without the
  /// constraints' curvature sum(lambda_i H_i), which vanishes at a feasible point of the
  /// square problem; "limited-memory" is L-BFGS). Any option Ipopt knows; an option Ipopt
  /// rejects is InvalidInput naming it (see check_ipopt_options). Ipopt's console output
  /// (print_level > 0) goes to standard error, never to standard output; its
  /// `output_file` option writes a file as usual.
  std::vector<std::pair<std::string, IpoptOptionValue>> ipopt;
  void validate() const;  ///< throws InvalidInput naming the field
};

/// Throws InvalidInput naming the first of `options` that Ipopt rejects: an unknown
/// option, a wrong type or value, or one it cannot use on this machine (linear_solver ma27
/// without the HSL library, which Ipopt reports only when a solve starts). Runs Ipopt once
/// on a one-variable problem (and once per option to tell which, if that fails); takes the
/// Ipopt lock. A solve with such options throws InvalidInput too, without naming the option.
void check_ipopt_options(const std::vector<std::pair<std::string, IpoptOptionValue>>& options);

/// How a multiple-shooting solve ended.
enum class ShootingStatus {
  kConverged,     ///< Ipopt converged and the event simulation confirms the gait
  kNotConverged,  ///< Ipopt stopped without a solution
  kSpurious,      ///< Ipopt's point is not a real gait (event check failed)
  kGuessFailed,   ///< no usable initial point could be made from the guess
};

/// Short identifier, e.g. "converged".
const char* to_string(ShootingStatus status);

/// The outcome of solve_gait_multiple_shooting().
struct ShootingResult {
  ShootingStatus status = ShootingStatus::kNotConverged;  ///< how the solve ended
  std::string message;          ///< what happened, for people
  std::string ipopt_status;     ///< Ipopt's own return status, e.g. "Solve_Succeeded"
  int iterations = 0;           ///< Ipopt iterations
  double seconds = 0.0;         ///< wall-clock time, waiting for the Ipopt lock included
  double constraint_violation = 0.0;  ///< max |c(z)| at Ipopt's last point
  Eigen::VectorXd x;                  ///< s_00: the fixed point on the section (size n)
  double period = 0.0;                ///< sum of the phase durations
  std::vector<double> phase_durations;  ///< tau_k, K of them
  std::vector<Eigen::VectorXd> segment_states;  ///< K * N initial states, phase-major
  double residual = 0.0;     ///< max |P(x) - x| of the event simulation from x
  Eigen::MatrixXd dP_dx;     ///< n x n step-map Jacobian at x (event simulation)
  Eigen::MatrixXd section_basis;  ///< the section's tangent space at x (StepResult's)
  /// Whether x is a verified gait (status kConverged).
  bool converged() const { return status == ShootingStatus::kConverged; }
};

/// Solves for a period-one gait from a guess state and period. Phase durations of a
/// multi-phase model are taken from an event simulation of the guess when it completes
/// (rescaled to the period guess), else the period is split evenly. `guess` has size n,
/// `p` size m, `period_guess` > 0.
/// Safe to call from several threads: the Ipopt part of concurrent solves is serialised
/// by a process-wide lock (Debian's sequential MUMPS is not reentrant), so those solves
/// take turns. Throws InvalidInput on bad options (an Ipopt option Ipopt rejects too).
ShootingResult solve_gait_multiple_shooting(const HybridModel& model, const Eigen::VectorXd& guess,
                                            double period_guess, const Eigen::VectorXd& p,
                                            const ShootingOptions& options,
                                            const IntegratorOptions& integrator);

/// The same with the period and every phase duration taken from an event simulation of
/// the guess, so that the initial segments lie on the guess's own step. A guess whose step
/// does not complete (it falls) gives kGuessFailed: its period is unknown.
ShootingResult solve_gait_multiple_shooting(const HybridModel& model, const Eigen::VectorXd& guess,
                                            const Eigen::VectorXd& p, const ShootingOptions& options,
                                            const IntegratorOptions& integrator);

}  // namespace gaitcycle
