#include "continuation_steps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

// A given step the parameter's rounding resolves: at least 16 ulp of its largest |value|
// (below that no point moves), and for the first steps at most the range (one crosses it).
void require_in_range(const GivenStep& s, const ContinuationOptions& o, bool up_to_range) {
  if (!s.value) return;
  const double range = std::abs(o.to - o.from);
  const double floor = 16 * std::numeric_limits<double>::epsilon() * std::max(std::abs(o.from), std::abs(o.to));
  if (*s.value < floor)
    blame(s, ">= " + format_number(floor) + " (16 ulp of " + o.parameter + " = " +
                 format_number(std::max(std::abs(o.from), std::abs(o.to))) + ": a smaller step does not move it)");
  if (up_to_range && *s.value > range)
    blame(s, "<= " + format_number(range) + " (the whole range from " + format_number(o.from) + " to " +
                 format_number(o.to) + ")");
}

}  // namespace

void resolve_steps(const GivenStep& step, const GivenStep& min_step, const GivenStep& max_step,
                   ContinuationOptions& options) {
  require_order(min_step, max_step);
  require_order(min_step, step);
  require_order(step, max_step);
  require_in_range(step, options, true);
  require_in_range(min_step, options, true);
  require_in_range(max_step, options, false);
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
