#pragma once
/// @file
/// Event-accurate simulation of a hybrid walker, optionally carrying the variational
/// equations so that the step map P and its exact Jacobians come out of one integration.
///
/// Integration: Dormand and Prince's 8(5,3) pair with its 7th-order dense output (DOP853,
/// Hairer, Norsett and Wanner, as their dop853.f), written as an odeint-style stepper. The
/// error is controlled on the state: the variational equations ride along on the same
/// steps, so a step's states and event times are the same whether or not sensitivities
/// are asked for, and the sensitivities are the exact derivatives of that discrete flow.
/// Events: after every accepted step the guard is checked for a sign change in the phase's
/// direction, and for a dip through zero and back inside the step (a minimum of the guard,
/// found with Brent's method on the dense output, when the guard's time derivative, from
/// the stepper's own f at the step's ends, changes sign across the step); the event time
/// is refined with TOMS 748 on the dense output. A zero at the very start of a phase (each
/// step starts on the heel-strike guard) is the one being left, not an event; zeros the
/// model does not admit (mid-stance scuff) are skipped.
///
/// Sensitivities: at an event at time tau with pre-event state x-,
/// @verbatim
///   dtau/dx0 = -(g_x Phi) / (g_x f),   dx-/dx0 = (I - f g_x / (g_x f)) Phi,
///   dx+/dx0 = Delta_x dx-/dx0,
/// @endverbatim
/// i.e. the saltation of the flow onto the guard followed by the reset; phases compose.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/hybrid_model.hpp"
#include "gaitcycle/stop.hpp"

