// Agents' bodies: eye and hand poses of robots and humans, placed shapes, held objects.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/model/bodies.hpp"

using namespace selfsim;

namespace {

const std::string kRobotDir = std::string(SELFSIM_SOURCE_DIR) + "/robots/mobile_manipulator/";

// A robot (agent 0) at (1, 0) facing +x, a human (agent 1) at (4, 0) tracking it, one cylinder.
struct Fixture {
  SceneModel scene;
  WorldState world;
  Fixture() {
    AgentModel robot;
    robot.name = "robot";
    robot.kind = AgentModel::Kind::kRobot;
    robot.robot = RobotModel::load(kRobotDir + "robot.urdf", kRobotDir + "robot.sidecar.json");
    robot.hands = 2;
    AgentModel human;
    human.name = "human";
    human.kind = AgentModel::Kind::kHuman;
    human.gaze.mode = Gaze::Mode::kTrack;
    human.gaze.target = 0;
    scene.agents = {robot, human};
    ObjectModel cylinder;
    cylinder.id = "cylinder";
    cylinder.shape = Shape::cylinder(0.04, 0.14);
    scene.objects = {cylinder};
    StaticBody table;
    table.name = "table";
    table.shape = Shape::box(1, 1, 0.75);
    scene.bodies = {table};

    AgentState robot_state;
    robot_state.base = Pose2{1, 0, 0};
    robot_state.joints = robot.robot->home();
    robot_state.held = {-1, -1};
    AgentState human_state;
    human_state.base = Pose2{4, 0, M_PI};
    human_state.gaze_yaw = 0;  // stale: tracking overrides it
    human_state.held = {-1, -1};
    world.agents = {robot_state, human_state};
    world.objects.resize(1);
    world.objects[0].pose.translation() = Vec3(0, 0, 0.82);
  }
};

}  // namespace

TEST_CASE("a human's eye is at eye height at the front of the head, looking along its gaze") {
  Fixture f;
  f.scene.agents[1].gaze.mode = Gaze::Mode::kFixed;
  f.world.agents[1].gaze_yaw = M_PI / 2;
  const Pose eye = eye_pose(f.scene, f.world, 1);
  const HumanBody& body = f.scene.agents[1].body;
  CHECK(eye.translation().isApprox(Vec3(4, 0.75 * body.head_radius, body.eye_height), 1e-9));
  CHECK(eye.linear().col(0).isApprox(Vec3::UnitY(), 1e-9));
  CHECK(eye.linear().col(2).isApprox(Vec3::UnitZ(), 1e-9));
}

TEST_CASE("a tracking human looks toward the tracked agent wherever it goes") {
  Fixture f;
  CHECK(gaze_yaw(f.scene, f.world, 1) == Approx(M_PI));
  f.world.agents[0].base = Pose2{4, 3, 0};
  CHECK(gaze_yaw(f.scene, f.world, 1) == Approx(M_PI / 2));
  CHECK(eye_pose(f.scene, f.world, 1).linear().col(0).isApprox(Vec3::UnitY(), 1e-9));
  update_gazes(f.scene, f.world);
  CHECK(f.world.agents[1].gaze_yaw == Approx(M_PI / 2));
}

TEST_CASE("a robot's eye pose is the eye link's frame from forward kinematics") {
  Fixture f;
  std::vector<Pose> links;
  const RobotModel& model = *f.scene.agents[0].robot;
  forward_kinematics(model, f.world.agents[0].base, f.world.agents[0].joints, links);
  const Pose expected = links[model.eyes().link] * model.eyes().offset;
  CHECK(eye_pose(f.scene, f.world, 0).isApprox(expected, 1e-12));
  // About 1.4 m high above its base, looking forward and down (home head tilt).
  const Pose eye = eye_pose(f.scene, f.world, 0);
  CHECK(eye.translation().z() == Approx(1.4).margin(0.05));
  CHECK(eye.linear().col(0).x() > 0.8);
  CHECK(eye.linear().col(0).z() < -0.2);
}

TEST_CASE("a human's hands are in front of the torso, left on its left") {
  Fixture f;
  f.world.agents[1].base = Pose2{0, 0, M_PI / 2};  // facing +y: its left is -x
  const Pose left = hand_pose(f.scene, f.world, 1, 0);
  const Pose right = hand_pose(f.scene, f.world, 1, 1);
  const HumanBody& body = f.scene.agents[1].body;
  CHECK(left.translation().y() > body.torso_radius);
  CHECK(left.translation().x() < 0);
  CHECK(right.translation().x() > 0);
  CHECK(left.translation().z() == Approx(right.translation().z()));
  CHECK(left.translation().z() > 0.8);
  CHECK(left.translation().z() < body.torso_height);
}

