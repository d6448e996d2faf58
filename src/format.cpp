#include "format.hpp"

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace gaitcycle {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  // The fewest significant digits that read back to the same double.
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  // %g writes 40 as "4e+01": between 10 and 1e16 the plain digits are as short to read
  // and read back the same ("40", "1000000000000").
  const double magnitude = std::fabs(value);
  if (std::strchr(buffer, 'e') && magnitude >= 10.0 && magnitude < 1e16) {
    const int exponent = static_cast<int>(std::floor(std::log10(magnitude)));
    const int significant = static_cast<int>(std::strcspn(buffer, "e")) - (value < 0) -
                            (std::strchr(buffer, '.') ? 1 : 0);
    char plain[40];
    std::snprintf(plain, sizeof plain, "%.*f", std::max(0, significant - 1 - exponent), value);
    if (std::strtod(plain, nullptr) == value) return plain;
  }
  return buffer;
}

}  // namespace gaitcycle
