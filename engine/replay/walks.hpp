// How people find their way in the observer mode: the walk planner interface the replay asks.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"

namespace selfsim {

/// A planned walk: the way on the floor from where the walker stands to the goal it reached.
struct WalkPlan {
  bool found = false;
  std::vector<Eigen::Vector2d> points;  ///< from the walker's place to the goal (found only)
  int goal = -1;                        ///< which of the goals asked for it reached
  std::string reason;                   ///< why there is no walk (not found only)
};

/// Plans people's walks for the observer (a mutable service, handed in, never held by a value).
/// planners/walks.hpp implements it with the robot's own OMPL base planner and FCL; the engine
/// knows only this interface.
class WalkPlanner {
 public:
  virtual ~WalkPlanner() = default;
  /// A way for `agent` from where `world` puts it to the first of `goals` (in order) that it can
  /// stand at and reach, clear of walls, closed doors, fixed bodies and other people; the same
  /// inputs give the same walk.
  virtual WalkPlan plan(const SceneModel& scene, const WorldState& world, int agent,
                        const std::vector<Eigen::Vector2d>& goals) = 0;
};

/// The walk planner of a replay without planners/ (the event-script fuzzer, a controller that
/// feeds snapshots): straight lines to the first goal, through anything in the way.
class StraightWalks : public WalkPlanner {
 public:
  WalkPlan plan(const SceneModel& scene, const WorldState& world, int agent,
                const std::vector<Eigen::Vector2d>& goals) override;
};

}  // namespace selfsim
