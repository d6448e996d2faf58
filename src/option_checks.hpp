#pragma once
// Range checks for solver options: each throws InvalidInput naming the option group, the
// field, the value and what is accepted.

#include <string>

namespace gaitcycle {

void require_positive(const char* group, const char* field, double value);
void require_non_negative(const char* group, const char* field, double value,
                          const char* note = nullptr);
void require_integer_in(const char* group, const char* field, int value, int lower, int upper);

}  // namespace gaitcycle
