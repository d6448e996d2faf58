#include "continuation_steps.hpp"

#include <algorithm>

#include "echo.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"

namespace gaitcycle {
namespace {

// How a given value is named as the other side of a relation: "--max-step (0.01)",
// "continuation.max_step of FILE (0.02)".
std::string other(const GivenStep& s) {
  return s.name + (s.file.empty() ? "" : " of " + echo_path(s.file)) + " (" +
         format_number(*s.value) + ")";
}

[[noreturn]] void blame(const GivenStep& s, const std::string& accepted) {
  throw InvalidInput((s.file.empty() ? "" : echo_path(s.file) + ": ") + s.name + " = " +
                     format_number(*s.value) + ": must be " + accepted);
}

// `low` <= `high`, both given: otherwise the flag (or else `low`) is blamed.
void require_order(const GivenStep& low, const GivenStep& high) {
  if (!low.value || !high.value || *low.value <= *high.value) return;
  if (high.flag && !low.flag) blame(high, ">= " + other(low));
  blame(low, "<= " + other(high));
}

}  // namespace

void resolve_steps(const GivenStep& step, const GivenStep& min_step, const GivenStep& max_step,
                   ContinuationOptions& options) {
  require_order(min_step, max_step);
  require_order(min_step, step);
  require_order(step, max_step);
  const ContinuationOptions defaults;
  double s = step.value.value_or(defaults.step);
  if (!step.value) {
    if (max_step.value) s = std::min(s, *max_step.value);
    if (min_step.value) s = std::max(s, *min_step.value);
  }
  options.step = s;
  options.min_step = min_step.value.value_or(std::min(defaults.min_step, s));
  options.max_step = max_step.value.value_or(std::max(defaults.max_step, s));
}

}  // namespace gaitcycle
