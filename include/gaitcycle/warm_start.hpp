#pragma once
/// @file
/// The paper's IVP warm start (its Section 2.2 and Appendix B): from a small arbitrary
/// state, walk with the swing foot's every touch of the slope as an event (the mid-stance
/// scuff included), applying the impact map each time, until the motion settles; the last
/// post-event state, with the period guess of the paper's bvp4c call (pi), starts the
/// shooting NLP with the true heel-strike guard.
///
/// As printed, Appendix B's event `collision1 = cos(theta) - cos(phi) - theta` (direction
/// -1) starts negative and never crosses zero downward from the paper's own start
/// [0.01, 0.02, -0.01, 0]: the walker falls forward before any event. The paper's own
/// eq. (10), the swing foot's height cos(theta) - cos(phi - theta), is what its text
/// describes; with it the walk settles to a periodic scuff cycle. The jump matters too: the
/// paper applies Garcia's heel-strike formulas (theta+ = -theta, phi+ = -2 theta, ...) at
/// every event, i.e. the impact map evaluated on the heel-strike section phi = 2 theta; the
/// physical impact map at a scuff (legs parallel) barely moves the legs and the walker
/// falls. Models supply the event and that jump through HybridModel::warm_start_guard and
/// HybridModel::warm_start_reset.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/hybrid_model.hpp"
#include "gaitcycle/simulation.hpp"

namespace gaitcycle {

/// Settings of ivp_warm_start().
struct IvpOptions {
  std::vector<double> start;  ///< first state (empty: ModelInfo::ivp_start)
  int events = 50;            ///< scuff-or-strike steps to walk (the paper's 50)
  double period = 3.14159265358979;  ///< period guess for the NLP (the paper's bvp4c start)
  void validate() const;      ///< throws InvalidInput naming the field
};

/// The guess made by ivp_warm_start().
struct IvpWarmStart {
  bool ok = false;             ///< the walk completed and a guess was made
  std::string message;         ///< what happened (the reason if not ok)
  Eigen::VectorXd state;       ///< the guess: the last post-event state
  double period = 0.0;         ///< the guess period (IvpOptions::period)
  int events = 0;              ///< events walked
  double last_cycle = 0.0;     ///< duration of the last scuff-to-scuff step
  double settling = 0.0;       ///< max |x+ - previous x+| over the last step: how settled
};

/// Walks `model` at parameters `p` (size m) from IvpOptions::start with the warm-start
/// events (see the file's description) and returns the last post-event state as a guess.
/// Throws InvalidInput if the model has no warm-start event or on bad options.
IvpWarmStart ivp_warm_start(const HybridModel& model, const Eigen::VectorXd& p,
                            const IvpOptions& options, const IntegratorOptions& integrator);

}  // namespace gaitcycle
