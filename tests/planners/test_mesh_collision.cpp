// Collision and motion with a robot whose links are meshes (tests/data/robots/mesh_manipulator):
// FCL's BVH models against static bodies, the padding kept as a distance, planned arm motions.
#include <catch2/catch.hpp>

#include "engine/model/mesh.hpp"
#include "fixtures.hpp"
#include "planners/motion.hpp"

using namespace selfsim;

namespace {

const std::string kMeshRobot =
    std::string(SELFSIM_SOURCE_DIR) + "/tests/data/robots/mesh_manipulator/urdf/";

struct MeshRoom {
  std::shared_ptr<SceneModel> model;
  WorldState world;
  int torso = -1;
};

// The mesh manipulator at the origin facing +x, and a shelf at chest height whose near face is
// `gap` m in front of the torso mesh's front face (x = 0.125).
MeshRoom mesh_room(double gap) {
  MeshRoom r;
  r.model = std::make_shared<SceneModel>();
  RobotLoadOptions options;
  options.packages.directories = {std::string(SELFSIM_SOURCE_DIR) + "/tests/data/robots"};
  AgentModel robot;
  robot.name = "robot";
  robot.kind = AgentModel::Kind::kRobot;
  robot.robot =
      RobotModel::load(kMeshRobot + "robot.urdf", kMeshRobot + "robot.sidecar.json", options);
  r.torso = robot.robot->find_link("torso_link");
  r.model->agents.push_back(robot);
  StaticBody shelf;
  shelf.name = "shelf";
  shelf.shape = Shape::box(0.2, 0.3, 0.1);
  shelf.pose = Pose::Identity();
  shelf.pose.translation() = Vec3(0.125 + gap + 0.1, 0, 0.7);
  r.model->bodies.push_back(shelf);
  AgentState me;
  me.joints = robot.robot->home();
  me.held.assign(robot.robot->hands().size(), -1);
  r.world.agents.push_back(me);
  return r;
}

}  // namespace

TEST_CASE("a shelf inside the torso mesh touches it; moved clear of it, it does not", "[mesh]") {
  const MeshRoom inside = mesh_room(-0.05);
  REQUIRE(inside.model->agents[0].robot->links()[inside.torso].shapes[0].shape.kind ==
          ShapeKind::kMesh);
  const CollisionWorld touching(inside.model, inside.world, 0);
  const auto contact =
      touching.first_contact(inside.world.agents[0].base, inside.world.agents[0].joints);
  REQUIRE(contact.has_value());
  CHECK(contact->robot_part == ShapeOwner{ShapeOwner::Kind::kAgent, 0, inside.torso});
  const MeshRoom clear = mesh_room(0.05);
  const CollisionWorld free(clear.model, clear.world, 0);
  CHECK_FALSE(free.first_contact(clear.world.agents[0].base, clear.world.agents[0].joints));
}

TEST_CASE("a mesh is kept from the world by the padding although FCL cannot grow it", "[mesh]") {
  const MeshRoom r = mesh_room(0.01);
  CollisionOptions unpadded;
  CollisionOptions padded;
  padded.padding = 0.02;
  const Pose2 base = r.world.agents[0].base;
  const Eigen::VectorXd& q = r.world.agents[0].joints;
  CHECK(CollisionWorld(r.model, r.world, 0, unpadded).is_valid(base, q));
  const auto contact = CollisionWorld(r.model, r.world, 0, padded).first_contact(base, q);
  REQUIRE(contact.has_value());
  CHECK(contact->robot_part.part == r.torso);
  // The base's fast path and the distance say the same.
  CollisionWorld base_world(r.model, r.world, 0, padded);
  base_world.fix_joints(q);
  CHECK_FALSE(base_world.is_valid_base(base));
  CHECK(CollisionWorld(r.model, r.world, 0, unpadded).min_distance(base, q) ==
        Approx(0.01).margin(1e-6));
}

TEST_CASE("the mesh robot's arm moves between its SRDF postures without collision", "[mesh]") {
  const MeshRoom r = mesh_room(0.6);
  const RobotModel& robot = *r.model->agents[0].robot;
  MotionPlanner planner(r.model, 4);
  for (int hand = 0; hand < int(robot.hands().size()); ++hand) {
    const int behind = robot.find_posture(hand, "behind");
    REQUIRE(behind >= 0);
    const MotionResult m = planner.plan_arm(r.world, 0, hand, robot.postures()[behind].arm_values);
    INFO(robot.hands()[hand].name << ": " << m.reason);
    REQUIRE(m.solved());
    CHECK(test::dense_collision(*r.model, r.world, 0, m.trajectory) == "");
  }
}
