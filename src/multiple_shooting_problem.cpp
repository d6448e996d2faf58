#include <cmath>
#include <limits>
#include <map>

#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/shooting.hpp"
#include "phase_integrator.hpp"

namespace gaitcycle {
namespace {

// End state of one segment and the derivatives the Jacobian needs.
struct SegmentEnd {
  Eigen::VectorXd x;    // phi(s, tau / N)
  Eigen::MatrixXd Phi;  // d x / d s
  Eigen::VectorXd f;    // flow at x (d x / d tau = f / N)
};

bool integrate_segment(const HybridModel& model, int phase, const Eigen::VectorXd& s,
                       double duration, const Eigen::VectorXd& p, const IntegratorOptions& options,
                       bool with_jacobian, SegmentEnd& out, std::string* error) {
  detail::PhaseRequest request;
  request.phase = phase;
  request.fixed_duration = duration;
  request.sensitivity = with_jacobian ? Sensitivity::kState : Sensitivity::kNone;
  detail::PhaseRun run = detail::integrate_phase(model, s, p, request, options);
  if (run.status != StepStatus::kCompleted) {
    if (error) *error = run.message;
    return false;
  }
  out.x = std::move(run.x);
  out.Phi = std::move(run.Phi);
  out.f = std::move(run.f);  // the stepper's f at the end, bit for bit model.flow's there
  return true;
}

}  // namespace

MultipleShootingProblem::MultipleShootingProblem(const HybridModel& model, Eigen::VectorXd params,
                                                 int segments, IntegratorOptions integrator,
                                                 double min_phase_duration,
                                                 double max_phase_duration, Reference reference,
                                                 bool guards)
    : model_(model), p_(std::move(params)), n_(model.info().state_dim()),
      phases_(model.info().phase_count()), segments_(segments), integrator_(integrator),
      min_duration_(min_phase_duration), max_duration_(max_phase_duration),
      reference_(std::move(reference)), guards_(guards) {
  if (segments_ < 1)
    throw InvalidInput("segments = " + std::to_string(segments_) + ": must be an integer >= 1");
  if (reference_.state && reference_.state->size() != n_)
    throw InvalidInput("reference state has " + std::to_string(reference_.state->size()) +
                       " components; the model has " + std::to_string(n_));
  const ModelInfo& info = model.info();
  for (int k = 0; k < phases_; ++k)
    for (int j = 0; j < segments_; ++j) {
      offsets_.push_back(variable_count_);
      dims_.push_back(k == 0 && j == 0 ? n_ : info.phase_dim(k));
      variable_count_ += dims_.back();
    }
  variable_count_ += phases_;
  // Sparsity pattern, block by block, in the order evaluate() fills the values. Entries
  // that land on the same (row, column) (N = 1, K = 1: the closing -I meets d Delta / d s)
  // share one slot and are summed.
  std::map<std::pair<int, int>, int> slot;
  auto add = [&](int r, int c) {
    if (slot.emplace(std::make_pair(r, c), static_cast<int>(rows_.size())).second) {
      rows_.push_back(r);
      cols_.push_back(c);
    }
    slots_.push_back(slot.at({r, c}));
  };
  int row = 0;
  for (int k = 0; k < phases_; ++k) {
    for (int j = 0; j < segments_; ++j) {
      const bool last = j == segments_ - 1;
      const int s_col = state_index(k, j), s_dim = segment_dim(k, j);
      const int next_k = last ? (k + 1) % phases_ : k, next_j = last ? 0 : j + 1;
      const int next_col = state_index(next_k, next_j), next_dim = segment_dim(next_k, next_j);
      if (last && guards_) {  // guard row
        for (int l = 0; l < s_dim; ++l) add(row, s_col + l);
        add(row, duration_index(k));
        ++row;
      }
      for (int i = 0; i < next_dim; ++i) {  // continuity or reset rows
        for (int l = 0; l < s_dim; ++l) add(row + i, s_col + l);
        add(row + i, duration_index(k));
        add(row + i, next_col + i);
      }
      row += next_dim;
    }
  }
}

void MultipleShootingProblem::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  const ModelInfo& info = model_.info();
  const double inf = std::numeric_limits<double>::infinity();
  lower = Eigen::VectorXd::Constant(variable_count(), -inf);
  upper = Eigen::VectorXd::Constant(variable_count(), inf);
  for (int k = 0; k < phases_; ++k) {
    for (int j = 0; j < segments_; ++j) {
      // The model's bounds are on the section's coordinates: they apply to segment states
      // in those coordinates (s_00, and every one when phases share the section's state).
      if (segment_dim(k, j) != n_ || !(info.phase_state_names.empty() || (k == 0 && j == 0)))
        continue;
      for (int i = 0; i < n_; ++i) {
        if (!info.state_lower.empty()) lower[state_index(k, j) + i] = info.state_lower[i];
        if (!info.state_upper.empty()) upper[state_index(k, j) + i] = info.state_upper[i];
      }
    }
    lower[duration_index(k)] = min_duration_;
    upper[duration_index(k)] = max_duration_;
  }
}

