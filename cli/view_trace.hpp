// Checking a trace for `selfsim view`, and the trace's text made safe inside an HTML <script>.
#pragma once

#include <string>

#include "engine/model/json_input.hpp"

namespace selfsim::cli {

/// The newest trace version the viewer reads (docs/viewer.md).
inline constexpr int kViewerTraceVersion = 2;

/// Throws InputError `FILE: error: at POINTER: ...` at the first part of the trace the page
/// could not draw (a missing field, a wrong type, an unknown primitive, a newer version).
void check_view_trace(const JsonDocument& document);

/// JSON text with every `<` written `\u003c`, the same JSON, which cannot end a <script>.
std::string escape_for_script(const std::string& json);

}  // namespace selfsim::cli
