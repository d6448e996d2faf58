#pragma once
// `find --cycle-steps K`: a period-K gait, by the direct K-step solve from the guess and,
// when that fails, lands on a gait of lower period or reaches one Newton from the guess
// does not, the way a user goes by hand: a restart along the flip direction of the
// lower-period gait, then the period-one gait where the guess belongs followed down the
// doubling cascade to the parameters asked for.

#include <memory>
#include <string>

#include "find_request.hpp"
#include "found_gait.hpp"
#include "gaitcycle/problem.hpp"
#include "gaitcycle/repeated_step_model.hpp"
#include "user_guess.hpp"

namespace gaitcycle::cli {

struct CycleAnswer {
  bool ok = false;
  FoundGait gait;       ///< of the K-step map (when ok)
  std::string note;     ///< the route taken, when it was not the direct solve
  std::string failure;  ///< why no period-K gait was found (when !ok)
};

/// `cycle_problem` is the problem with its model replaced by `cycle` (K steps as one).
CycleAnswer find_period_k(const Problem& cycle_problem, const RepeatedStepModel& cycle,
                          std::shared_ptr<const HybridModel> base, const UserGuess& guess,
                          const FindRequest& request);

}  // namespace gaitcycle::cli
