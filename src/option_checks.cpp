#include "option_checks.hpp"

#include <cmath>

#include "format.hpp"
#include "gaitcycle/errors.hpp"

namespace gaitcycle {
namespace {

[[noreturn]] void reject(const char* group, const char* field, const std::string& value,
                         const std::string& accepted) {
  throw InvalidInput(std::string(group) + " option '" + field + "' = " + value + ": must be " +
                     accepted);
}

}  // namespace

void require_positive(const char* group, const char* field, double value) {
  if (!(std::isfinite(value) && value > 0.0))
    reject(group, field, format_number(value), "a finite number > 0");
}

void require_non_negative(const char* group, const char* field, double value, const char* note) {
  if (!(std::isfinite(value) && value >= 0.0))
    reject(group, field, format_number(value),
           std::string("a finite number >= 0") + (note ? std::string(" (") + note + ")" : ""));
}

void require_integer_in(const char* group, const char* field, int value, int lower, int upper) {
  if (value < lower || value > upper)
    reject(group, field, std::to_string(value),
           "an integer in [" + std::to_string(lower) + ", " + std::to_string(upper) + "]");
}

}  // namespace gaitcycle
