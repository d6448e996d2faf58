#pragma once
// Internal: a continuation's step sizes from what was given (a problem file's fields, then
// flags) and the defaults. Given values are never changed; a missing one takes its
// default moved into the order min_step <= step <= max_step set by the given ones (so
// `--max-step 1e-4` alone makes the first step 1e-4, not max_step 1e-3), and given values
// out of that order are an error that blames a flag before a file's field. A given step
// must also move the parameter past rounding, and step and min_step not exceed |to - from|.

#include <optional>
#include <string>

#include "gaitcycle/continuation.hpp"

namespace gaitcycle {

/// One step size as given: its value (unset: not given), its name in messages ("--step",
/// "continuation.step") and, for a file's field named where the file is not already in
/// front of the message, the file.
struct GivenStep {
  std::optional<double> value;  ///< unset: take the default
  std::string name;             ///< e.g. "--step" or "continuation.step"
  std::string file;             ///< the file of a file's field, else ""
  bool flag = false;            ///< a flag: blamed first when two given values disagree
};

/// Sets options.step, min_step and max_step; throws InvalidInput when given values are out
/// of order ("--min-step = 0.1: must be <= --max-step (0.01)") or out of range; reads
/// options.from, to and parameter.
void resolve_steps(const GivenStep& step, const GivenStep& min_step, const GivenStep& max_step,
                   ContinuationOptions& options);

}  // namespace gaitcycle