TEST_CASE("a robot's placed shapes are its link shapes placed by forward kinematics") {
  Fixture f;
  std::vector<PlacedShape> shapes;
  append_agent_shapes(f.scene, f.world, 0, shapes);
  const RobotModel& model = *f.scene.agents[0].robot;
  int expected = 0;
  for (const RobotLink& link : model.links()) expected += static_cast<int>(link.shapes.size());
  REQUIRE(static_cast<int>(shapes.size()) == expected);
  std::vector<Pose> links;
  forward_kinematics(model, f.world.agents[0].base, f.world.agents[0].joints, links);
  for (const PlacedShape& placed : shapes) {
    CHECK(placed.owner.kind == ShapeOwner::Kind::kAgent);
    CHECK(placed.owner.index == 0);
    const RobotLink& link = model.links()[placed.owner.part];
    CHECK(placed.pose.isApprox(links[placed.owner.part] * link.shapes[0].origin, 1e-12));
  }
  // The torso box stands on the base, 0.25 to 1.2 m.
  const int torso = model.find_link("torso_link");
  for (const PlacedShape& placed : shapes) {
    if (placed.owner.part != torso) continue;
    const Aabb box = bounding_box(placed);
    CHECK(box.min.z() == Approx(0.25));
    CHECK(box.max.z() == Approx(1.2));
    CHECK(box.min.x() == Approx(1 - 0.125));
  }
}

TEST_CASE("a human's body is a torso cylinder (part 0) and a head sphere (part 1)") {
  Fixture f;
  std::vector<PlacedShape> shapes;
  append_agent_shapes(f.scene, f.world, 1, shapes);
  REQUIRE(shapes.size() == 2);
  const HumanBody& body = f.scene.agents[1].body;
  CHECK(shapes[0].owner == (ShapeOwner{ShapeOwner::Kind::kAgent, 1, 0}));
  CHECK(shapes[0].shape.kind == ShapeKind::kCylinder);
  CHECK(bounding_box(shapes[0]).min.z() == Approx(0).margin(1e-12));
  CHECK(bounding_box(shapes[0]).max.z() == Approx(body.torso_height));
  CHECK(shapes[1].owner == (ShapeOwner{ShapeOwner::Kind::kAgent, 1, 1}));
  CHECK(shapes[1].shape.kind == ShapeKind::kSphere);
  CHECK(contains(shapes[1], Vec3(4, 0, body.torso_height + body.head_radius)));
}

TEST_CASE("world shapes hold static bodies, present objects and present agents") {
  Fixture f;
  const std::size_t robot_shapes = 10;  // base, torso, neck, head, 2 x (upper arm, forearm, hand)
  CHECK(world_shapes(f.scene, f.world).size() == 1 + 1 + robot_shapes + 2);
  f.world.objects[0].present = false;
  f.world.agents[1].present = false;
  const std::vector<PlacedShape> shapes = world_shapes(f.scene, f.world);
  CHECK(shapes.size() == 1 + robot_shapes);
  CHECK(shapes[0].owner == (ShapeOwner{ShapeOwner::Kind::kStatic, 0, 0}));
}

TEST_CASE("a held object follows the holder's grasp frame as the arm moves") {
  Fixture f;
  f.world.objects[0].holder = 0;
  f.world.objects[0].hand = 1;
  f.world.agents[0].held = {-1, 0};
  apply_holding(f.scene, f.world);
  CHECK(f.world.objects[0].pose.isApprox(hand_pose(f.scene, f.world, 0, 1), 1e-12));
  const RobotModel& model = *f.scene.agents[0].robot;
  apply_posture(model, model.find_posture(1, "behind"), f.world.agents[0].joints);
  apply_holding(f.scene, f.world);
  // Behind the back of a robot facing +x at x = 1.
  CHECK(f.world.objects[0].pose.translation().x() < 1 - 0.125);
  CHECK(f.world.objects[0].pose.isApprox(hand_pose(f.scene, f.world, 0, 1), 1e-12));
}

TEST_CASE("an object held by a human sits at that hand") {
  Fixture f;
  f.world.objects[0].holder = 1;
  f.world.objects[0].hand = 0;
  apply_holding(f.scene, f.world);
  CHECK(f.world.objects[0].pose.translation().isApprox(
      hand_pose(f.scene, f.world, 1, 0).translation(), 1e-12));
}
