#pragma once
// Internal: integrates one phase of a hybrid model with the dense-output DOP853 stepper
// (dop853_stepper.hpp), optionally with the variational equations, either until the
// phase's guard event (located on the 7th-order dense output) or for a fixed duration.

#include <Eigen/Core>

#include "gaitcycle/hybrid_model.hpp"
#include "gaitcycle/simulation.hpp"

namespace gaitcycle::detail {

struct PhaseRequest {
  int phase = 0;
  Sensitivity sensitivity = Sensitivity::kNone;
  double fixed_duration = -1.0;  ///< >= 0: integrate exactly this long, no event search
  const TrajectoryRecorder* recorder = nullptr;
  double time_offset = 0.0;  ///< absolute time of the phase start (labels only)
  int step = 0;              ///< step index (labels only)
};

struct PhaseRun {
  StepStatus status = StepStatus::kIntegrationFailed;  ///< kCompleted: event or end reached
  std::string message;
  double duration = 0.0;  ///< phase time at the event / end / failure
  Eigen::VectorXd x;      ///< state there
  Eigen::MatrixXd Phi;    ///< n x n, d x / d x0 along the flow (no event correction)
  Eigen::MatrixXd Phip;   ///< n x m, d x / d p along the flow
  Eigen::VectorXd f;      ///< fixed durations: f(x, p) at the end (the stepper's FSAL stage)
};

PhaseRun integrate_phase(const HybridModel& model, const Eigen::VectorXd& x0,
                         const Eigen::VectorXd& p, const PhaseRequest& request,
                         const IntegratorOptions& options);

}  // namespace gaitcycle::detail
