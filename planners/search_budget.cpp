// The search's limits, counted budgets before the safety nets.
#include "planners/search_budget.hpp"

namespace selfsim::search_detail {

bool budget_spent(const SearchOptions& options, std::chrono::steady_clock::time_point started,
                  SearchStats& stats) {
  if (!stats.stopped_by.empty()) return true;
  if (stats.simulations >= options.max_sequences) {
    stats.stopped_by = "max_sequences";
  } else if (stats.frames >= options.max_frames) {
    stats.stopped_by = "max_frames";
  } else if (options.interrupt != nullptr && options.interrupt->load()) {
    stats.stopped_by = "interrupt";
  } else if (std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() >
             options.time_limit_s) {
    stats.stopped_by = "time_limit";
  }
  return !stats.stopped_by.empty();
}

}  // namespace selfsim::search_detail
