// The search's strategy names and the plan as a tree.
#include <memory>

#include "planners/search.hpp"

namespace selfsim {

const char* strategy_name(SearchStrategy strategy) {
  switch (strategy) {
    case SearchStrategy::kDepthFirst:
      return "dfs";
    case SearchStrategy::kBestFirst:
      return "best-first";
    case SearchStrategy::kIterativeDeepening:
      return "iterative-deepening";
    case SearchStrategy::kLiteral:
      return "literal";
  }
  return "?";
}

std::vector<std::string> strategy_names() {
  return {"dfs", "best-first", "iterative-deepening", "literal"};
}

std::optional<SearchStrategy> strategy_from_name(const std::string& name) {
  for (SearchStrategy s : {SearchStrategy::kDepthFirst, SearchStrategy::kBestFirst,
                           SearchStrategy::kIterativeDeepening, SearchStrategy::kLiteral}) {
    if (name == strategy_name(s)) return s;
  }
  return std::nullopt;
}

bt::Tree sequence_tree(const std::vector<PlanStep>& steps, const ActionRegistry& registry,
                       const std::string& id) {
  std::vector<std::unique_ptr<bt::Node>> children;
  for (const PlanStep& step : steps) {
    children.push_back(bt::action(registry, step.action, step.params));
  }
  return bt::Tree(id, std::make_unique<bt::Sequence>(std::move(children)));
}

bt::Tree plan_tree(const SearchResult& result, const ActionRegistry& registry,
                   const std::string& id) {
  return sequence_tree(result.steps, registry, id);
}

}  // namespace selfsim
