#include "gaitcycle/cascade.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "format.hpp"
#include "gaitcycle/errors.hpp"

namespace gaitcycle {
namespace {

// Feigenbaum's constant: successive period-doubling intervals shrink by this ratio.
constexpr double kFeigenbaumDelta = 4.669;
// No previous doubling to scale by: the options' own steps apply.
constexpr double kNoScale = std::numeric_limits<double>::infinity();

}  // namespace

std::vector<CascadeBranch> continue_cascade(std::shared_ptr<const HybridModel> base,
                                            const Eigen::VectorXd& guess, const Eigen::VectorXd& p,
                                            const ContinuationOptions& options, int max_cycle_steps,
                                            const IntegratorOptions& integrator) {
  const ModelInfo& info = base->info();
  const int index = parameter_index(info.parameters, options.parameter, info.name);
  const double direction = options.to > options.from ? 1.0 : -1.0;
  std::vector<CascadeBranch> branches;
  branches.push_back({options.cycle_steps, continue_gait(base, guess, p, options, integrator)});
  std::vector<double> born_at = {std::numeric_limits<double>::quiet_NaN()};  // per branch
  for (std::size_t b = 0; b < branches.size(); ++b) {
    const int k = branches[b].cycle_steps;
    if (2 * k > max_cycle_steps) continue;
    // An interrupted run starts no further branch: what is finished is kept.
    if (branches[b].result.status == ContinuationStatus::kInterrupted) break;
    if (options.should_stop && options.should_stop()) break;
    // Copied: starting the doubled branch appends to `branches`.
    const std::vector<Bifurcation> bifurcations = branches[b].result.bifurcations;
    for (const Bifurcation& bif : bifurcations) {
      if (bif.type != BifurcationType::kPeriodDoubling) continue;
      // The doubled branch doubles again about (this interval) / 4.67 further on
      // (Feigenbaum): nudge and step well inside that, or the next doubling is jumped.
      const double interval = std::abs(bif.point.parameter - born_at[b]);
      const double next = std::isfinite(interval) ? interval / kFeigenbaumDelta : kNoScale;
      const double nudge = std::min(1e-4, next / 20);
      const BranchSwitch sw =
          switch_at_period_doubling(base, bif, p, index, k, direction, integrator, nudge);
      if (!sw.ok) continue;
      ContinuationOptions doubled = options;
      doubled.max_step = std::min(options.max_step, next / 4);
      doubled.step = std::min(options.step, doubled.max_step);
      doubled.min_step = std::min(options.min_step, doubled.step / 100);
      doubled.cycle_steps = 2 * k;
      doubled.from = sw.parameter;
      doubled.away_from.resize(bif.point.x.size() + 1);
      doubled.away_from << bif.point.x, bif.point.parameter;
      branches.push_back({2 * k, continue_gait(base, sw.x, p, doubled, integrator)});
      born_at.push_back(bif.point.parameter);
      break;  // one doubling per branch: the first one met
    }
  }
  return branches;
}

CascadeRoute reach_period_k_by_cascade(std::shared_ptr<const HybridModel> base,
                                       const Eigen::VectorXd& guess, const Eigen::VectorXd& p_guess,
                                       const std::string& parameter, double target, int k,
                                       ContinuationOptions options,
                                       const IntegratorOptions& integrator) {
  if (k < 2 || (k & (k - 1)) != 0)
    throw InvalidInput("period-" + std::to_string(k) +
                       " route: a doubling cascade reaches powers of two only (2, 4, 8, ...)");
  const ModelInfo& info = base->info();
  const int index = parameter_index(info.parameters, parameter, info.name);
  validate_parameter(info.parameters[index], target, info.name);
  CascadeRoute route;
  options.parameter = parameter;
  options.from = p_guess[index];
  options.to = target;
  options.cycle_steps = 1;
  if (options.from == options.to) {
    route.message = "the guess belongs to " + parameter + " = " + format_number(target) +
                    " already: no parameter path to follow the cascade along";
    return route;
  }
  const std::vector<CascadeBranch> branches =
      continue_cascade(base, guess, p_guess, options, k, integrator);
  std::string path = "period-one gait at " + parameter + " = " + format_number(options.from);
  for (const CascadeBranch& b : branches) {
    if (b.result.status == ContinuationStatus::kStartFailed) {
      route.message = path + "; no period-" + std::to_string(b.cycle_steps) +
                      " gait to start from: " + b.result.message;
      return route;
    }
    if (b.cycle_steps < k) {  // where this branch doubled (the next branch starts there)
      for (const Bifurcation& bif : b.result.bifurcations)
        if (bif.type == BifurcationType::kPeriodDoubling) {
          route.doublings.push_back(bif.point.parameter);
          path += ", period doubling at " + format_number(bif.point.parameter) + " onto period " +
                  std::to_string(2 * b.cycle_steps);
          break;
        }
      continue;
    }
    if (b.result.status != ContinuationStatus::kReachedEnd || b.result.points.empty()) {
      route.message = path + ", whose branch did not reach " + parameter + " = " +
                      format_number(target) + ": " + b.result.message;
      return route;
    }
    route.ok = true;
    route.x = b.result.points.back().x;
    route.message = path + ", continued to " + parameter + " = " + format_number(target);
    return route;
  }
  route.message = path + "; no period doubling led to period " + std::to_string(k) +
                  " before " + parameter + " = " + format_number(target);
  return route;
}

}  // namespace gaitcycle
