#include <algorithm>
#include <cmath>
#include <limits>

#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/warm_start.hpp"
#include "limits.hpp"

namespace gaitcycle {
namespace {

// The model with its guards replaced by its warm-start events, every zero admitted, and
// its resets by its warm-start jumps where it has them. No sensitivities are needed here.
class WarmStartEvents final : public HybridModel {
 public:
  explicit WarmStartEvents(const HybridModel& model) : model_(model) {}
  const ModelInfo& info() const override { return model_.info(); }
  void flow(int k, const double* x, const double* p, double* dx, double* A, double* B) const override {
    model_.flow(k, x, p, dx, A, B);
  }
  double guard(int k, const double* x, const double* p, double* dgdx, double* dgdp) const override {
    double value = 0.0;
    model_.warm_start_guard(k, x, p, &value, dgdx);
    if (dgdp) std::fill(dgdp, dgdp + model_.info().parameter_count(), 0.0);  // not needed here
    return value;
  }
  GuardDirection guard_direction(int) const override { return GuardDirection::kDecreasing; }
  bool event_admissible(int, const double*, const double*) const override { return true; }
  void reset(int k, const double* x, const double* p, double* xp, double* Rx, double* Rp) const override {
    if (!model_.warm_start_reset(k, x, p, xp)) model_.reset(k, x, p, xp, Rx, Rp);
  }
  void enter(const double* x, const double* p, double* z, double* dzdx, double* dzdp) const override {
    model_.enter(x, p, z, dzdx, dzdp);
  }
  FallKind check_fall(int k, const double* x, const double* p) const override {
    return model_.check_fall(k, x, p);
  }

 private:
  const HybridModel& model_;
};

}  // namespace

void IvpOptions::validate() const {
  schema::check("ivp.events", std::int64_t{events}, limits::kIvpEvents);
  schema::check("ivp.period", period, limits::kIvpPeriod);
}

IvpWarmStart ivp_warm_start(const HybridModel& model, const Eigen::VectorXd& p,
                            const IvpOptions& options, const IntegratorOptions& integrator) {
  options.validate();
  const ModelInfo& info = model.info();
  const int n = info.state_dim();
  const std::vector<double>& start = options.start.empty() ? info.ivp_start : options.start;
  IvpWarmStart out;
  double probe = 0.0;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(info.phase_dim(0));
  if (!model.warm_start_guard(0, zero.data(), p.data(), &probe, nullptr))
    throw InvalidInput("model '" + info.name + "' has no warm-start event: the ivp warm start "
                       "needs one (HybridModel::warm_start_guard); use --warm-start search");
  if (static_cast<int>(start.size()) != n)
    throw InvalidInput("ivp start has " + std::to_string(start.size()) + " entries; model '" +
                       info.name + "' has state size " + std::to_string(n));
  const WarmStartEvents events(model);
  const Eigen::VectorXd x0 = Eigen::Map<const Eigen::VectorXd>(start.data(), n);
  // One "step" of the decorated model is one cycle of its phases' events.
  const int steps = std::max(1, options.events / info.phase_count());
  const WalkResult walk = simulate_walk(events, x0, p, steps, integrator);
  out.events = static_cast<int>(walk.events.size());
  if (!walk.completed()) {
    out.message = "the ivp walk from the start state did not settle: " + walk.message + " after " +
                  std::to_string(out.events) + " events";
    return out;
  }
  out.ok = true;
  out.state = walk.x_end;
  out.period = options.period;
  out.last_cycle = walk.step_periods.back();
  const std::size_t k = walk.events.size();
  out.settling = k >= 2 * static_cast<std::size_t>(info.phase_count())
                     ? (walk.events[k - 1].x_plus - walk.events[k - 1 - info.phase_count()].x_plus)
                           .lpNorm<Eigen::Infinity>()
                     : std::numeric_limits<double>::infinity();
  out.message = "ivp: " + std::to_string(out.events) + " events, last cycle " +
                format_number(out.last_cycle) + ", settled to " + format_number(out.settling);
  return out;
}

}  // namespace gaitcycle
