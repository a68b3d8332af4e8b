// The page of `selfsim view` when the build had no node and npm to build it (docs/viewer.md).
#include "cli/viewer_page.hpp"

namespace selfsim::cli {

bool viewer_built() { return false; }
std::string_view viewer_page_before() { return {}; }
std::string_view viewer_page_after() { return {}; }

}  // namespace selfsim::cli
