#include "option_checks.hpp"

#include "schema.hpp"

namespace gaitcycle {
namespace {

std::string name(const char* group, const char* field) { return std::string(group) + "." + field; }

}  // namespace

void require_positive(const char* group, const char* field, double value) {
  schema::check(name(group, field), value, schema::above(0.0));
}

void require_non_negative(const char* group, const char* field, double value, const char* note) {
  schema::check(name(group, field), value, schema::at_least(0.0, note));
}

void require_integer_in(const char* group, const char* field, int value, int lower, int upper) {
  schema::check(name(group, field), std::int64_t{value}, schema::integers(lower, upper));
}

}  // namespace gaitcycle
