// The sequences a search tried, kept (to a limit) and written as the trace's `search`.
#include "planners/search_log.hpp"

namespace selfsim {

void SearchLog::sequence_tried(const TriedSequence& sequence) {
  if (sequence.end == "met") chosen_ = sequence.id;
  if (static_cast<long long>(sequences_.size()) >= limit_) {
    ++omitted_;
    return;
  }
  sequences_.push_back(sequence);
}

nlohmann::ordered_json search_json(const SearchLog& log, const std::string& strategy) {
  using nlohmann::ordered_json;
  ordered_json sequences = ordered_json::array();
  for (const TriedSequence& tried : log.sequences()) {
    ordered_json actions = ordered_json::array();
    for (const PlanStep& step : tried.steps) {
      ordered_json params = ordered_json::object();
      for (const auto& [key, value] : step.params.values()) params[key] = value;
      actions.push_back({{"action", step.action}, {"params", params}});
    }
    sequences.push_back(
        {{"id", tried.id},
         {"parent", tried.parent},
         {"actions", actions},
         {"end", tried.end},
         {"goal", tried.goal.empty() ? ordered_json(nullptr) : ordered_json(tried.goal)},
         {"frame", tried.frame}});
  }
  return {{"strategy", strategy},
          {"limit", log.limit()},
          {"omitted", log.omitted()},
          {"sequences", sequences},
          {"chosen", log.chosen()}};
}

}  // namespace selfsim