namespace gaitcycle {

/// Integrator settings. Defaults are the documented tolerances of the project.
struct IntegratorOptions {
  /// The tolerances keep the meaning they had with Boost.Odeint's Dormand-Prince 5(4)
  /// (the project's first integrator, against which every accuracy in the tests and the
  /// README was set): DOP853 runs at kToleranceScale times them, with the max norm over the
  /// state, which makes the step map's fixed point at least as accurate as Dormand-Prince
  /// 5's at the nominal tolerance (README, "Integration"); DOP853 at the nominal values
  /// alone was up to 10x less accurate at 1e-8 to 1e-11, erratically.
  static constexpr double kToleranceScale = 0.25;
  /// Absolute error tolerance (per step, on the state), at least 1e-15: finer cannot be
  /// met in double arithmetic where a state crosses zero.
  double abs_tol = 1e-10;
  /// Relative error tolerance (per step, on the state), at least 1e-15 (a few units of
  /// double rounding).
  double rel_tol = 1e-10;
  double max_phase_time = 30.0;  ///< a phase longer than this without an event is a fall
  double initial_dt = 1e-3;      ///< first trial step of each phase
  double max_dt = 0.0;           ///< upper bound on the step (0: none)
  /// Recorder sampling: every output_dt (at least 1e-9) of phase time on the dense output,
  /// with each phase's start and end (the samples do not depend on the integrator's
  /// steps); 0: the end of every accepted integrator step.
  double output_dt = 0.0;
  /// Integrator steps per phase at most; more ends the step with
  /// StepStatus::kIntegrationFailed and a message saying so. The built-in walkers need
  /// ~9e4 for a whole 30-unit phase at the finest tolerance and stiffest accepted legs.
  int max_steps = 1000000;
  /// Throws InvalidInput naming the offending field ("integrator.rel_tol = ...").
  void validate() const;
};

/// Which derivatives simulate_step() carries along with the state.
enum class Sensitivity {
  kNone,                ///< states only
  kState,               ///< and d/dx0
  kStateAndParameters,  ///< and d/dp
};

/// How a simulated step ended.
enum class StepStatus {
  kCompleted,          ///< every phase ended in an admitted event
  kFellForward,        ///< the model's fall check fired (forward)
  kFellBackward,       ///< the model's fall check fired (backward)
  kNoEvent,            ///< no event within IntegratorOptions::max_phase_time
  kNonFinite,          ///< the state became NaN or infinite
  kIntegrationFailed,  ///< the integrator could not meet its tolerance
};

/// Short identifier, e.g. "fell_forward".
const char* to_string(StepStatus status);

/// One event: the phase it ended, its absolute time, the states around the reset.
struct Event {
  int step = 0;             ///< step index (as labelled by the caller)
  int phase = 0;            ///< the phase the event ended
  double time = 0.0;        ///< absolute time of the event
  Eigen::VectorXd x_minus;  ///< state just before the reset (the phase's n_k)
  /// State just after it: the next phase's n_k+1, or, after the last phase, the section
  /// state (n; phase 0 then starts from HybridModel::enter of it).
  Eigen::VectorXd x_plus;
};

/// One point of a recorded trajectory.
struct TrajectorySample {
  double time;      ///< absolute time
  int step;         ///< step index
  int phase;        ///< phase index
  const double* x;  ///< the phase's n_k values, valid during the callback only
  int dim;          ///< n_k
};
/// Called for every recorded sample (from the simulating thread).
using TrajectoryRecorder = std::function<void(const TrajectorySample&)>;

/// The outcome of one step (all phases) from x0.
struct StepResult {
  StepStatus status = StepStatus::kIntegrationFailed;  ///< how the step ended
  std::string message;       ///< what happened, with phase and time for failures
  int phase_reached = 0;     ///< phase in which the step ended or failed
  double failure_time = 0.0; ///< time since the step's start at which it failed
  Eigen::VectorXd x_end;     ///< after the last reset: P(x0); state at failure otherwise
  double period = 0.0;       ///< sum of the phase durations
  std::vector<double> phase_durations;  ///< one per phase completed
  std::vector<Event> events;            ///< one per phase completed
  // Exact sensitivities (filled when requested and the step completed):
  Eigen::MatrixXd dP_dx;     ///< n x n: Jacobian of the step map
  Eigen::RowVectorXd dT_dx;  ///< 1 x n: of the period
  Eigen::MatrixXd dP_dp;     ///< n x m (kStateAndParameters)
  Eigen::RowVectorXd dT_dp;  ///< 1 x m (kStateAndParameters)
  /// n x (n - 1) orthonormal basis of the section's tangent space at x_end (the reset's
  /// image of the last guard's tangent space), filled with the sensitivities: the step
  /// map sends every state into it, so its restriction there carries the multipliers.
  Eigen::MatrixXd section_basis;
  /// Smallest |g_x f| over the step's events: near 0 the crossing is grazing and the
  /// Jacobians are ill-conditioned.
  double min_guard_speed = 0.0;
  /// Whether every phase ended in an admitted event (status kCompleted).
  bool completed() const { return status == StepStatus::kCompleted; }
};

/// Simulates one step (every phase, from phase 0) from x0 with parameters p.
/// `time` and `step` only label the events and recorded samples.
StepResult simulate_step(const HybridModel& model, const Eigen::VectorXd& x0,
                         const Eigen::VectorXd& p, const IntegratorOptions& options,
                         Sensitivity sensitivity = Sensitivity::kNone,
                         const TrajectoryRecorder* recorder = nullptr, double time = 0.0,
                         int step = 0);

/// The outcome of a walk of several steps.
struct WalkResult {
  StepStatus status = StepStatus::kCompleted;  ///< of the last step attempted
  std::string message;       ///< what happened, with step, phase and time for a fall
  /// The walk was stopped by its StopRequest before all steps were taken (the steps
  /// taken are complete and reported; status is that of the last one).
  bool interrupted = false;
  int steps_completed = 0;   ///< steps that ended in their last event
  double time = 0.0;         ///< time at the end (or at the failure)
  Eigen::VectorXd x_end;     ///< state at the end (or at the failure), size n
  std::vector<Event> events;         ///< every event, in order
  std::vector<double> step_periods;  ///< one per completed step
  /// Whether every step was completed (status kCompleted).
  bool completed() const { return status == StepStatus::kCompleted; }
};

/// Simulates up to `steps` consecutive steps, stopping at the first failure (a fall), or
/// before a step when `should_stop` returns true (then WalkResult::interrupted).
WalkResult simulate_walk(const HybridModel& model, const Eigen::VectorXd& x0,
                         const Eigen::VectorXd& p, int steps, const IntegratorOptions& options,
                         const TrajectoryRecorder* recorder = nullptr,
                         const StopRequest& should_stop = {});

/// Checks that x has the model's state size and finite entries, and p the parameter size
/// with every parameter inside its declared range and no HybridModel::parameter_conflict;
/// throws InvalidInput naming `what` (or the parameter) otherwise. Every solver calls it.
void check_dimensions(const HybridModel& model, const Eigen::VectorXd& x,
                      const Eigen::VectorXd& p, const std::string& what);

}  // namespace gaitcycle
