// Following a planned trajectory one frame at a time, and small helpers the built-in actions share
// (the readers take the const query side of a state).
#pragma once

#include <Eigen/Core>
#include <string>

#include "engine/action/action.hpp"
#include "planners/motion.hpp"
#include "planners/trajectory.hpp"

namespace selfsim::actions {

/// Plays a trajectory on the acting agent's body: each advance() moves one frame of the clock
/// along it and writes the sampled base and joints into the believed world. A plain value.
class TrajectoryFollower {
 public:
  /// Starts at the trajectory's beginning (time 0; nothing is written until advance()).
  void start(Trajectory trajectory);
  /// Moves context.dt further and writes the state there; true once the end is reached.
  bool advance(ActionContext& context);
  /// Forgets the trajectory (after a halt).
  void clear();
  const Trajectory& trajectory() const { return trajectory_; }
  /// Seconds played so far.
  double elapsed() const { return elapsed_; }

 private:
  Trajectory trajectory_;
  double elapsed_ = 0;
};

/// Applicability of a motion action: the acting agent must be a robot of the scene.
Applicability robot_applicability(const ActionQuery& query);

/// "no motion found (goal_invalid): goal: link 'x' touches static body 'table'", for failures.
std::string motion_failure(const std::string& what, const MotionResult& result);

/// The world position of hand `hand`'s grasp frame.
Vec3 grasp_point(const ActionQuery& query, int hand);

/// The world position of the first joint (the shoulder) of `hand`'s arm.
Vec3 shoulder_point(const ActionQuery& query, int hand);

/// A robot's hand name ("left"), for messages and parameters.
std::string hand_name(const ActionQuery& query, int hand);

/// The hands of the acting agent that hold nothing, in hand order.
std::vector<int> free_hands(const ActionQuery& query);

}  // namespace selfsim::actions
