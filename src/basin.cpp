#include "gaitcycle/basin.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "work_pool.hpp"

namespace gaitcycle {
namespace {

bool is_dependent(const ModelInfo& info, int coordinate) {
  return std::find(info.section_dependent.begin(), info.section_dependent.end(), coordinate) !=
         info.section_dependent.end();
}

// Rethrows a check's reason with `what` in front: one line naming the field.
template <class Check>
void with_prefix(const std::string& what, Check check) {
  try {
    check();
  } catch (const InvalidInput& e) {
    throw InvalidInput(what + ": " + e.what());
  }
}

BasinOutcome outcome_of_failed_step(StepStatus status) {
  switch (status) {
    case StepStatus::kFellForward: return BasinOutcome::kFellForward;
    case StepStatus::kFellBackward: return BasinOutcome::kFellBackward;
    case StepStatus::kNoEvent: return BasinOutcome::kNoHeelStrike;
    case StepStatus::kCompleted:  // not a failure: never passed
    case StepStatus::kNonFinite:
    case StepStatus::kIntegrationFailed: break;
  }
  return BasinOutcome::kIntegrationFailed;
}

}  // namespace

double BasinAxis::value(int i) const {
  if (count == 1) return lo;
  if (i == count - 1) return hi;  // exactly, whatever the rounding of the step
  return lo + (hi - lo) * (static_cast<double>(i) / (count - 1));
}

void check_free_coordinate(const ModelInfo& info, int coordinate) {
  if (coordinate < 0 || coordinate >= info.state_dim())
    throw InvalidInput("coordinate " + std::to_string(coordinate) +
                       " is not a state coordinate of model '" + info.name + "'");
  if (is_dependent(info, coordinate))
    throw InvalidInput(info.state_names[coordinate] +
                       " is fixed by the section (the state just after the step's last reset); "
                       "accepted: a free coordinate");
}

void check_basin_axis(const ModelInfo& info, const BasinAxis& axis) {
  check_free_coordinate(info, axis.coordinate);
  if (!std::isfinite(axis.lo) || !std::isfinite(axis.hi) || !(axis.lo < axis.hi))
    throw InvalidInput("LO = " + format_number(axis.lo) + ", HI = " + format_number(axis.hi) +
                       "; accepted: finite LO < HI");
  if (axis.count < 1 || axis.count > BasinAxis::kMaxCount)
    throw InvalidInput("N = " + std::to_string(axis.count) + "; accepted: an integer in [1, " +
                       std::to_string(BasinAxis::kMaxCount) + "]");
}

void BasinSpec::validate(const ModelInfo& info) const {
  with_prefix("basin grid, first axis", [&] { check_basin_axis(info, first); });
  with_prefix("basin grid, second axis", [&] { check_basin_axis(info, second); });
  if (first.coordinate == second.coordinate)
    throw InvalidInput("basin grid: both axes are " + info.state_names[first.coordinate] +
                       "; accepted: two different coordinates");
  for (const auto& entry : fixed) {
    // Plain names, not a structured binding: C++17 lambdas cannot capture those (clang).
    const int coordinate = entry.first;
    const double value = entry.second;
    with_prefix("basin fixed coordinate", [&] { check_free_coordinate(info, coordinate); });
    const std::string& name = info.state_names[coordinate];
    if (coordinate == first.coordinate || coordinate == second.coordinate)
      throw InvalidInput("basin fixed coordinate " + name + ": it is a grid axis");
    if (!std::isfinite(value))
      throw InvalidInput("basin fixed coordinate " + name + " = " + format_number(value) +
                         ": accepted: a finite number");
    if (std::count_if(fixed.begin(), fixed.end(),
                      [&](const auto& f) { return f.first == coordinate; }) > 1)
      throw InvalidInput("basin fixed coordinate " + name + " is set twice");
  }
  if (steps < 1 || steps > kMaxSteps)
    throw InvalidInput("basin steps = " + std::to_string(steps) + ": accepted: an integer in [1, " +
                       std::to_string(kMaxSteps) + "]");
  if (!std::isfinite(tolerance) || !(tolerance > 0.0))
    throw InvalidInput("basin tolerance = " + format_number(tolerance) +
                       ": accepted: a finite number > 0 (max-norm distance to the fixed point)");
}

const char* to_string(BasinOutcome outcome) {
  switch (outcome) {
    case BasinOutcome::kConverged: return "converged";
    case BasinOutcome::kFellForward: return "fell_forward";
    case BasinOutcome::kFellBackward: return "fell_backward";
    case BasinOutcome::kNoHeelStrike: return "no_heel_strike";
    case BasinOutcome::kWalking: return "walking";
    case BasinOutcome::kOffSection: return "off_section";
    case BasinOutcome::kIntegrationFailed: return "integration_failed";
  }
  return "unknown";
}

void BasinShard::validate() const {
  if (count < 1 || index < 0 || index >= count)
    throw InvalidInput("basin shard " + std::to_string(index) + "/" + std::to_string(count) +
                       ": accepted: I/N with integers 0 <= I < N");
}

bool basin_start_state(const HybridModel& model, const Eigen::VectorXd& p,
                       const Eigen::VectorXd& fixed_point, const BasinSpec& spec, long index,
                       Eigen::VectorXd& x) {
  x = fixed_point;
  for (const auto& [coordinate, value] : spec.fixed) x[coordinate] = value;
  x[spec.first.coordinate] = spec.first.value(static_cast<int>(index % spec.first.count));
  x[spec.second.coordinate] = spec.second.value(static_cast<int>(index / spec.first.count));
  return model.complete_section_state(x.data(), p.data()) && x.allFinite();
}

BasinPoint classify_walk(const HybridModel& model, const Eigen::VectorXd& x0,
                         const Eigen::VectorXd& p, const Eigen::VectorXd& fixed_point,
                         int steps, double tolerance, const IntegratorOptions& options) {
  BasinPoint point;
  Eigen::VectorXd x = x0;
  point.distance = (x - fixed_point).lpNorm<Eigen::Infinity>();
  for (int k = 1; k <= steps; ++k) {
    const StepResult step = simulate_step(model, x, p, options);
    if (!step.completed()) {
      point.outcome = outcome_of_failed_step(step.status);
      point.steps = k - 1;
      return point;
    }
    x = step.x_end;
    point.distance = (x - fixed_point).lpNorm<Eigen::Infinity>();
    if (point.distance < tolerance) {
      point.outcome = BasinOutcome::kConverged;
      point.steps = k;
      return point;
    }
  }
  point.outcome = BasinOutcome::kWalking;
  point.steps = steps;
  return point;
}

BasinRun stream_basin(const HybridModel& model, const Eigen::VectorXd& p,
                      const Eigen::VectorXd& fixed_point, const BasinSpec& spec,
                      const IntegratorOptions& integrator, const BasinRunOptions& options,
                      const BasinSink& sink) {
  const ModelInfo& info = model.info();
  check_dimensions(model, fixed_point, p, "fixed point");
  spec.validate(info);
  options.shard.validate();
  integrator.validate();
  if (options.threads < 1)
    throw InvalidInput("basin threads = " + std::to_string(options.threads) +
                       ": accepted: an integer >= 1");
  if (options.block_points < 1)
    throw InvalidInput("basin block_points = " + std::to_string(options.block_points) +
                       ": accepted: an integer >= 1");

  BasinRun run;
  run.part_size = options.shard.size(spec.point_count());
  run.counts.assign(kBasinOutcomeCount, 0);
  run.points_held = std::min(options.block_points, run.part_size);
  std::vector<BasinPoint> block(run.points_held);
  // One flag per point of the block, each written by the one thread that computes it;
  // read after the join.
  std::vector<char> finished(run.points_held);
  const auto start = std::chrono::steady_clock::now();
  for (long first = 0; first < run.part_size && !run.interrupted; first += run.points_held) {
    const long size = std::min(run.points_held, run.part_size - first);
    std::fill(finished.begin(), finished.end(), 0);
    detail::run_work_items(size, options.threads, options.should_stop, [&](long j) {
      Eigen::VectorXd x0(info.state_dim());
      BasinPoint& point = block[j];
      if (basin_start_state(model, p, fixed_point, spec, options.shard.point(first + j), x0)) {
        point = classify_walk(model, x0, p, fixed_point, spec.steps, spec.tolerance, integrator);
      } else {
        point.outcome = BasinOutcome::kOffSection;
        point.steps = 0;
        point.distance = std::numeric_limits<double>::quiet_NaN();
      }
      finished[j] = 1;
      if (options.points_done) options.points_done->fetch_add(1, std::memory_order_relaxed);
    });
    const long prefix = std::find(finished.begin(), finished.begin() + size, 0) - finished.begin();
    run.interrupted = prefix < size;
    for (long j = 0; j < prefix; ++j) ++run.counts[static_cast<int>(block[j].outcome)];
    if (prefix > 0) sink(first, block.data(), prefix);
    run.computed += prefix;
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

BasinRun compute_basin(const HybridModel& model, const Eigen::VectorXd& p,
                       const Eigen::VectorXd& fixed_point, const BasinSpec& spec,
                       const IntegratorOptions& integrator, const BasinRunOptions& options) {
  std::vector<BasinPoint> points;
  BasinRun run = stream_basin(model, p, fixed_point, spec, integrator, options,
                              [&](long, const BasinPoint* block, long count) {
                                points.insert(points.end(), block, block + count);
                              });
  run.points = std::move(points);
  return run;
}

std::vector<long> count_outcomes(const std::vector<BasinPoint>& points) {
  std::vector<long> counts(kBasinOutcomeCount, 0);
  for (const BasinPoint& point : points) ++counts[static_cast<int>(point.outcome)];
  return counts;
}

}  // namespace gaitcycle
