#pragma once
// Shortest round-trip text for a double (used in messages and output).

#include <string>

namespace gaitcycle {

std::string format_number(double value);

}  // namespace gaitcycle
