// People's walks in the observer mode, planned by the robot's own SE(2) search with FCL validity.
#pragma once

#include <cstdint>

#include "engine/replay/walks.hpp"
#include "planners/motion.hpp"

namespace selfsim {

/// Settings of the planned walks.
struct WalkSettings {
  double clearance = 0.05;  ///< kept between a walker's body and anything it passes (m)
  /// Twice the most a walker moves between two validity checks (m; within the clearance).
  double check_step = 0.08;
  /// The work one walk may take (validity checks, never wall time).
  MotionBudget budget{200000, 10.0, 20000};
  int searches = 1;         ///< independent searches, the shortest simplified way kept
  int shortcut_rounds = 4;  ///< rounds of random shortcuts after vertex reduction
};

/// Walks planned in SE(2) by the same OMPL search the robot's base uses (motion_search), each
/// state checked by FCL: the walker's body as an upright cylinder against the static bodies
/// (closed doors' bodies included, open ones left out) and the other present agents' bodies.
/// Deterministic: a walk's seeds come from the planner's seed and the query alone.
class PlannedWalks : public WalkPlanner {
 public:
  explicit PlannedWalks(std::uint64_t seed = 1, WalkSettings settings = {});
  WalkPlan plan(const SceneModel& scene, const WorldState& world, int agent,
                const std::vector<Eigen::Vector2d>& goals) override;
  /// Validity checks made by every search so far (what the budgets count).
  long long checks() const { return checks_; }

 private:
  std::uint64_t seed_;
  WalkSettings settings_;
  long long checks_ = 0;
};

}  // namespace selfsim
