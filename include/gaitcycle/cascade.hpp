#pragma once
/// @file
/// Period-doubling cascades: a branch continued in one parameter, switching onto the
/// period-doubled branch at the first period doubling met on each branch; and the route a
/// user takes by hand to a period-k gait that a direct k-step solve misses (the period-one
/// gait where the guess belongs, then down the cascade to the parameter asked for).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "gaitcycle/continuation.hpp"
#include "gaitcycle/hybrid_model.hpp"
#include "gaitcycle/simulation.hpp"

namespace gaitcycle {

/// One branch of a cascade: the gait's steps per cycle and its continuation.
struct CascadeBranch {
  int cycle_steps = 1;        ///< steps per cycle of the branch's gaits
  ContinuationResult result;  ///< the branch's continuation
};

/// Continues the period-options.cycle_steps gait near `guess` (at parameter options.from)
/// toward options.to and, on each branch, switches at the first period doubling met onto
/// the doubled branch (switch_at_period_doubling) and follows it to options.to as well, as
/// long as its steps per cycle do not exceed max_cycle_steps. Branches come in the order
/// they were started; the first is the starting branch. When options.should_stop asks to
/// stop, the running branch ends (ContinuationStatus::kInterrupted) and no further one
/// starts.
std::vector<CascadeBranch> continue_cascade(std::shared_ptr<const HybridModel> base,
                                            const Eigen::VectorXd& guess, const Eigen::VectorXd& p,
                                            const ContinuationOptions& options, int max_cycle_steps,
                                            const IntegratorOptions& integrator);

/// The outcome of reach_period_k_by_cascade.
struct CascadeRoute {
  bool ok = false;             ///< whether the period-k branch reached the target
  std::string message;        ///< the route taken (or where it broke off)
  Eigen::VectorXd x;          ///< fixed point of the k-step map at the target (if ok)
  std::vector<double> doublings;  ///< parameter values of the period doublings passed
};

/// A period-k gait (k a power of two, >= 2) at parameter `parameter` = `target`: the
/// period-one gait near `guess` at parameters p_guess (where the guess belongs), continued
/// in `parameter` to `target` down the doubling cascade (continue_cascade with
/// max_cycle_steps = k); the end of the period-k branch is the answer. `options` supplies
/// step sizes and tolerances (its parameter, from, to and cycle_steps are set here).
CascadeRoute reach_period_k_by_cascade(std::shared_ptr<const HybridModel> base,
                                       const Eigen::VectorXd& guess, const Eigen::VectorXd& p_guess,
                                       const std::string& parameter, double target, int k,
                                       ContinuationOptions options,
                                       const IntegratorOptions& integrator);

}  // namespace gaitcycle
