// Sight lines through meshes: the mesh's hierarchy gives the answers of testing every triangle,
// and a robot's mesh link between a human's eye and a point hides it, until the robot moves.
#include <catch2/catch.hpp>
#include <random>

#include "engine/model/bodies.hpp"
#include "engine/model/mesh.hpp"
#include "engine/sight/mesh_sight.hpp"
#include "engine/sight/sight.hpp"

using namespace selfsim;

TEST_CASE("a mesh's hierarchy answers as testing every triangle does", "[mesh]") {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  for (int t = 0; t < 400; ++t) {
    const Vec3 centre(unit(random), unit(random), unit(random));
    for (int k = 0; k < 3; ++k) {
      vertices.push_back(centre + 0.15 * Vec3(unit(random), unit(random), unit(random)));
    }
    triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  const auto mesh = TriangleMesh::build(vertices, triangles);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 from = 2 * Vec3(unit(random), unit(random), unit(random));
    const Vec3 to = Vec3(unit(random), unit(random), unit(random));
    const bool fast = segment_crosses_mesh(*mesh, from, to - from);
    CHECK(fast == segment_crosses_mesh_brute_force(*mesh, from, to - from));
    hits += fast;
  }
  // Both kinds of answer are asked.
  CHECK(hits > 300);
  CHECK(hits < 2700);
}

TEST_CASE("a segment ending on a mesh's surface is not blocked by it", "[mesh]") {
  const std::vector<Vec3> vertices = {Vec3(0, -1, -1), Vec3(0, 1, -1), Vec3(0, 0, 1)};
  const auto mesh = TriangleMesh::build(vertices, {{0, 1, 2}});
  // The triangle is centred on its box: x = 0 stays, z shifts by 0.
  CHECK(segment_crosses_mesh(*mesh, Vec3(-1, 0, 0), Vec3(2, 0, 0)));
  CHECK_FALSE(segment_crosses_mesh(*mesh, Vec3(-1, 0, 0), Vec3(1, 0, 0)));
  CHECK_FALSE(segment_crosses_mesh(*mesh, Vec3(-1, 0, 0), Vec3(0.9, 0, 0)));
}

TEST_CASE("a robot's mesh torso between a human's eye and a point hides it; moved, it does not",
          "[mesh]") {
  SceneLoadOptions options;
  options.packages.directories = {std::string(SELFSIM_SOURCE_DIR) + "/tests/data/robots"};
  options.packages.use_environment = false;
  const Scene scene = load_scene(
      std::string(SELFSIM_SOURCE_DIR) + "/tests/data/scenes/game_mesh_robot.json", options);
  const SceneModel& model = *scene.model;
  const int robot = model.find_agent("robot");
  const int human = model.find_agent("human");
  const int torso = model.agents[robot].robot->find_link("torso_link");
  REQUIRE(model.agents[robot].robot->links()[torso].shapes[0].shape.kind == ShapeKind::kMesh);
  WorldState world = scene.initial;
  const Vec3 eye = eye_pose(model, world, human).translation();
  // The robot stands 1 m from the eye along the level line to a point 2 m away, at chest height.
  Vec3 across = Vec3(1, 0.3, 0).normalized();
  const Vec3 point = eye + 2 * across;
  world.agents[robot].base = Pose2{eye.x() + across.x(), eye.y() + across.y(), 0};
  world.agents[robot].base.yaw = std::atan2(across.y(), across.x());
  // Only the robot's shapes count here: the table and the occluders are left out.
  const auto robot_only = [&](const WorldState& state) {
    std::vector<PlacedShape> shapes;
    append_agent_shapes(model, state, robot, shapes);
    return SightIndex(shapes);
  };
  const Vec3 chest(point.x(), point.y(), 0.9);
  const Vec3 eye_at_chest(eye.x(), eye.y(), 0.9);
  const SightIndex blocked = robot_only(world);
  SightIgnore none;
  CHECK_FALSE(blocked.line_clear(eye_at_chest, chest, none));
  // Only the torso is in the way: with it ignored the line is clear.
  SightIgnore torso_ignored;
  torso_ignored.add(ShapeOwner{ShapeOwner::Kind::kAgent, robot, torso}, false);
  CHECK(blocked.line_clear(eye_at_chest, chest, torso_ignored));
  world.agents[robot].base.x += 2 * across.y();
  world.agents[robot].base.y -= 2 * across.x();
  CHECK(robot_only(world).line_clear(eye_at_chest, chest, none));
}
