// Motion planning: real OMPL paths around obstacles, checked densely and independently; failure
// reasons; determinism per seed; the cache; speed limits.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "fixtures.hpp"
#include "planners/motion.hpp"

using namespace selfsim;

namespace {

Eigen::VectorXd arm(double shoulder, double elbow) {
  Eigen::VectorXd q(2);
  q << shoulder, elbow;
  return q;
}

// The room with a divider wall from the south wall to y = 1.5 between x = 0 and x = 4.
test::TestScene divided_room() {
  test::TestScene t = test::make_room();
  t.add_body("divider", Shape::box(0.2, 4.5, 2), Vec3(2, -0.75, 1));
  return t;
}

// A pole in the sweep of the arm from pointing right (-y) to pointing forward (+x).
test::TestScene room_with_pole(double radius_from_shoulder) {
  test::TestScene t = test::make_room();
  const double c = std::cos(-M_PI / 4) * radius_from_shoulder;
  t.add_body("pole", Shape::cylinder(0.04, 1.0), Vec3(c, -0.17 - c, 1.0));
  return t;
}

// The straight line a fake planner would return, timed like a real one.
Trajectory straight_line(const WorldState& world, const Pose2& goal_base,
                         const Eigen::VectorXd& goal_joints) {
  SpeedLimits limits;
  limits.joint_max_velocity = arm(1, 2);
  return time_parameterise({world.agents[0].base, goal_base}, {world.agents[0].joints, goal_joints},
                           limits);
}

void check_speed_limits(const Trajectory& t, const SpeedLimits& limits) {
  const auto& w = t.waypoints();
  for (std::size_t i = 1; i < w.size(); ++i) {
    const double dt = w[i].time - w[i - 1].time;
    INFO("segment " << i << " lasting " << dt << " s");
    const double tolerance = 1 + 1e-9;
    CHECK(std::hypot(w[i].base.x - w[i - 1].base.x, w[i].base.y - w[i - 1].base.y) <=
          limits.base_linear * dt * tolerance + 1e-12);
    CHECK(std::abs(wrap_angle(w[i].base.yaw - w[i - 1].base.yaw)) <=
          limits.base_angular * dt * tolerance + 1e-12);
    for (Eigen::Index q = 0; q < w[i].joints.size(); ++q)
      CHECK(std::abs(w[i].joints[q] - w[i - 1].joints[q]) <=
            limits.joint_max_velocity[q] * dt * tolerance + 1e-12);
  }
}

}  // namespace

TEST_CASE("the base goes around a wall that the straight line crosses", "[motion]") {
  test::TestScene t = divided_room();
  const Pose2 goal{4, 0, 0};
  REQUIRE_FALSE(
      test::dense_collision(*t.model, t.world, 0, straight_line(t.world, goal, arm(0, 0))).empty());
  MotionPlanner planner(t.model, 1);
  const MotionResult r = planner.plan_base(t.world, 0, goal);
  REQUIRE(r.status == MotionStatus::kSolved);
  CHECK(r.reason.empty());
  CHECK(r.trajectory.waypoints().size() >= 3);
  CHECK(r.trajectory.waypoints().front().base == t.world.agents[0].base);
  CHECK(r.trajectory.waypoints().back().base == goal);
  CHECK(test::dense_collision(*t.model, t.world, 0, r.trajectory) == "");
  check_speed_limits(r.trajectory, planner.speed_limits(0));
}

TEST_CASE("the arm goes around a pole that the straight joint motion hits", "[motion]") {
  test::TestScene t = room_with_pole(0.55);
  t.world.agents[0].joints = arm(-M_PI / 2, 0);
  REQUIRE_FALSE(
      test::dense_collision(*t.model, t.world, 0, straight_line(t.world, Pose2{}, arm(0, 0)))
          .empty());
  MotionPlanner planner(t.model, 2);
  const MotionResult r = planner.plan_arm(t.world, 0, 0, {0.0, 0.0});
  REQUIRE(r.status == MotionStatus::kSolved);
  CHECK(r.trajectory.waypoints().front().joints == arm(-M_PI / 2, 0));
  CHECK(r.trajectory.waypoints().back().joints == arm(0, 0));
  CHECK(test::dense_collision(*t.model, t.world, 0, r.trajectory) == "");
  check_speed_limits(r.trajectory, planner.speed_limits(0));
}

