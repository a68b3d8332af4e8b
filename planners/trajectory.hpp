// A timed motion of one agent: waypoints with times, sampled by linear interpolation.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/model/geometry.hpp"

namespace selfsim {

/// One waypoint of a trajectory: when, where the base is and the whole joint vector.
struct TrajectoryPoint {
  double time = 0;  ///< seconds from the start of the motion
  Pose2 base;
  Eigen::VectorXd joints;  ///< the agent's whole joint vector (RobotModel order)
};

/// A time-parameterised motion: piecewise linear between waypoints, each segment at the speed of
/// its slowest coordinate's limit. A value type, cheap to copy.
class Trajectory {
 public:
  Trajectory() = default;
  /// Takes timed waypoints; times must start at 0 and not decrease (asserted).
  explicit Trajectory(std::vector<TrajectoryPoint> points);

  /// Total time of the motion in seconds (0 for an empty or one-point trajectory).
  double duration() const { return points_.empty() ? 0.0 : points_.back().time; }
  /// The waypoints, first at time 0, last at duration().
  const std::vector<TrajectoryPoint>& waypoints() const { return points_; }
  bool empty() const { return points_.empty(); }
  /// The state at time t (clamped to [0, duration()]); yaw takes the shorter way round.
  TrajectoryPoint sample(double t) const;

  bool operator==(const Trajectory& other) const;
  bool operator!=(const Trajectory& other) const { return !(*this == other); }

 private:
  std::vector<TrajectoryPoint> points_;
};

/// Speed limits for timing a path: per joint (RobotModel q order) and the base's.
struct SpeedLimits {
  Eigen::VectorXd joint_max_velocity;  ///< rad/s or m/s, one per q index
  double base_linear = 0.5;            ///< m/s
  double base_angular = 1.0;           ///< rad/s
};

/// Times an untimed path (base poses and joint vectors): each segment takes as long as its
/// slowest coordinate needs at its limit, so no limit is exceeded anywhere.
Trajectory time_parameterise(const std::vector<Pose2>& bases,
                             const std::vector<Eigen::VectorXd>& joints, const SpeedLimits& limits);

}  // namespace selfsim
