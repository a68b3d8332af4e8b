// Agents' bodies: eye and hand poses of robots and humans, placed shapes, held objects.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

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

namespace {

bool same_pose(const Pose& a, const Pose& b) {
  return std::memcmp(a.matrix().data(), b.matrix().data(), 16 * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("a world's kinematics give the very eyes, hands and shapes computed one at a time") {
  Fixture f;
  const RobotModel& model = *f.scene.agents[0].robot;
  apply_posture(model, model.find_posture(1, "front"), f.world.agents[0].joints);
  f.world.objects[0].holder = 0;
  f.world.objects[0].hand = 1;
  Kinematics kinematics;
  compute_kinematics(f.scene, f.world, kinematics);
  REQUIRE(kinematics.agents.size() == 2);
  for (int agent = 0; agent < 2; ++agent) {
    const BodyFrames& frames = kinematics.agents[agent];
    CHECK(same_pose(frames.eye, eye_pose(f.scene, f.world, agent)));
    REQUIRE(frames.hands.size() == 2);
    for (int hand = 0; hand < 2; ++hand) {
      CHECK(same_pose(frames.hands[hand], hand_pose(f.scene, f.world, agent, hand)));
    }
  }
  CHECK(kinematics.agents[0].links.size() == model.links().size());
  CHECK(kinematics.agents[1].gaze_yaw == gaze_yaw(f.scene, f.world, 1));
  const std::vector<PlacedShape> one_by_one = world_shapes(f.scene, f.world);
  std::vector<PlacedShape> at_once;
  world_shapes(f.scene, f.world, kinematics, at_once);
  REQUIRE(at_once.size() == one_by_one.size());
  for (std::size_t i = 0; i < at_once.size(); ++i) {
    CHECK(at_once[i].owner == one_by_one[i].owner);
    CHECK(same_pose(at_once[i].pose, one_by_one[i].pose));
  }
  WorldState held_by_frames = f.world;
  WorldState held_alone = f.world;
  apply_holding(f.scene, held_by_frames, kinematics);
  apply_holding(f.scene, held_alone);
  CHECK(same_pose(held_by_frames.objects[0].pose, held_alone.objects[0].pose));
  // An absent agent has no frames.
  f.world.agents[1].present = false;
  compute_kinematics(f.scene, f.world, kinematics);
  CHECK(kinematics.agents[1].hands.empty());
}

TEST_CASE("body frames are computed once per body state and again when it changes") {
  Fixture f;
  BodyFramesCache cache;
  const BodyFrames& robot = cache.frames(f.scene, f.world, 0);
  CHECK(&cache.frames(f.scene, f.world, 0) == &robot);
  CHECK(same_pose(robot.eye, eye_pose(f.scene, f.world, 0)));
  WorldState bent = f.world;
  bent.agents[0].joints[0] += 0.1;
  const BodyFrames& moved = cache.frames(f.scene, bent, 0);
  CHECK(&moved != &robot);
  CHECK(same_pose(moved.eye, eye_pose(f.scene, bent, 0)));
  CHECK(same_pose(robot.eye, eye_pose(f.scene, f.world, 0)));  // the first is kept as it was

  // The human tracks the robot: its recorded heading is not what sets its eye, the robot is.
  const BodyFrames& human = cache.frames(f.scene, f.world, 1);
  WorldState restated = f.world;
  restated.agents[1].gaze_yaw = 2.5;
  CHECK(&cache.frames(f.scene, restated, 1) == &human);
  WorldState walked = f.world;
  walked.agents[0].base.y = 2;
  const BodyFrames& turned = cache.frames(f.scene, walked, 1);
  CHECK(&turned != &human);
  CHECK(same_pose(turned.eye, eye_pose(f.scene, walked, 1)));
  // Without the robot it looks where it records.
  WorldState alone = restated;
  alone.agents[0].present = false;
  CHECK(same_pose(cache.frames(f.scene, alone, 1).eye, eye_pose(f.scene, alone, 1)));

  BodyFramesCache forgetful(false);
  CHECK(&forgetful.frames(f.scene, f.world, 0) != &forgetful.frames(f.scene, f.world, 0));
}
