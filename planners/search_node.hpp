// What the search keeps while it runs: its action boundaries (nodes), the candidates made at
// each, and what became of a simulated candidate.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/action/registry.hpp"
#include "planners/search.hpp"
#include "planners/search_runs.hpp"

namespace selfsim::search_detail {

// An action boundary (search_runs.hpp) and how the search reached it.
struct Node : Boundary, std::enable_shared_from_this<Node> {
  std::vector<PlanStep> steps;
  double g = 0;                        // simulated seconds
  int h = 0;                           // the estimate, in actions
  std::shared_ptr<const Node> parent;  // the boundary before the last step (null at the start)
  long long sequence = -1;             // the id of the tried sequence that reached it
};
using NodePtr = std::shared_ptr<const Node>;

struct Candidate {
  const ActionType* type = nullptr;
  ActionParams params;
  int tier = 0;                   // 0 relevant, 1 not
  int estimate = 0;               // open goals' actions after its stated expectations
  WorldState expected;            // the boundary's believed world with those expectations applied
  std::uint64_t failure_key = 0;  // of the action, its parameters and the world
};

enum class End { kContinues, kActionFailed, kViolated, kTooLong, kBudget, kRepeats };

struct Outcome {
  End end = End::kContinues;
  NodePtr node;  // the boundary after the action (kContinues)
  std::vector<PlanStep> steps;
  bool met = false;
  int goals_met = 0;
  std::int64_t frame = 0;
  std::string reason;
  bool at_once = false;  // the action failed on its first tick, no frame simulated
};

}  // namespace selfsim::search_detail
