#pragma once
// Range checks for solver options by group and field, for code that has no rule in
// limits.hpp: each throws InvalidInput "GROUP.FIELD = VALUE: must be ..." like the schema.

#include <string>

namespace gaitcycle {

void require_positive(const char* group, const char* field, double value);
void require_non_negative(const char* group, const char* field, double value,
                          const char* note = nullptr);
void require_integer_in(const char* group, const char* field, int value, int lower, int upper);

}  // namespace gaitcycle
