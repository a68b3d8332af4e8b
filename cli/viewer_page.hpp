// The page `selfsim view` writes, built from viewer/ by the build (viewer/build.mjs generates its
// definition; without node at build time, cmake/viewer_page_absent.cpp says it is absent).
#pragma once

#include <string_view>

namespace selfsim::cli {

/// Whether this binary holds the page (false when node and npm were missing at build time).
bool viewer_built();
/// The page up to where the trace's JSON goes, and the rest after it.
std::string_view viewer_page_before();
std::string_view viewer_page_after();

}  // namespace selfsim::cli