TEST_CASE("a held object is kept clear of obstacles the bare arm would miss", "[motion]") {
  test::TestScene t = room_with_pole(0.95);
  t.world.agents[0].joints = arm(-M_PI / 2, 0);
  const Trajectory line = straight_line(t.world, Pose2{}, arm(0, 0));
  REQUIRE(test::dense_collision(*t.model, t.world, 0, line) == "");  // the bare arm passes
  const int stick = t.add_object("stick", Shape::box(0.6, 0.04, 0.04), Vec3(0, 0, 0));
  t.hold(stick);
  REQUIRE_FALSE(test::dense_collision(*t.model, t.world, 0, line).empty());  // the stick hits
  MotionPlanner planner(t.model, 3);
  const MotionResult r = planner.plan_arm(t.world, 0, 0, {0.0, 0.0});
  REQUIRE(r.status == MotionStatus::kSolved);
  CHECK(test::dense_collision(*t.model, t.world, 0, r.trajectory) == "");
}

TEST_CASE("a base goal inside an obstacle fails with the obstacle named", "[motion]") {
  test::TestScene t = divided_room();
  MotionPlanner planner(t.model, 1);
  const MotionResult r = planner.plan_base(t.world, 0, Pose2{2, -1, 0});
  CHECK(r.status == MotionStatus::kGoalInvalid);
  CHECK(r.reason.find("divider") != std::string::npos);
  CHECK(r.trajectory.empty());
}

TEST_CASE("a base goal outside the scene fails as invalid", "[motion]") {
  test::TestScene t = divided_room();
  MotionPlanner planner(t.model, 1);
  const MotionResult r = planner.plan_base(t.world, 0, Pose2{40, 0, 0});
  CHECK(r.status == MotionStatus::kGoalInvalid);
  CHECK(r.reason.find("outside the scene") != std::string::npos);
}

TEST_CASE("a start in collision fails as start invalid", "[motion]") {
  test::TestScene t = divided_room();
  t.world.agents[0].base = Pose2{2, -1, 0};
  MotionPlanner planner(t.model, 1);
  const MotionResult r = planner.plan_base(t.world, 0, Pose2{4, 0, 0});
  CHECK(r.status == MotionStatus::kStartInvalid);
  CHECK(r.reason.find("divider") != std::string::npos);
}

TEST_CASE("arm goals in self-collision or beyond the limits fail with the reason", "[motion]") {
  test::TestScene t = test::make_room();
  MotionPlanner planner(t.model, 1);
  const MotionResult folded = planner.plan_arm(t.world, 0, 0, {0.8, 2.6});
  CHECK(folded.status == MotionStatus::kGoalInvalid);
  CHECK(folded.reason.find("link `torso`") != std::string::npos);
  const MotionResult beyond = planner.plan_arm(t.world, 0, 0, {3.0, 0.0});
  CHECK(beyond.status == MotionStatus::kGoalInvalid);
  CHECK(beyond.reason.find("joint `shoulder`") != std::string::npos);
  CHECK(beyond.reason.find("outside its limits") != std::string::npos);
}

TEST_CASE("requests that name no robot arm are invalid", "[motion]") {
  test::TestScene t = test::make_room();
  MotionPlanner planner(t.model, 1);
  CHECK(planner.plan_base(t.world, 1, Pose2{1, 1, 0}).status == MotionStatus::kInvalidRequest);
  CHECK(planner.plan_arm(t.world, 0, 1, {0.0, 0.0}).status == MotionStatus::kInvalidRequest);
  CHECK(planner.plan_arm(t.world, 0, 0, {0.0}).status == MotionStatus::kInvalidRequest);
  CHECK(std::string(motion_status_name(MotionStatus::kNoPathWithinBudget)) ==
        "no_path_within_budget");
  CHECK(std::string(motion_status_name(MotionStatus::kSafetyTimeLimit)) == "safety_time_limit");
}

TEST_CASE("the same seed gives the same trajectory byte for byte, whatever ran before",
          "[motion][determinism]") {
  test::TestScene t = divided_room();
  MotionSettings no_cache;
  no_cache.use_cache = false;
  MotionPlanner first(t.model, 11, no_cache);
  const MotionResult a = first.plan_base(t.world, 0, Pose2{4, 0, 1.0});
  REQUIRE(a.solved());
  MotionPlanner second(t.model, 11, no_cache);
  REQUIRE(second.plan_arm(t.world, 0, 0, {-1.0, 0.5}).solved());
  REQUIRE(second.plan_base(t.world, 0, Pose2{4, -2, 0}).solved());
  const MotionResult b = second.plan_base(t.world, 0, Pose2{4, 0, 1.0});
  REQUIRE(b.solved());
  CHECK(a.trajectory == b.trajectory);
  CHECK(test::same_bytes(a.trajectory, b.trajectory));
  CHECK(test::same_bytes(a.trajectory, first.plan_base(t.world, 0, Pose2{4, 0, 1.0}).trajectory));
}

