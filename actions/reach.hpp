// Arm configurations that bring a hand's grasp frame to a point: damped least-squares inverse
// kinematics on the arm's joints (position only), checked for collision by the FCL world.
#pragma once

#include <string>
#include <vector>

#include "engine/action/action.hpp"
#include "engine/model/geometry.hpp"

namespace selfsim::actions {

/// What a reach query may touch and how close it must get.
struct ReachOptions {
  double tolerance = 0.01;  ///< m: how far the grasp frame may end from the target
  /// m: robot shapes grown by this for the collision check, against the world and against the
  /// robot's own links, as the motion planner checks an arm's goal (MotionSettings::padding for
  /// both), so that no configuration it accepts is then refused as the motion's goal
  double padding = 0.005;
  std::vector<ShapeOwner> ignored;  ///< left out of the collision check (the object to grab)
};

/// Arm values (one per RobotHand::arm_q_indices of `hand`) that bring the acting robot's grasp
/// frame of `hand` to `target` without collision, searched from the current arm values, then
/// from each named posture of that hand. The error says how close it came, or what collides.
Expected<std::vector<double>> solve_reach(const ActionQuery& query, int hand, const Vec3& target,
                                          const ReachOptions& options = {});

/// How far `target` lies beyond what the grasp frame of `hand` can reach from the arm's first
/// joint, whatever the arm's values (positive: out of reach; zero or less: maybe reachable). 0
/// when no such bound holds for the arm (a prismatic or mimicking joint on it, an arm joint off
/// the chain): then only the inverse kinematics can tell.
double beyond_reach(const ActionQuery& query, int hand, const Vec3& target);

/// Arm values that make `hand` point at `target`: the arm stretched along the line from its
/// shoulder to the target, as far as it reaches (same search and checks as solve_reach).
Expected<std::vector<double>> solve_point(const ActionQuery& query, int hand, const Vec3& target,
                                          const ReachOptions& options = {});

/// Joint values of the acting robot that turn its eyes to look at `target` (the revolute joints
/// between the robot's root and its eye link), or the error why not.
Expected<Eigen::VectorXd> solve_gaze(const ActionQuery& query, const Vec3& target);

}  // namespace selfsim::actions
