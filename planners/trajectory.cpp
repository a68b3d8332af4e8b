// Trajectories: timing a path from speed limits and sampling it at any time.
#include "planners/trajectory.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace selfsim {

Trajectory::Trajectory(std::vector<TrajectoryPoint> points) : points_(std::move(points)) {
  assert(points_.empty() || points_.front().time == 0);
  for (std::size_t i = 1; i < points_.size(); ++i) assert(points_[i].time >= points_[i - 1].time);
}

TrajectoryPoint Trajectory::sample(double t) const {
  assert(!points_.empty());
  if (t <= 0 || points_.size() == 1) {
    TrajectoryPoint first = points_.front();
    first.time = std::max(0.0, std::min(t, duration()));
    return first;
  }
  if (t >= duration()) return points_.back();
  // First waypoint later than t; the segment is [it - 1, it].
  const auto it =
      std::upper_bound(points_.begin(), points_.end(), t,
                       [](double time, const TrajectoryPoint& p) { return time < p.time; });
  const TrajectoryPoint& a = *(it - 1);
  const TrajectoryPoint& b = *it;
  const double span = b.time - a.time;
  const double s = span > 0 ? (t - a.time) / span : 1.0;
  TrajectoryPoint out;
  out.time = t;
  out.base.x = a.base.x + s * (b.base.x - a.base.x);
  out.base.y = a.base.y + s * (b.base.y - a.base.y);
  out.base.yaw = wrap_angle(a.base.yaw + s * wrap_angle(b.base.yaw - a.base.yaw));
  out.joints = a.joints + s * (b.joints - a.joints);
  return out;
}

bool Trajectory::operator==(const Trajectory& other) const {
  if (points_.size() != other.points_.size()) return false;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const TrajectoryPoint& a = points_[i];
    const TrajectoryPoint& b = other.points_[i];
    if (a.time != b.time || !(a.base == b.base) || a.joints.size() != b.joints.size() ||
        a.joints != b.joints)
      return false;
  }
  return true;
}

Trajectory time_parameterise(const std::vector<Pose2>& bases,
                             const std::vector<Eigen::VectorXd>& joints,
                             const SpeedLimits& limits) {
  assert(bases.size() == joints.size());
  std::vector<TrajectoryPoint> points;
  points.reserve(bases.size());
  double time = 0;
  for (std::size_t i = 0; i < bases.size(); ++i) {
    if (i > 0) {
      const Pose2& a = bases[i - 1];
      const Pose2& b = bases[i];
      double needed = std::hypot(b.x - a.x, b.y - a.y) / limits.base_linear;
      needed = std::max(needed, std::abs(wrap_angle(b.yaw - a.yaw)) / limits.base_angular);
      const Eigen::VectorXd delta = (joints[i] - joints[i - 1]).cwiseAbs();
      for (Eigen::Index q = 0; q < delta.size(); ++q)
        needed = std::max(needed, delta[q] / limits.joint_max_velocity[q]);
      time += needed;
    }
    points.push_back(TrajectoryPoint{time, bases[i], joints[i]});
  }
  return Trajectory(std::move(points));
}

}  // namespace selfsim
