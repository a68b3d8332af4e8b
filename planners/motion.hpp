// Motion planning with OMPL (behind a pimpl): the base in SE(2) and each arm in its joint space,
// validity by the FCL collision world, ended by a budget of work, deterministic per seed, with a
// cache of solved motions.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/model/geometry.hpp"
#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"
#include "planners/collision.hpp"
#include "planners/trajectory.hpp"

namespace selfsim {

/// How a planning query ended. Only kSolved carries a trajectory.
enum class MotionStatus {
  kSolved,              ///< an exact, collision-free, simplified and timed motion
  kInvalidRequest,      ///< not a robot, no such hand, wrong number of arm values, ...
  kStartInvalid,        ///< the current state is in collision or outside the limits
  kGoalInvalid,         ///< the goal is in collision or outside the limits or the scene
  kNoPathWithinBudget,  ///< no exact path within the work budget (never approximated): the same
                        ///< on any machine, busy or not
  kSafetyTimeLimit,     ///< the wall-time safety limit ended the search before the budget did:
                        ///< this outcome depends on the machine's load, so it is told apart
};

/// "solved", "invalid_request", "start_invalid", "goal_invalid", "no_path_within_budget",
/// "safety_time_limit".
const char* motion_status_name(MotionStatus status);

/// How much one query may do. The budget counts work, so the outcome of a query depends only on
/// its inputs and seed; the wall time only guards against a runaway query (docs/motion.md).
struct MotionBudget {
  /// Validity checks (states checked for collision) the search may make; it stops at the first
  /// iteration that begins with this many made.
  long long max_validity_checks = 200000;
  /// A safety limit on the search's wall time (s), meant never to be reached before the budget.
  double safety_time_s = 10.0;
  /// Validity checks the simplification of solved base paths may make (vertex reduction and
  /// shortcuts, over all the searches); once spent, the path keeps its last fully checked form
  /// and the motion is still solved. Arm paths get vertex reduction only, bounded by its steps.
  long long max_simplify_checks = 60000;
};

/// The work one query did, in the units its budget counts (zero for cache hits and for queries
/// that needed no search).
struct MotionWork {
  long long search_checks = 0;    ///< validity checks of the search (what the budget bounds)
  long long iterations = 0;       ///< the search's rounds (evaluations of its stop condition)
  long long simplify_checks = 0;  ///< validity checks of the path simplification after it
  /// Of those checks (both kinds), the base states a clearance proof found free without a test
  /// (MotionSettings::base_clearance_proofs): the same answers, less work.
  long long proven_checks = 0;
};

/// The outcome of one query.
struct MotionResult {
  MotionStatus status = MotionStatus::kInvalidRequest;
  std::string reason;     ///< why it failed, naming the touching parts; empty when solved
  Trajectory trajectory;  ///< empty unless solved
  bool from_cache = false;
  MotionWork work;  ///< what the search did, also when it failed
  bool solved() const { return status == MotionStatus::kSolved; }
};

/// Per-query options (FCL style: a request struct rather than many arguments).
struct MotionRequest {
  MotionBudget budget;              ///< on exhaustion the query fails, never approximates
  std::vector<ShapeOwner> ignored;  ///< left out of the collision world (see CollisionOptions)
  bool check_held_objects = true;   ///< attach held objects to their hands and check them
  /// This query's seed instead of the planner's (an action's bound `seed`, docs/motion.md):
  /// the same inputs and seed give the same trajectory whichever planner is asked.
  std::optional<std::uint64_t> seed;
};

/// Settings of a planner, fixed at construction.
struct MotionSettings {
  double base_linear_speed = 0.5;   ///< m/s, the base's speed limit (URDFs carry none for it)
  double base_angular_speed = 1.0;  ///< rad/s, the base's turning limit
  /// Arm motions: the most any robot point moves between two validity checks (m), and how much
  /// the robot's shapes are grown while planning (m, at least half the step: see docs/motion.md).
  double check_step = 0.01;
  double padding = 0.005;
  /// Base motions: the same against the world (the robot's own links do not move relative to
  /// each other then, and keep `padding` between them).
  double base_check_step = 0.04;
  double base_padding = 0.02;
  /// RRTConnect's longest extension, as a fraction of the state space's extent: arm motions,
  /// and base motions (short extensions go round the near end of a table more often).
  double range_fraction = 0.4;
  double base_range_fraction = 0.1;
  /// Rounds of OMPL's random shortcutting after vertex reduction, base and arm motions (within
  /// MotionBudget::max_simplify_checks; 0: vertex reduction only).
  int base_shortcut_rounds = 4;
  int arm_shortcut_rounds = 2;
  /// Base motions: independent searches (within the one budget), the shortest simplified path
  /// kept, since no shortcut moves a path to the other side of an obstacle.
  int base_searches = 3;
  /// Base motions: a state's clearance (a cheap lower bound on its distance to the world) proves
  /// the nearby states of its edge free, which are then counted as checked without a test. The
  /// answers, the counts and so the paths are the same either way (docs/motion.md).
  bool base_clearance_proofs = true;
  bool use_cache = true;
  double cache_quantum_m = 1e-3;      ///< start and goal positions are snapped to this grid
  double cache_quantum_rad = 1e-3;    ///< ... and angles and joint values to this one
  std::size_t cache_capacity = 4096;  ///< the cache is emptied when it grows beyond this
};

/// Counters of the motion cache.
struct MotionCacheStats {
  long long hits = 0;
  long long misses = 0;
  std::size_t entries = 0;
};

/// Plans motions of robots in one scene. The same seed and inputs give the same trajectory, byte
/// for byte, whatever was planned before and however busy the machine is (each query seeds
/// OMPL's samplers, planner and simplifier from the seed and the query, and ends by its budget).
/// Start and goal are snapped to the cache grid before planning, and the trajectory then runs from
/// the exact start to the exact goal. A mutable service (its cache changes): actions reach it
/// through ActionServices, never hold it. Not thread-safe: use one planner per thread.
class MotionPlanner {
 public:
  MotionPlanner(std::shared_ptr<const SceneModel> scene, std::uint64_t seed,
                MotionSettings settings = {});
  ~MotionPlanner();
  MotionPlanner(MotionPlanner&&) noexcept;
  MotionPlanner& operator=(MotionPlanner&&) noexcept;

  /// Moves `agent`'s base to `goal` in SE(2) within the scene's extent, its arms held as they are.
  MotionResult plan_base(const WorldState& world, int agent, const Pose2& goal,
                         const MotionRequest& request = {});
  /// Moves `hand`'s arm joints to `goal_arm_values` (one per RobotHand::arm_q_indices), the
  /// base and the other joints held as they are.
  MotionResult plan_arm(const WorldState& world, int agent, int hand,
                        const std::vector<double>& goal_arm_values,
                        const MotionRequest& request = {});

  const MotionSettings& settings() const;
  /// The speed limits used for timing `agent`'s motions (URDF velocities and the base's; no joint
  /// limits for an agent that is not a robot).
  SpeedLimits speed_limits(int agent) const;
  MotionCacheStats cache_stats() const;
  void clear_cache();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace selfsim
