// The path search behind MotionPlanner: one OMPL query (RRTConnect, then simplification) over a
// described space, seeded per query and ended by a budget of work (OMPL stays in the .cpp).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "planners/motion.hpp"

namespace selfsim::motion_search {

/// A path: each waypoint the planned coordinates (base: x, y, yaw; arm: its joint values).
using Path = std::vector<std::vector<double>>;

/// The space one query searches and how its states are checked.
struct SearchSpace {
  enum class Kind { kBase, kArm };
  Kind kind = Kind::kArm;
  std::vector<double> lower, upper;  ///< the sampled box (base: x, y, yaw)
  double turn_weight = 1;            ///< base: the weight of turning against translation
  double resolution = 0.01;          ///< validity checking step, a fraction of the space's extent
  /// Rounds of random shortcuts after vertex reduction (0: vertex reduction only).
  int shortcut_rounds = 0;
  /// Searches made, each with its own seeds and each simplified; the shortest path is kept.
  int searches = 1;
  /// Whether the state with these coordinates is free of collision.
  std::function<bool(const double* coordinates)> valid;
  /// Base only, optional, both or neither: `begin_edge(step)` starts proofs along a straight
  /// edge whose states are `step` apart (x, y, and the turn); `free_steps(coordinates, index,
  /// enough)` says how many steps the edge's state `index` at these coordinates may make either
  /// way with every state on the way certainly free (`valid` would find it free), at most
  /// `enough`, or below 0 when the state itself is not proven. Proven states are counted as
  /// checked without a test.
  std::function<void(const Vec3& step)> begin_edge;
  std::function<double(const double* coordinates, int index, double enough)> free_steps;
};

/// What ended a search.
enum class SearchEnd { kSolved, kBudget, kSafetyTime };

/// A search's outcome: the simplified path when solved, and the work done either way.
struct SearchOutcome {
  SearchEnd end = SearchEnd::kBudget;
  Path path;
  MotionWork work;
  /// The smallest budget with which the same search solves: one more than the checks made when
  /// it last asked whether to stop.
  long long budget_needed = 0;
};

/// Searches `space` from `start` to `goal`: RRTConnect to an exact solution (with extensions of
/// `range_fraction` of the space's extent) until `budget` is spent, then vertex reduction and, if
/// the space asks for them, rounds of shortcuts within the budget's simplification checks. The
/// sampler, planner and simplifier each get a seed derived from `seed`.
SearchOutcome search_path(const SearchSpace& space, const std::vector<double>& start,
                          const std::vector<double>& goal, std::uint64_t seed,
                          const MotionBudget& budget, double range_fraction);

}  // namespace selfsim::motion_search
