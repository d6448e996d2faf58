#include "gaitcycle/simulation.hpp"

#include <Eigen/SVD>

#include <cmath>
#include <limits>

#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "limits.hpp"
#include "phase_integrator.hpp"

namespace gaitcycle {

void IntegratorOptions::validate() const {
  using schema::check;
  check("integrator.abs_tol", abs_tol, limits::kAbsTol);
  check("integrator.rel_tol", rel_tol, limits::kRelTol);
  check("integrator.max_phase_time", max_phase_time, limits::kMaxPhaseTime);
  check("integrator.initial_dt", initial_dt, limits::kInitialDt);
  check("integrator.max_dt", max_dt, limits::kMaxDt);
  check("integrator.output_dt", output_dt, limits::kOutputDt);
  if (output_dt != 0.0 && output_dt < limits::kFinestOutputDt)
    schema::reject("integrator.output_dt", format_number(output_dt), limits::kOutputDt.accepted());
  check("integrator.max_steps", std::int64_t{max_steps}, limits::kMaxSteps);
}

const char* to_string(StepStatus status) {
  switch (status) {
    case StepStatus::kCompleted: return "completed";
    case StepStatus::kFellForward: return "fell_forward";
    case StepStatus::kFellBackward: return "fell_backward";
    case StepStatus::kNoEvent: return "no_event";
    case StepStatus::kNonFinite: return "non_finite";
    case StepStatus::kIntegrationFailed: return "integration_failed";
  }
  return "unknown";
}

void check_dimensions(const HybridModel& model, const Eigen::VectorXd& x,
                      const Eigen::VectorXd& p, const std::string& what) {
  const ModelInfo& info = model.info();
  if (x.size() != info.state_dim())
    throw InvalidInput(what + " has " + std::to_string(x.size()) + " components; model '" +
                       info.name + "' has state size " + std::to_string(info.state_dim()));
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw InvalidInput(what + " component " + std::to_string(i) + " (" + info.state_names[i] +
                         ") = " + format_number(x[i]) + ": must be finite");
  if (p.size() != info.parameter_count())
    throw InvalidInput("parameter vector has " + std::to_string(p.size()) + " entries; model '" +
                       info.name + "' has " + std::to_string(info.parameter_count()));
  for (int i = 0; i < info.parameter_count(); ++i)
    validate_parameter(info.parameters[i], p[i], info.name);
  const std::string conflict = model.parameter_conflict(p.data());
  if (!conflict.empty()) throw InvalidInput("model '" + info.name + "': " + conflict);
}

namespace {

// Orthonormal basis (n x (n - 1)) of the range of V (n x r, rank n - 1): its leading left
// singular vectors.
Eigen::MatrixXd leading_basis(const Eigen::MatrixXd& V) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(V, Eigen::ComputeFullU);
  return svd.matrixU().leftCols(V.rows() - 1);
}

}  // namespace

