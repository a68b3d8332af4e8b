// The search's limits: the counted budgets that decide its outcome, and the safety nets.
#pragma once

#include <chrono>

#include "planners/search.hpp"

namespace selfsim::search_detail {

/// True when the search must stop, and then `stats.stopped_by` says why: a counted budget first
/// (`max_sequences`, `max_frames`: deterministic), then Ctrl-C (`interrupt`) and the wall clock
/// since `started` (`time_limit`), which are safety nets only. Once stopped, stays stopped.
bool budget_spent(const SearchOptions& options, std::chrono::steady_clock::time_point started,
                  SearchStats& stats);

}  // namespace selfsim::search_detail
