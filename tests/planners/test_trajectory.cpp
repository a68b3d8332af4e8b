// Trajectories: timing from speed limits and sampling.
#include <catch2/catch.hpp>
#include <cmath>

#include "planners/trajectory.hpp"

using namespace selfsim;

namespace {

Eigen::VectorXd joints(double a, double b) {
  Eigen::VectorXd q(2);
  q << a, b;
  return q;
}

SpeedLimits limits() {
  SpeedLimits l;
  l.joint_max_velocity = joints(1.0, 2.0);
  l.base_linear = 0.5;
  l.base_angular = 1.0;
  return l;
}

}  // namespace

TEST_CASE("each segment takes as long as its slowest coordinate needs", "[trajectory]") {
  const Trajectory t =
      time_parameterise({Pose2{0, 0, 0}, Pose2{1, 0, 0}, Pose2{1, 0, 0}, Pose2{1, 0, 0.5}},
                        {joints(0, 0), joints(0, 0), joints(0.5, 3.0), joints(0.5, 3.0)}, limits());
  REQUIRE(t.waypoints().size() == 4);
  CHECK(t.waypoints()[1].time == Approx(2.0));  // 1 m at 0.5 m/s
  CHECK(t.waypoints()[2].time == Approx(3.5));  // elbow 3 rad at 2 rad/s beats 0.5 rad at 1
  CHECK(t.duration() == Approx(4.0));           // 0.5 rad of heading at 1 rad/s
}

TEST_CASE("sampling interpolates between waypoints and clamps outside", "[trajectory]") {
  const Trajectory t =
      time_parameterise({Pose2{0, 0, 0}, Pose2{1, 2, 0}}, {joints(0, 0), joints(1, -1)}, limits());
  const double d = t.duration();
  CHECK(d == Approx(std::sqrt(5.0) / 0.5));
  const TrajectoryPoint mid = t.sample(d / 2);
  CHECK(mid.base.x == Approx(0.5));
  CHECK(mid.base.y == Approx(1.0));
  CHECK(mid.joints[0] == Approx(0.5));
  CHECK(t.sample(-1).base.x == 0);
  CHECK(t.sample(d + 1).base.y == 2);
}

TEST_CASE("heading is interpolated the short way round", "[trajectory]") {
  const Trajectory t = time_parameterise({Pose2{0, 0, 3.0}, Pose2{0, 0, -3.0}},
                                         {joints(0, 0), joints(0, 0)}, limits());
  CHECK(t.duration() == Approx(2 * M_PI - 6.0));
  CHECK(std::abs(t.sample(t.duration() / 2).base.yaw) == Approx(M_PI));
}
