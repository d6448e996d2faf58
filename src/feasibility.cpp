#include "gaitcycle/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "format.hpp"
#include "gaitcycle/repeated_step_model.hpp"

namespace gaitcycle {
namespace {

struct Sample {
  double time;
  double height;
  int phase;
};

// The minimum of the parabola through three samples of one phase (distinct times), kept
// inside their bracket: the vertex of the interpolating quadratic (Newton's divided
// differences).
double parabola_minimum(const Sample& a, const Sample& b, const Sample& c) {
  const double d_ab = (b.height - a.height) / (b.time - a.time);
  const double d_bc = (c.height - b.height) / (c.time - b.time);
  const double curvature = (d_bc - d_ab) / (c.time - a.time);
  if (!(curvature > 0)) return b.height;
  const double t = std::clamp(0.5 * (a.time + b.time) - d_ab / (2 * curvature), a.time, c.time);
  return a.height + (t - a.time) * (d_ab + curvature * (t - b.time));
}

// Lowest interior local minimum of the swing foot's height in one base step (samples in
// time order, ends excluded), refined by a parabola where the three samples lie in one
// phase; at a phase end the height has a kink (the stance foot's impact changes the
// rates), so the minimum there is the sample at the event itself. And the time spent
// below the slope (linear interpolation between samples).
void swing_clearance(const std::vector<Sample>& s, double& lowest, double& below) {
  // Rounding leaves the height at +-1e-16 where the foot touches at the ends.
  constexpr double kTouching = 1e-12;
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    const Sample &a = s[i - 1], &b = s[i], &c = s[i + 1];
    if (!(a.height > b.height && b.height <= c.height)) continue;
    const bool smooth = a.phase == b.phase && b.phase == c.phase && a.time < b.time &&
                        b.time < c.time;
    lowest = std::min(lowest, smooth ? parabola_minimum(a, b, c) : b.height);
  }
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double a = s[i - 1].height, b = s[i].height, dt = s[i].time - s[i - 1].time;
    if (a < -kTouching && b < -kTouching)
      below += dt;
    else if ((a < -kTouching) != (b < -kTouching))
      below += dt * (a < -kTouching ? a / (a - b) : b / (b - a));
  }
}

bool ends_base_step(const HybridModel& model, int phase) {
  if (const auto* cycle = dynamic_cast<const RepeatedStepModel*>(&model))
    return cycle->ends_step(phase);
  return phase == model.info().phase_count() - 1;
}

}  // namespace

bool describes_bodies(const HybridModel& model, const Eigen::VectorXd& x, const Eigen::VectorXd& p) {
  // In phase 0's own coordinates: the kneed walker's free knee has 6, its section 4.
  Eigen::VectorXd z0(model.info().phase_dim(0));
  model.enter(x.data(), p.data(), z0.data(), nullptr, nullptr);
  BodyState body;
  return model.body_state(0, z0.data(), p.data(), body);
}

Feasibility assess_feasibility(const HybridModel& model, const Eigen::VectorXd& x,
                               const Eigen::VectorXd& p, double period,
                               const IntegratorOptions& integrator) {
  Feasibility f;
  if (!describes_bodies(model, x, p)) return f;
  f.available = true;
  const double inf = std::numeric_limits<double>::infinity();
  f.min_normal_force = inf;
  f.max_friction_ratio = 0.0;
  std::vector<Sample> heights;
  const TrajectoryRecorder recorder = [&](const TrajectorySample& s) {
    BodyState b;
    model.body_state(s.phase, s.x, p.data(), b);
    const Eigen::Vector2d R = b.total_mass * (b.com_acceleration - b.gravity);
    const double weight = b.total_mass * b.gravity.norm();
    const double normal = R.y() / weight, tangential = R.x() / weight;
    f.min_normal_force = std::min(f.min_normal_force, normal);
    f.max_friction_ratio = std::max(f.max_friction_ratio,
                                    normal > 0 ? std::abs(tangential / normal) : inf);
    heights.push_back({s.time, b.swing_foot_height, s.phase});
  };
  IntegratorOptions sampling = integrator;
  sampling.output_dt = period / kFeasibilitySamples;
  const StepResult step = simulate_step(model, x, p, sampling, Sensitivity::kNone, &recorder);
  if (!step.completed()) {
    f.available = false;
    return f;
  }
  // Heel strikes: the resets that end a base step.
  f.heel_strike_impulse_ratio = 0.0;
  f.heel_strike_impulse_normal = inf;
  f.trailing_foot_normal_velocity = inf;
  std::vector<double> strike_times;
  for (const Event& e : step.events) {
    if (!ends_base_step(model, e.phase)) continue;
    strike_times.push_back(e.time);
    BodyState before, after;
    model.body_state(e.phase, e.x_minus.data(), p.data(), before);
    // A base step's last reset lands on the section (the cycle's last one) or, inside a
    // RepeatedStepModel, already in phase 0's coordinates.
    const int next = (e.phase + 1) % model.info().phase_count();
    Eigen::VectorXd start = e.x_plus;
    if (start.size() != model.info().phase_dim(next)) {
      start.resize(model.info().phase_dim(next));
      model.enter(e.x_plus.data(), p.data(), start.data(), nullptr, nullptr);
    }
    model.body_state(next, start.data(), p.data(), after);
    const Eigen::Vector2d impulse_per_mass = after.com_velocity - before.com_velocity;
    f.heel_strike_impulse_normal = std::min(f.heel_strike_impulse_normal, impulse_per_mass.y());
    f.heel_strike_impulse_ratio =
        std::max(f.heel_strike_impulse_ratio, impulse_per_mass.y() != 0.0
                                                  ? std::abs(impulse_per_mass.x() / impulse_per_mass.y())
                                                  : inf);
    f.trailing_foot_normal_velocity =
        std::min(f.trailing_foot_normal_velocity, after.trailing_contact_velocity.y());
  }
  // The swing foot's clearance, base step by base step (the samples at each heel strike
  // close one step and open the next).
  const std::vector<Sample>& all = heights;
  f.min_swing_foot_height = 0.0;
  f.scuff_duration = 0.0;
  std::vector<Sample> one;
  std::size_t next_strike = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    one.push_back(all[i]);
    const bool at_strike = next_strike < strike_times.size() && all[i].time >= strike_times[next_strike];
    if (at_strike) {
      // The pre-impact sample at the strike time ends this step; the post-impact one (same
      // time, next sample) starts the next.
      double lowest = 0.0, below = 0.0;
      swing_clearance(one, lowest, below);
      f.min_swing_foot_height = std::min(f.min_swing_foot_height, lowest);
      f.scuff_duration += below;
      one.clear();
      ++next_strike;
    }
  }
  f.valid = f.min_normal_force > 0 && f.trailing_foot_normal_velocity > 0 &&
            f.heel_strike_impulse_normal > 0;
  if (!f.valid) {
    std::string why;
    auto add = [&](const std::string& s) { why += (why.empty() ? "" : "; ") + s; };
    if (!(f.min_normal_force > 0))
      add("the stance foot would lift off (min normal force " + format_number(f.min_normal_force) + ")");
    if (!(f.trailing_foot_normal_velocity > 0))
      add("the trailing foot does not leave the ground at heel strike (normal velocity " +
          format_number(f.trailing_foot_normal_velocity) + ")");
    if (!(f.heel_strike_impulse_normal > 0))
      add("the heel-strike impulse pulls the landing foot into the ground (" +
          format_number(f.heel_strike_impulse_normal) + ")");
    f.message = why;
  }
  return f;
}

}  // namespace gaitcycle
