// Base paths are shortened (OMPL's random shortcuts, the shortest of several searches): around the
// game's table within 1.3 times the shortest collision-free path, computed independently; the
// same seed still gives the same bytes; the shortcutting keeps to its budget of checks.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/model/scene.hpp"
#include "fixtures.hpp"
#include "planners/motion.hpp"
#include "shortest_path.hpp"

using namespace selfsim;

namespace {

const Scene& game() { return test::game_scene(); }

double base_length(const Trajectory& trajectory) {
  double length = 0;
  const auto& points = trajectory.waypoints();
  for (std::size_t i = 1; i < points.size(); ++i)
    length += std::hypot(points[i].base.x - points[i - 1].base.x,
                         points[i].base.y - points[i - 1].base.y);
  return length;
}

// The game's floor seen from above: the table (the occluders stand on it) and the human's torso.
test::FloorObstacles game_floor() {
  const SceneModel& model = *game().model;
  const StaticBody& table = model.bodies[0];
  REQUIRE(table.name == "table");
  const int human = model.find_agent("human");
  REQUIRE(human >= 0);
  const Pose2& at = game().initial.agents[human].base;
  test::FloorObstacles floor;
  floor.rectangles.push_back({table.pose.translation().x(), table.pose.translation().y(),
                              table.shape.size.x() / 2, table.shape.size.y() / 2});
  floor.disks.push_back({at.x, at.y, model.agents[human].body.torso_radius});
  return floor;
}

// The robot's base cylinder (robots/mobile_manipulator) and the planner's padding: the robot
// contains this disk at every heading, so a path of the disk bounds the robot's from below.
double base_disk_radius() { return 0.28 + MotionSettings{}.base_padding; }

}  // namespace

TEST_CASE("the shortest disk path around a square and a disk matches the geometry", "[oracle]") {
  test::FloorObstacles square;
  square.rectangles.push_back({0, 0, 1, 1});
  // Round the square's corners: two diagonals and its top side.
  CHECK(test::shortest_disk_path(square, 0, {-2, 0}, {2, 0}) ==
        Approx(2 + 2 * std::sqrt(2.0)).margin(2e-3));
  test::FloorObstacles disk;
  disk.disks.push_back({0, 0, 1});
  // Two tangents and the arc between them.
  const double around = 2 * std::sqrt(3.0) + M_PI / 3;
  CHECK(test::shortest_disk_path(disk, 0, {-2, 0}, {2, 0}) == Approx(around).margin(2e-3));
  // Grown by a radius of 0.5, the disk alone: the same as a disk of 1.5.
  test::FloorObstacles small_disk;
  small_disk.disks.push_back({0, 0, 0.5});
  test::FloorObstacles large_disk;
  large_disk.disks.push_back({0, 0, 1.5});
  CHECK(test::shortest_disk_path(small_disk, 1, {-2, 0}, {2, 0}) ==
        Approx(test::shortest_disk_path(large_disk, 0, {-2, 0}, {2, 0})).margin(1e-6));
  // A clear line is straight; obstacles that touch once grown leave no way between them.
  CHECK(test::shortest_disk_path(square, 0, {-2, 2}, {2, 2}) == Approx(4));
  test::FloorObstacles touching;
  touching.rectangles.push_back({0, 1, 0.5, 0.5});
  touching.rectangles.push_back({0, -1, 0.5, 0.5});
  CHECK(test::shortest_disk_path(touching, 0.5, {-2, 0}, {2, 0}) > 4.5);
}

TEST_CASE("base paths around the game's table are within 1.3 times the shortest",
          "[motion][shortcuts]") {
  const Scene& scene = game();
  const int robot = scene.model->find_agent("robot");
  const Pose2 start = scene.initial.agents[robot].base;
  const test::FloorObstacles floor = game_floor();
  for (const Pose2& goal : {Pose2{-0.95, -0.9, M_PI / 2}, Pose2{1.0, -1.0, M_PI / 2}}) {
    const double shortest =
        test::shortest_disk_path(floor, base_disk_radius(), {start.x, start.y}, {goal.x, goal.y});
    // The table is in the way: the bound is well above the straight line.
    REQUIRE(shortest > 1.4 * std::hypot(goal.x - start.x, goal.y - start.y));
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      MotionPlanner planner(scene.model, seed);
      const MotionResult r = planner.plan_base(scene.initial, robot, goal);
      INFO("goal (" << goal.x << ", " << goal.y << ") seed " << seed << ": " << r.reason);
      REQUIRE(r.solved());
      const double length = base_length(r.trajectory);
      INFO("length " << length << " shortest " << shortest);
      CHECK(length >= shortest - 1e-3);
      CHECK(length <= 1.3 * shortest);
      CHECK(r.work.simplify_checks > 0);
      CHECK(r.work.simplify_checks <= MotionBudget{}.max_simplify_checks);
    }
  }
}