StepResult simulate_step(const HybridModel& model, const Eigen::VectorXd& x0,
                         const Eigen::VectorXd& p, const IntegratorOptions& options,
                         Sensitivity sensitivity, const TrajectoryRecorder* recorder, double time,
                         int step) {
  check_dimensions(model, x0, p, "initial state");
  options.validate();
  const ModelInfo& info = model.info();
  const int n = info.state_dim();
  const int m = info.parameter_count();
  const int K = info.phase_count();
  const bool with_x = sensitivity != Sensitivity::kNone;
  const bool with_p = sensitivity == Sensitivity::kStateAndParameters;

  StepResult result;
  // Phase 0 starts from E(x0); D and S are the derivatives of the current phase's start
  // state (n_k rows) with respect to x0 and p, dT and dTp those of the elapsed time.
  const int n0 = info.phase_dim(0);
  Eigen::VectorXd x(n0);
  Eigen::MatrixXd D(n0, n), S(n0, m);
  model.enter(x0.data(), p.data(), x.data(), with_x ? D.data() : nullptr,
              with_p ? S.data() : nullptr);
  Eigen::RowVectorXd dT = Eigen::RowVectorXd::Zero(n);
  Eigen::RowVectorXd dTp = Eigen::RowVectorXd::Zero(m);
  result.min_guard_speed = std::numeric_limits<double>::infinity();

  double elapsed = 0.0;
  for (int k = 0; k < K; ++k) {
    const int nk = info.phase_dim(k);
    const int next = k + 1 < K ? info.phase_dim(k + 1) : n;
    detail::PhaseRequest request;
    request.phase = k;
    request.sensitivity = sensitivity;
    request.recorder = recorder;
    request.time_offset = time + elapsed;
    request.step = step;
    detail::PhaseRun run = detail::integrate_phase(model, x, p, request, options);
    result.phase_reached = k;
    if (run.status != StepStatus::kCompleted) {
      result.status = run.status;
      result.message = "step " + std::to_string(step) + ": " + run.message;
      result.failure_time = elapsed + run.duration;
      result.x_end = run.x;
      result.period = elapsed + run.duration;
      return result;
    }
    const Eigen::VectorXd& xm = run.x;
    Eigen::VectorXd xplus(next);
    Eigen::MatrixXd Rx(next, nk), Rp(next, m);
    model.reset(k, xm.data(), p.data(), xplus.data(), with_x ? Rx.data() : nullptr,
                with_p ? Rp.data() : nullptr);
    if (with_x) {
      Eigen::VectorXd f(nk);
      Eigen::RowVectorXd gx(nk), gp(m);
      model.flow(k, xm.data(), p.data(), f.data(), nullptr, nullptr);
      model.guard(k, xm.data(), p.data(), gx.data(), with_p ? gp.data() : nullptr);
      const double speed = gx.dot(f);
      result.min_guard_speed = std::min(result.min_guard_speed, std::abs(speed));
      // Event-time sensitivity and the saltation of the flow onto the guard.
      const Eigen::RowVectorXd dtau_dz = -(gx * run.Phi) / speed;
      const Eigen::MatrixXd dxm_dz = run.Phi + f * dtau_dz;
      dT += dtau_dz * D;
      if (with_p) {
        Eigen::MatrixXd dxm_dp = run.Phi * S + run.Phip;
        const Eigen::RowVectorXd dtau_dp = -(gx * dxm_dp + gp) / speed;
        dxm_dp += f * dtau_dp;
        dTp += dtau_dp;
        S = Rx * dxm_dp + Rp;
      }
      D = Rx * dxm_dz * D;
      if (k == K - 1) {
        // The section's tangent space at P(x0): the reset's image of the guard's tangent
        // space, range(Rx (I - f gx / (gx f))); P maps every state into it.
        const Eigen::MatrixXd saltation =
            Eigen::MatrixXd::Identity(nk, nk) - f * gx / speed;
        result.section_basis = leading_basis(Rx * saltation);
      }
    }
    result.events.push_back({step, k, time + elapsed + run.duration, xm, xplus});
    result.phase_durations.push_back(run.duration);
    elapsed += run.duration;
    x = xplus;
    if (!x.allFinite()) {
      result.status = StepStatus::kNonFinite;
      result.message = "step " + std::to_string(step) + ": reset of phase " + std::to_string(k) +
                       " gave a non-finite state";
      result.failure_time = elapsed;
      result.x_end = x;
      result.period = elapsed;
      return result;
    }
  }
  result.status = StepStatus::kCompleted;
  result.message = "completed";
  result.x_end = x;
  result.period = elapsed;
  if (with_x) {
    result.dP_dx = D;
    result.dT_dx = dT;
  }
  if (with_p) {
    result.dP_dp = S;
    result.dT_dp = dTp;
  }
  return result;
}

WalkResult simulate_walk(const HybridModel& model, const Eigen::VectorXd& x0,
                         const Eigen::VectorXd& p, int steps, const IntegratorOptions& options,
                         const TrajectoryRecorder* recorder, const StopRequest& should_stop) {
  if (steps < 1) throw InvalidInput("steps = " + std::to_string(steps) + ": must be >= 1");
  WalkResult walk;
  walk.x_end = x0;
  for (int s = 0; s < steps; ++s) {
    if (should_stop && should_stop()) {
      walk.interrupted = true;
      walk.message = "interrupted after " + std::to_string(s) + " of " + std::to_string(steps) + " steps";
      return walk;
    }
    StepResult step = simulate_step(model, walk.x_end, p, options, Sensitivity::kNone, recorder,
                                    walk.time, s);
    walk.events.insert(walk.events.end(), step.events.begin(), step.events.end());
    walk.x_end = step.x_end;
    walk.time += step.period;
    walk.status = step.status;
    walk.message = step.message;
    if (!step.completed()) return walk;
    walk.step_periods.push_back(step.period);
    ++walk.steps_completed;
  }
  walk.message = "completed " + std::to_string(steps) + " steps";
  return walk;
}

}  // namespace gaitcycle
