#include "find_cycle.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "format.hpp"
#include "gaitcycle/cascade.hpp"
#include "gaitcycle/continuation.hpp"
#include "gaitcycle/guess_check.hpp"
#include "solvers.hpp"

namespace gaitcycle::cli {
namespace {

// Minimal periods are compared to this: the K-step fixed point's own accuracy is ~1e-11,
// distinct points of a period-K orbit near its birth are ~1e-4 apart and more.
constexpr double kSamePoint = 1e-7;
// Two solves of one gait agree to ~1e-7 (each converges to ~1e-10, and the fixed point's
// conditioning |(DP - I)^-1| reaches ~1e3); distinct period-K gaits are ~1e-4 apart.
constexpr double kSameGait = 1e-6;

int minimal_period_of(const Problem& problem, const HybridModel& base, const FoundGait& gait, int k) {
  return minimal_period(base, gait.x, problem.params, k, kSamePoint, problem.integrator);
}

// The one parameter in which the guess's parameters differ from the run's, or "" if none
// or several do.
std::string single_changed_parameter(const Problem& problem, const Eigen::VectorXd& guess_params,
                                     int* count) {
  const auto& specs = problem.model->info().parameters;
  std::string name;
  *count = 0;
  for (Eigen::Index i = 0; i < guess_params.size(); ++i)
    if (guess_params[i] != problem.params[i]) {
      name = specs[i].name;
      ++*count;
    }
  return *count == 1 ? name : std::string();
}

// The routes' outcomes as one line (a failure's) or as lines (a note's).
std::string joined(const std::vector<std::string>& parts, const char* separator) {
  std::string text;
  for (const std::string& part : parts) text += (text.empty() ? "" : separator) + part;
  return text;
}

// Polishes a K-step fixed point found by another route with the solver asked for; if
// Ipopt does not confirm it, Newton's verified answer is returned and the note says so.
FoundGait polish(const Problem& problem, const HybridModel& base, const Eigen::VectorXd& x, int k,
                 const std::string& solver, std::string& note) {
  FoundGait gait = solve_with(solver, problem, x, std::nullopt);
  if (gait.converged && minimal_period_of(problem, base, gait, k) == k) return gait;
  if (solver == "ipopt") {
    FoundGait newton = solve_newton(problem, x);
    if (newton.converged && minimal_period_of(problem, base, newton, k) == k) {
      note += "\nipopt did not confirm it (" + gait.status + ": " + gait.message +
              "), so the answer is Newton's";
      return newton;
    }
  }
  gait.converged = false;
  return gait;
}

}  // namespace

CycleAnswer find_period_k(const Problem& cycle_problem, const RepeatedStepModel& cycle,
                          std::shared_ptr<const HybridModel> base, const UserGuess& guess,
                          const FindRequest& args) {
  const Problem& problem = cycle_problem;
  const int k = cycle.steps();
  CycleAnswer answer;
  // The period asked for is the whole cycle's; a file's guess.period is a period-one one.
  std::optional<double> period = guess.period;
  if (period && !args.period) *period *= k;

  // 1. The direct K-step solve from the guess. Its gait answers at once only when Newton on
  // the K-step map from the same guess reaches it too: an Ipopt solve that wandered there
  // (the anchored solve's tens of iterations from a guess at other parameters) lands or
  // misses by round-off, the machine's BLAS included, so such a gait is kept for last.
  FoundGait direct = solve_with(args.solver, problem, guess.state, period);
  // Newton on the K-step map, restarting along the flip direction of a lower-period gait
  // it lands on.
  const FixedPointResult flip =
      find_period_k_gait(base, guess.state, problem.params, k, problem.newton, problem.integrator);
  const std::string newton_said = "Newton on the " + std::to_string(k) + "-step map: " + flip.message;
  std::vector<std::string> tried;  // what each route gave, in order: a line each in a note
  bool direct_found_k = false;
  if (direct.converged) {
    const int d = minimal_period_of(problem, *base, direct, k);
    direct_found_k = d == k;
    if (direct_found_k && flip.converged() &&
        (direct.x - flip.x).lpNorm<Eigen::Infinity>() <= kSameGait) {
      answer.ok = true;
      answer.gait = direct;
      const GuessComparison c = compare_with_guess(cycle, guess.state, direct.x, direct.period,
                                                   problem.params, period, problem.integrator);
      answer.note = c.note;
      return answer;
    }
    tried.push_back(direct_found_k
                        ? "the direct " + std::to_string(k) + "-step " + args.solver +
                              " solve's gait is not the one Newton on the " + std::to_string(k) +
                              "-step map reaches from the guess"
                        : "the direct " + std::to_string(k) + "-step " + args.solver +
                              " solve landed on a period-" + std::to_string(d) + " gait traversed " +
                              std::to_string(k / d) + " times");
  } else {
    tried.push_back("the direct " + std::to_string(k) + "-step " + args.solver + " solve failed (" +
                    direct.status + ": " + direct.message + ")");
  }
  tried.push_back(newton_said);
  // The direct solve's unconfirmed gait, when the other routes find none.
  auto direct_unconfirmed = [&](const std::string& cascade_said) {
    answer.ok = true;
    answer.gait = direct;
    answer.note = joined({"the direct " + std::to_string(k) + "-step " + args.solver +
                              " solve's gait, which Newton from the guess does not reach",
                          newton_said, "the doubling cascade: " + cascade_said},
                         "\n");
    return answer;
  };

  // 2. Newton's gait, polished by the solver asked for.
  if (flip.converged()) {
    answer.note = joined(tried, "\n");
    answer.gait = polish(problem, *base, flip.x, k, args.solver, answer.note);
    answer.ok = answer.gait.converged;
    if (answer.ok) return answer;
  }

  // 3. By hand: the period-one gait where the guess belongs, down the doubling cascade.
  int changed = 0;
  const std::string parameter = single_changed_parameter(problem, guess.params, &changed);
  if (parameter.empty()) {
    if (direct_found_k)
      return direct_unconfirmed("needs the guess at other parameters in exactly one (" +
                                std::to_string(changed) + " differ)");
    answer.failure = joined(tried, "; ") +
                     "; the doubling-cascade route needs the guess to belong to other "
                     "parameters than the run's in exactly one parameter (" +
                     std::to_string(changed) +
                     " differ): give guess.state at a parameter before the doublings and "
                     "--set the one to follow";
    return answer;
  }
  ContinuationOptions options = problem.continuation.value_or(ContinuationOptions{});
  const int index = parameter_index(base->info().parameters, parameter, base->info().name);
  const double target = problem.params[index];
  // At least ten points on the way: the cascade's doublings crowd together (Feigenbaum).
  options.max_step = std::min(options.max_step, std::abs(target - guess.params[index]) / 10.0);
  options.step = std::min(options.step, options.max_step);
  options.min_step = std::min(options.min_step, options.step);
  const CascadeRoute route = reach_period_k_by_cascade(base, guess.state, guess.params, parameter,
                                                       target, k, options, problem.integrator);
  if (!route.ok) {
    if (direct_found_k) return direct_unconfirmed(route.message);
    answer.failure = joined(tried, "; ") + "; by the doubling cascade: " + route.message;
    return answer;
  }
  tried.push_back("so reached by hand: " + route.message);
  answer.note = joined(tried, "\n");
  answer.gait = polish(problem, *base, route.x, k, args.solver, answer.note);
  answer.ok = answer.gait.converged;
  if (!answer.ok)
    answer.failure = joined(tried, "; ") + "; the cascade's gait did not polish: " + answer.gait.message;
  return answer;
}

}  // namespace gaitcycle::cli