TEST_CASE("a shortened base path is free of collision, checked densely", "[motion][shortcuts]") {
  const Scene& scene = game();
  const int robot = scene.model->find_agent("robot");
  MotionPlanner planner(scene.model, 3);
  const MotionResult r = planner.plan_base(scene.initial, robot, Pose2{1.0, -1.0, M_PI / 2});
  REQUIRE(r.solved());
  CHECK(test::dense_collision(*scene.model, scene.initial, robot, r.trajectory) == "");
}

TEST_CASE("two shortened base plans with the same seed are identical", "[motion][shortcuts]") {
  const Scene& scene = game();
  const int robot = scene.model->find_agent("robot");
  const Pose2 goal{-0.95, -0.9, M_PI / 2};
  MotionPlanner first(scene.model, 11), second(scene.model, 11), other(scene.model, 12);
  // The second planner plans something else first: the answer must not depend on it.
  REQUIRE(second.plan_base(scene.initial, robot, Pose2{1.3, 0.9, -M_PI / 2}).solved());
  const MotionResult a = first.plan_base(scene.initial, robot, goal);
  const MotionResult b = second.plan_base(scene.initial, robot, goal);
  const MotionResult c = other.plan_base(scene.initial, robot, goal);
  REQUIRE(a.solved());
  REQUIRE(b.solved());
  REQUIRE(c.solved());
  CHECK(a.trajectory == b.trajectory);
  CHECK(a.work.search_checks == b.work.search_checks);
  CHECK(a.work.simplify_checks == b.work.simplify_checks);
  CHECK(a.trajectory != c.trajectory);
}

TEST_CASE("the shortcutting keeps to its budget of checks", "[motion][shortcuts][budget]") {
  const Scene& scene = game();
  const int robot = scene.model->find_agent("robot");
  const Pose2 goal{1.0, -1.0, M_PI / 2};
  MotionSettings no_cache;
  no_cache.use_cache = false;
  MotionPlanner planner(scene.model, 5, no_cache);
  const MotionResult full = planner.plan_base(scene.initial, robot, goal);
  REQUIRE(full.solved());
  MotionRequest tight;
  tight.budget.max_simplify_checks = 300;
  const MotionResult cut = planner.plan_base(scene.initial, robot, goal, tight);
  REQUIRE(cut.solved());  // the path keeps its last fully checked form
  CHECK(cut.work.simplify_checks <= 300);
  CHECK(cut.work.search_checks == full.work.search_checks);
  CHECK(base_length(cut.trajectory) > base_length(full.trajectory));
  CHECK(test::dense_collision(*scene.model, scene.initial, robot, cut.trajectory) == "");
  // The budget is part of the cache's key: a cached full answer is not served to it.
  MotionPlanner cached(scene.model, 5);
  REQUIRE(cached.plan_base(scene.initial, robot, goal).solved());
  const MotionResult again = cached.plan_base(scene.initial, robot, goal, tight);
  CHECK_FALSE(again.from_cache);
  CHECK(again.trajectory == cut.trajectory);
}

TEST_CASE("a budget that covers only some of the base searches is not served the cached answer",
          "[motion][shortcuts][budget]") {
  const Scene& scene = game();
  const int robot = scene.model->find_agent("robot");
  const Pose2 goal{-0.95, -0.9, M_PI / 2};
  MotionPlanner planner(scene.model, 6);
  const MotionResult all = planner.plan_base(scene.initial, robot, goal);
  REQUIRE(all.solved());
  MotionRequest part;
  part.budget.max_validity_checks = all.work.search_checks * 2 / 3;
  const MotionResult fewer = planner.plan_base(scene.initial, robot, goal, part);
  CHECK_FALSE(fewer.from_cache);
  MotionPlanner fresh(scene.model, 6);
  const MotionResult fresh_fewer = fresh.plan_base(scene.initial, robot, goal, part);
  CHECK(fresh_fewer.status == fewer.status);
  CHECK(fresh_fewer.trajectory == fewer.trajectory);
  // Some searches fit in it: the shortest of those (the budget is spent, not failed).
  CHECK(fewer.solved());
}