TEST_CASE("different seeds explore differently", "[motion][determinism]") {
  test::TestScene t = divided_room();
  MotionSettings no_cache;
  no_cache.use_cache = false;
  const Trajectory reference =
      MotionPlanner(t.model, 1, no_cache).plan_base(t.world, 0, Pose2{4, 0, 0}).trajectory;
  int different = 0;
  for (std::uint64_t seed = 2; seed <= 5; ++seed) {
    const MotionResult r =
        MotionPlanner(t.model, seed, no_cache).plan_base(t.world, 0, Pose2{4, 0, 0});
    REQUIRE(r.solved());
    different += r.trajectory != reference;
  }
  CHECK(different > 0);
}

TEST_CASE("a repeated motion is served from the cache unchanged", "[motion][cache]") {
  test::TestScene t = divided_room();
  MotionPlanner planner(t.model, 5);
  const MotionResult first = planner.plan_base(t.world, 0, Pose2{4, 0, 0});
  REQUIRE(first.solved());
  CHECK_FALSE(first.from_cache);
  const MotionResult again = planner.plan_base(t.world, 0, Pose2{4, 0, 0});
  CHECK(again.from_cache);
  CHECK(test::same_bytes(first.trajectory, again.trajectory));
  CHECK(planner.cache_stats().hits == 1);
  CHECK(planner.cache_stats().misses == 1);
  // A start within the cache grid is a hit too, and runs from the exact start.
  WorldState nudged = t.world;
  nudged.agents[0].base.x += 1e-4;
  const MotionResult near = planner.plan_base(nudged, 0, Pose2{4, 0, 0});
  CHECK(near.from_cache);
  CHECK(near.trajectory.waypoints().front().base == nudged.agents[0].base);
  // The same query in a fresh planner gives the same bytes: the cache changes no result.
  MotionPlanner fresh(t.model, 5);
  CHECK(test::same_bytes(fresh.plan_base(nudged, 0, Pose2{4, 0, 0}).trajectory, near.trajectory));
}

TEST_CASE("a changed context misses the cache", "[motion][cache]") {
  test::TestScene t = divided_room();
  const int box = t.add_object("box", Shape::box(0.2, 0.2, 0.2), Vec3(-1, 2, 0.1));
  MotionPlanner planner(t.model, 5);
  REQUIRE(planner.plan_base(t.world, 0, Pose2{4, 0, 0}).solved());
  t.world.objects[box].pose.translation().x() = -1.2;
  const MotionResult moved = planner.plan_base(t.world, 0, Pose2{4, 0, 0});
  REQUIRE(moved.solved());
  CHECK_FALSE(moved.from_cache);
  CHECK(test::dense_collision(*t.model, t.world, 0, moved.trajectory) == "");
}

TEST_CASE("arm motions with a held object are cached and reproducible", "[motion][cache]") {
  test::TestScene t = room_with_pole(0.95);
  t.world.agents[0].joints = arm(-M_PI / 2, 0);
  t.hold(t.add_object("stick", Shape::box(0.6, 0.04, 0.04), Vec3(0, 0, 0)));
  MotionPlanner planner(t.model, 9);
  const MotionResult a = planner.plan_arm(t.world, 0, 0, {0.0, 0.0});
  const MotionResult b = planner.plan_arm(t.world, 0, 0, {0.0, 0.0});
  REQUIRE(a.solved());
  CHECK(b.from_cache);
  CHECK(test::same_bytes(a.trajectory, b.trajectory));
  MotionSettings no_cache;
  no_cache.use_cache = false;
  CHECK(test::same_bytes(
      MotionPlanner(t.model, 9, no_cache).plan_arm(t.world, 0, 0, {0.0, 0.0}).trajectory,
      a.trajectory));
}

TEST_CASE("a held object is carried clear of walls in a base motion", "[motion]") {
  test::TestScene t = divided_room();
  const int stick = t.add_object("stick", Shape::box(0.6, 0.04, 0.04), Vec3(0, 0, 0));
  t.hold(stick);
  MotionPlanner planner(t.model, 6);
  // The stick reaches 1.1 m ahead of the base: facing the east wall 1 m away, only it touches.
  const MotionResult blocked = planner.plan_base(t.world, 0, Pose2{4.9, 1.0, 0});
  CHECK(blocked.status == MotionStatus::kGoalInvalid);
  CHECK(blocked.reason == "goal: object `stick` touches static body `wall_east`");
  MotionRequest bare;
  bare.check_held_objects = false;
  CHECK(planner.plan_base(t.world, 0, Pose2{4.9, 1.0, 0}, bare).solved());
  const MotionResult carried = planner.plan_base(t.world, 0, Pose2{4.2, 0, 0});
  REQUIRE(carried.solved());
  CHECK(test::dense_collision(*t.model, t.world, 0, carried.trajectory) == "");
  CHECK(planner.speed_limits(1).joint_max_velocity.size() == 0);  // the human has no joints
}
