// Numbers as selfsim writes them in messages and text output: exact and short, or fixed.
#pragma once

#include <optional>
#include <string>

namespace selfsim {

/// The shortest text that reads back as exactly `value` ("0.1", "30", "1e-07"), for messages
/// that quote a user's number.
std::string format_number(double value);

/// A number a user wrote, read strictly as a decimal: an optional sign, digits with an optional
/// fraction, an optional exponent ("3", "-0.5", "2.5e3", ".5"). Anything else is not a number,
/// however strtod would read it: hex ("0x10"), "inf", "nan", spaces, trailing text. Empty when
/// the text is not one, or its value is not finite.
std::optional<double> parse_decimal(const std::string& text);

/// Why `text` is not a decimal number, for messages: "" when it is one, else e.g. "hex numbers
/// are not read (write 16, not 0x10)" or "not a decimal number".
std::string decimal_problem(const std::string& text);

/// `value` with exactly `decimals` digits after the point ("0.25" for 0.25, 2), for tables.
std::string fixed(double value, int decimals);

}  // namespace selfsim
