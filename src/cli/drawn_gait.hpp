#pragma once
// The gait a picture draws, and the walk from its fixed point that angles, phase and walk
// pictures are made of.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "found_gait.hpp"
#include "gaitcycle/problem.hpp"
#include "gaitcycle/simulation.hpp"
#include "gaitcycle/stability.hpp"

namespace gaitcycle::cli {

struct DrawnGait {
  std::shared_ptr<const HybridModel> owner;  ///< keeps `model` alive
  const HybridModel* model = nullptr;        ///< one step per step (a period-K gait's base)
  Eigen::VectorXd params;
  IntegratorOptions integrator;
  Eigen::VectorXd x;   ///< fixed point, just after heel strike
  double period = 0.0; ///< of the whole cycle
  int cycle_steps = 1; ///< steps per cycle (K of a period-K gait)
  Eigen::VectorXcd multipliers;  ///< of the cycle's map on the section
  bool stable = false;
  std::string title;   ///< "simplest, γ = 0.009" (enhanced text)
};

/// The gait `find` reports, for `find --plot`: `problem.model` may be a RepeatedStepModel
/// (--cycle-steps K), whose base is then drawn.
DrawnGait drawn_gait(const Problem& problem, const FoundGait& gait, const Stability& stability);

/// The gait of a problem file by the route `find` takes by default: the guess (`state`, or
/// guess.state) solved with `solver`, or without a guess the global search's most stable
/// gait. ok = false with the reason when there is none.
struct DrawnGaitAnswer {
  bool ok = false;
  DrawnGait gait;
  std::string failure;
};
DrawnGaitAnswer find_drawn_gait(const Problem& problem, const std::optional<std::string>& state,
                                const std::string& solver);

/// One recorded sample of a walk.
struct WalkSample {
  double time;
  int step, phase;
  Eigen::VectorXd x;
};

/// `steps` steps from the gait's fixed point, sampled every `output_dt` of each phase
/// (and at its start and event). Each phase's samples run from its first state (the
/// previous reset's output) to its event state; the first sample is time 0 at the fixed
/// point. A walk that falls stops there (walk.completed() is false).
struct WalkTrace {
  std::vector<WalkSample> samples;
  WalkResult walk;
};
WalkTrace trace_walk(const DrawnGait& gait, int steps, double output_dt);

/// The period and stability in words for a title: "period 3.8825, stable".
std::string gait_summary(const DrawnGait& gait);

/// " (fell in step 3 of 4: fell forward ...)" for a title, or "" for a completed walk.
std::string fall_note(const WalkTrace& trace, int steps);

}  // namespace gaitcycle::cli
