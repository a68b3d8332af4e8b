// Numbers as selfsim writes them in messages and text output: exact and short, or fixed.
#pragma once

#include <string>

namespace selfsim {

/// The shortest text that reads back as exactly `value` ("0.1", "30", "1e-07"), for messages
/// that quote a user's number.
std::string format_number(double value);

/// `value` with exactly `decimals` digits after the point ("0.25" for 0.25, 2), for tables.
std::string fixed(double value, int decimals);

}  // namespace selfsim