bool MultipleShootingProblem::evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& c,
                                       double* jacobian, std::string* error) const {
  c.resize(constraint_count());
  if (jacobian) std::fill(jacobian, jacobian + rows_.size(), 0.0);
  std::size_t cursor = 0;
  auto put = [&](double v) {
    if (jacobian) jacobian[slots_[cursor]] += v;
    ++cursor;
  };
  SegmentEnd end;
  int row = 0;
  for (int k = 0; k < phases_; ++k) {
    const double h = z[duration_index(k)] / segments_;
    const int nk = model_.info().phase_dim(k);
    for (int j = 0; j < segments_; ++j) {
      const bool last = j == segments_ - 1;
      const int s_dim = segment_dim(k, j);
      const Eigen::VectorXd s = z.segment(state_index(k, j), s_dim);
      // Phase 0 starts from the entry map of the section state s_00.
      Eigen::VectorXd start = s;
      Eigen::MatrixXd dstart;  // d start / d s (empty: the identity)
      if (k == 0 && j == 0) {
        start.resize(nk);
        dstart.resize(nk, n_);
        model_.enter(s.data(), p_.data(), start.data(), jacobian ? dstart.data() : nullptr, nullptr);
      }
      if (!integrate_segment(model_, k, start, h, p_, integrator_, jacobian != nullptr, end, error))
        return false;
      const int next_k = last ? (k + 1) % phases_ : k, next_j = last ? 0 : j + 1;
      const int next = state_index(next_k, next_j), next_dim = segment_dim(next_k, next_j);
      // d/d tau_k of the segment end: the segment lasts tau_k / N.
      const Eigen::VectorXd dx_dtau = end.f / segments_;
      // Without a Jacobian the segment has no Phi (and dstart holds nothing): no product.
      const Eigen::MatrixXd Phi = !jacobian        ? Eigen::MatrixXd()
                                  : dstart.size() ? Eigen::MatrixXd(end.Phi * dstart)
                                                  : end.Phi;
      if (last && guards_) {
        Eigen::RowVectorXd gx(nk);
        c[row] = model_.guard(k, end.x.data(), p_.data(), jacobian ? gx.data() : nullptr, nullptr);
        if (jacobian) {
          const Eigen::RowVectorXd d = gx * Phi;
          for (int l = 0; l < s_dim; ++l) put(d[l]);
          put(gx.dot(dx_dtau));
        } else {
          cursor += s_dim + 1;
        }
        ++row;
      }
      Eigen::MatrixXd Rx(next_dim, nk);
      if (last) {
        Eigen::VectorXd xplus(next_dim);
        model_.reset(k, end.x.data(), p_.data(), xplus.data(), jacobian ? Rx.data() : nullptr,
                     nullptr);
        c.segment(row, next_dim) = xplus - z.segment(next, next_dim);
      } else {
        c.segment(row, next_dim) = end.x - z.segment(next, next_dim);
      }
      if (jacobian) {
        const Eigen::MatrixXd dS = last ? Eigen::MatrixXd(Rx * Phi) : Phi;
        const Eigen::VectorXd dT = last ? Eigen::VectorXd(Rx * dx_dtau) : dx_dtau;
        for (int i = 0; i < next_dim; ++i) {
          for (int l = 0; l < s_dim; ++l) put(dS(i, l));
          put(dT[i]);
          put(-1.0);
        }
      } else {
        cursor += next_dim * (s_dim + 2);
      }
      row += next_dim;
    }
  }
  return true;
}

double MultipleShootingProblem::objective(const Eigen::VectorXd& z) const {
  double f = 0.0;
  if (reference_.state) f += (z.head(n_) - *reference_.state).squaredNorm();
  if (reference_.period) {
    const double T = z.tail(phases_).sum();
    f += (T - *reference_.period) * (T - *reference_.period);
  }
  return 0.5 * reference_.weight * f;
}

void MultipleShootingProblem::objective_gradient(const Eigen::VectorXd& z,
                                                 Eigen::VectorXd& grad) const {
  grad = Eigen::VectorXd::Zero(variable_count());
  if (reference_.state) grad.head(n_) = reference_.weight * (z.head(n_) - *reference_.state);
  if (reference_.period)
    grad.tail(phases_).setConstant(reference_.weight * (z.tail(phases_).sum() - *reference_.period));
}

Eigen::VectorXd MultipleShootingProblem::initial_point(const Eigen::VectorXd& x0,
                                                       const std::vector<double>& durations) const {
  Eigen::VectorXd z(variable_count());
  Eigen::VectorXd x(model_.info().phase_dim(0));
  model_.enter(x0.data(), p_.data(), x.data(), nullptr, nullptr);
  SegmentEnd end;
  for (int k = 0; k < phases_; ++k) {
    z[duration_index(k)] = durations[k];
    for (int j = 0; j < segments_; ++j) {
      z.segment(state_index(k, j), segment_dim(k, j)) = k == 0 && j == 0 ? x0 : x;
      // If the rollout breaks down, keep the last good state for the remaining segments.
      if (integrate_segment(model_, k, x, durations[k] / segments_, p_, integrator_, false, end,
                            nullptr))
        x = end.x;
    }
    const int next = k + 1 < phases_ ? model_.info().phase_dim(k + 1) : n_;
    Eigen::VectorXd xplus(next);
    model_.reset(k, x.data(), p_.data(), xplus.data(), nullptr, nullptr);
    if (xplus.allFinite()) {
      x = xplus;
    } else {
      x = Eigen::VectorXd::Zero(next);  // keeps the layout; the solver starts from there
    }
  }
  return z;
}

}  // namespace gaitcycle
