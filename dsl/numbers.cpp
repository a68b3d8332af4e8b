// Numbers as selfsim writes them: the shortest exact text, and fixed decimals.
#include "dsl/numbers.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace selfsim {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// True when `text` is a decimal number as parse_decimal reads them.
bool decimal_shape(const std::string& text) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < n && is_digit(text[i])) ++i, ++digits;
  if (i < n && text[i] == '.') {
    ++i;
    while (i < n && is_digit(text[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t exponent = 0;
    while (i < n && is_digit(text[i])) ++i, ++exponent;
    if (exponent == 0) return false;
  }
  return i == n;
}

}  // namespace

std::optional<double> parse_decimal(const std::string& text) {
  if (!decimal_shape(text)) return std::nullopt;
  const double value = std::strtod(text.c_str(), nullptr);
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

std::string decimal_problem(const std::string& text) {
  if (parse_decimal(text)) return "";
  std::size_t start = (!text.empty() && (text[0] == '+' || text[0] == '-')) ? 1 : 0;
  if (text.size() > start + 1 && text[start] == '0' &&
      (text[start + 1] == 'x' || text[start + 1] == 'X')) {
    return "hex numbers are not read: write numbers in decimal";
  }
  if (decimal_shape(text)) return "the number is too large";
  return "not a decimal number";
}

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
