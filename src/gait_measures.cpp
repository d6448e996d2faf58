#include "gaitcycle/gait_measures.hpp"

#include <cmath>
#include <limits>

namespace gaitcycle {

GaitMeasures measure_gait(const HybridModel& model, const Eigen::VectorXd& x,
                          const Eigen::VectorXd& p, double period,
                          const IntegratorOptions& integrator) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  GaitMeasures m;
  m.step_length = m.speed = m.froude_number = m.cost_of_transport = m.gravity_cost_of_transport = nan;
  const StepResult step = simulate_step(model, x, p, integrator);
  if (!step.completed() || step.events.empty()) return m;

  // Phase 0 starts from enter(x), in its own coordinates (the kneed walker's free knee).
  Eigen::VectorXd z0(model.info().phase_dim(0));
  model.enter(x.data(), p.data(), z0.data(), nullptr, nullptr);
  BodyState start, end;
  if (!model.body_state(0, z0.data(), p.data(), start)) return m;
  // Each phase's frame in phase 0's: the sum of the shifts at the events before it.
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < step.events.size(); ++k) {
    const Event& e = step.events[k];
    if (k + 1 == step.events.size() && !model.body_state(e.phase, e.x_minus.data(), p.data(), end))
      return m;
    if (k + 1 == step.events.size()) end.com += origin;  // positions do not jump at impacts
    double shift[2];
    if (!model.frame_shift(e.phase, e.x_minus.data(), p.data(), shift)) return m;
    origin += Eigen::Vector2d(shift[0], shift[1]);
  }
  const double g = start.gravity.norm();
  m.available = true;
  m.step_length = origin.x();
  m.speed = m.step_length / period;
  m.froude_number = m.speed * m.speed / g;
  m.cost_of_transport = 0.0;  // no inputs in a HybridModel: no actuator work
  const double gravity_work = start.total_mass * start.gravity.dot(end.com - start.com);
  m.gravity_cost_of_transport = gravity_work / (start.total_mass * g * m.step_length);
  return m;
}

}  // namespace gaitcycle
