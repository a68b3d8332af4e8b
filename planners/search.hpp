// The search for actions that bring mental-state goals about (the paper's Algorithm 1): the
// hypothetical robot tries sequences of actions, frame by frame, and returns the first that
// meets every goal, or the one that came closest.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/action/ports.hpp"
#include "engine/bt/tree.hpp"
#include "engine/goals/tracker.hpp"
#include "engine/sim/problem.hpp"
#include "planners/concealment.hpp"

namespace selfsim {

/// The order in which sequences are tried (docs/planning.md).
enum class SearchStrategy {
  kDepthFirst,          ///< `dfs`: the paper's order, one snapshot per action boundary
  kBestFirst,           ///< `best-first`: least simulated time plus the open goals' estimate
  kIterativeDeepening,  ///< `iterative-deepening`: depth-first to depth 1, 2, ... max_depth
  kLiteral,             ///< `literal`: the paper's loop, every sequence simulated from the start
};

/// `dfs`, `best-first`, `iterative-deepening`, `literal`.
const char* strategy_name(SearchStrategy strategy);
/// The strategy named `name`, or nullopt.
std::optional<SearchStrategy> strategy_from_name(const std::string& name);
/// Every strategy's name, for messages.
std::vector<std::string> strategy_names();

/// How actions whose parameters name nothing the goals mention are treated (docs/planning.md).
enum class Relevance {
  kOrder,  ///< tried after the relevant ones (the default: the search stays complete)
  kPrune,  ///< not tried at all
  kOff,    ///< tried in the actions' own order
};

/// One action of a plan, as the search simulated it.
struct PlanStep {
  std::string action;
  ActionParams params;
  std::int64_t start_frame = 0;
  std::int64_t end_frame = 0;
};

/// One sequence the search simulated, in the order it did (docs/trace.md, "SEARCH").
struct TriedSequence {
  long long id = 0;             ///< from 0, in the order simulated
  long long parent = -1;        ///< the sequence it extends by one action, or -1
  std::vector<PlanStep> steps;  ///< its actions with their parameters (frames not kept)
  std::string end;              ///< met, unmet, violated, action_failed, too_long, cut, repeated
  std::string goal;             ///< the goal broken, or the first one open; "" when none
  std::int64_t frame = -1;      ///< the frame it ended on
};

/// Told of every sequence the search simulates (not owned; outside the search's state, as a
/// simulator's listeners are). Re-simulations for motion samples and minimising are not told.
class SearchListener {
 public:
  virtual ~SearchListener() = default;
  virtual void sequence_tried(const TriedSequence& sequence) = 0;
};

/// What the search is given besides the problem.
struct SearchOptions {
  SearchStrategy strategy = SearchStrategy::kBestFirst;
  int max_depth = 8;                 ///< actions in one sequence at most
  long long max_sequences = 3000;    ///< sequences simulated at most (the budget that decides)
  long long max_frames = 3'000'000;  ///< frames simulated at most, all sequences together
  std::int64_t max_action_frames = 30 * 120;  ///< one action still running after these fails
  double time_limit_s = 300;  ///< wall-time safety limit only: reported when it stops
  int motion_samples = 1;     ///< motions per action that must hide (docs/planning.md)
  /// The concealing headings and poses (docs/actions.md, "Concealing headings"). By default
  /// only for a secret two or more people must not see: with one watcher, on the paper's
  /// conditions, they add sequences (hide 33 -> 57, decoy 30 -> 45) and find the same plans.
  ConcealingHeadings concealing_headings = ConcealingHeadings::kAuto;
  Relevance relevance = Relevance::kOrder;
  /// The action types the search may use; empty: every type in the problem's registry.
  std::vector<std::string> actions;
  /// Set from outside (a Ctrl-C handler) to stop the search with the best so far.
  const std::atomic<bool>* interrupt = nullptr;
  /// Told of every sequence tried (a trace's `search`); null: nobody.
  SearchListener* listener = nullptr;
};

/// Figures of the search, for the report and the progress line.
struct SearchStats {
  std::string strategy;
  long long simulations = 0;       ///< actions simulated (one per tried sequence's last action)
  long long frames = 0;            ///< frames simulated in all
  long long failed_sequences = 0;  ///< sequences that ended without meeting the goals
  long long expanded = 0;          ///< boundaries whose next actions were tried
  long long motion_checks = 0;     ///< candidates re-simulated with other motion seeds
  long long minimise_checks = 0;   ///< shorter plans tried once one was found
  long long repeated_states = 0;   ///< sequences that reached a state reached before
  long long known_failures = 0;    ///< candidates not tried: they failed at once from that world
  int max_depth_reached = 0;
  double wall_ms = 0;
  std::string stopped_by;  ///< "", "max_sequences", "max_frames", "time_limit", "interrupt"
};

/// What became of one goal over the search: in how many tried sequences it was violated (an
/// `always`/`never` broken) or not met when the sequence ended, and the earliest frame.
struct GoalFate {
  std::string goal;  ///< canonical text with its modality
  long long violated = 0;
  long long unmet = 0;
  std::int64_t earliest_violation_frame = -1;
};

/// Called now and then while searching (after the first simulation, then every 16).
struct SearchProgress {
  const SearchStats& stats;
  int depth = 0;           ///< of the sequence just simulated
  int best_goals_met = 0;  ///< goals met by the closest sequence so far
  int goals = 0;
};
using ProgressCallback = std::function<void(const SearchProgress&)>;

/// The search's answer.
struct SearchResult {
  bool found = false;
  std::vector<PlanStep> steps;  ///< the plan, or the closest sequence when not found
  std::uint64_t seed = 1;       ///< the simulation seed the steps' motions come from
  int goals_met = 0;            ///< by `steps` when the plan ends
  std::vector<GoalFate> fates;  ///< one per goal, in goal order
  SearchStats stats;
};

/// `steps` as a behaviour tree: a Sequence of their actions (InputError for an unknown one).
bt::Tree sequence_tree(const std::vector<PlanStep>& steps, const ActionRegistry& registry,
                       const std::string& id);

/// The plan as a behaviour tree: a Sequence of its actions, each motion action with the seed it
/// was checked with (`seed`), so it makes those motions, frame for frame, whatever the sim's seed.
bt::Tree plan_tree(const SearchResult& result, const ActionRegistry& registry,
                   const std::string& id);

/// Searches for a sequence of actions of the problem's registry that meets every goal of the
/// problem (docs/planning.md). The problem's services must provide a motion planner for the
/// motion actions. The same problem, options and seed give the same result, byte for byte:
/// only counted work (sequences, frames) decides; the wall-time limit is a safety net, and
/// `stats.stopped_by` says when it acted. Throws std::invalid_argument for a problem without
/// goals and InputError for an unknown action type in `options.actions`.
SearchResult search(const Problem& problem, const SearchOptions& options,
                    const ProgressCallback& progress = {});

}  // namespace selfsim
