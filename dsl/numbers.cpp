// Numbers as selfsim writes them: the shortest exact text, and fixed decimals.
#include "dsl/numbers.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace selfsim {

std::string format_number(double value) {
  char buffer[32];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    // %g picks the exponent form for 30 at precision 1 ("3e+01"); keep it only for tiny or
    // huge magnitudes.
    const bool exponent = std::strchr(buffer, 'e') != nullptr;
    const bool ordinary = std::abs(value) >= 1e-4 && std::abs(value) < 1e15;
    if (std::strtod(buffer, nullptr) == value && !(exponent && ordinary)) break;
  }
  return buffer;
}

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace selfsim
