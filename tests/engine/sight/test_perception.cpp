// Perception pinned by geometry: walls, field of view, range, threshold, the robot's own body.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"
#include "engine/sight/perception.hpp"

using namespace selfsim;

namespace {

const std::string kRobotDir = std::string(SELFSIM_SOURCE_DIR) + "/robots/mobile_manipulator/";

AgentModel human_model(const std::string& name) {
  AgentModel human;
  human.name = name;
  human.kind = AgentModel::Kind::kHuman;
  human.fov_horizontal_deg = 120;
  human.fov_vertical_deg = 90;
  human.range = 12;
  human.gaze.mode = Gaze::Mode::kFixed;
  return human;
}

AgentState human_state(double x, double y, double gaze_yaw) {
  AgentState state;
  state.base = Pose2{x, y, gaze_yaw};
  state.gaze_yaw = gaze_yaw;
  state.held = {-1, -1};
  return state;
}

Pose at(double x, double y, double z) {
  Pose pose = Pose::Identity();
  pose.translation() = Vec3(x, y, z);
  return pose;
}

StaticBody wall(const Vec3& centre, const Vec3& size) {
  StaticBody body;
  body.name = "wall";
  body.shape = Shape::box(size.x(), size.y(), size.z());
  body.pose = at(centre.x(), centre.y(), centre.z());
  return body;
}

// A human (agent 0) at the origin looking along +x, eye at (0.09, 0, 1.6), and one ball.
struct ViewerFixture {
  SceneModel scene;
  WorldState world;
  ViewerFixture() {
    scene.agents = {human_model("viewer")};
    ObjectModel ball;
    ball.id = "ball";
    ball.shape = Shape::sphere(0.1);
    scene.objects = {ball};
    world.agents = {human_state(0, 0, 0)};
    world.objects.resize(1);
    place_ball(3, 0, 1.6);
  }
  void place_ball(double x, double y, double z) { world.objects[0].pose = at(x, y, z); }
  Percepts look() const {
    const SightIndex index(world_shapes(scene, world));
    return perceive(scene, world, index, 0);
  }
  double fraction() const {
    const SightIndex index(world_shapes(scene, world));
    return object_visible_fraction(scene, world, index, 0, 0);
  }
};

}  // namespace

TEST_CASE("an object in open view is seen whole", "[perception]") {
  ViewerFixture f;
  const Percepts seen = f.look();
  REQUIRE(seen.sees_object(0));
  CHECK(seen.objects[0].visible_fraction == 1.0);
  CHECK(seen.objects[0].pose.translation().isApprox(Vec3(3, 0, 1.6)));
}

TEST_CASE("an object behind a wall is hidden and in front of it seen", "[perception]") {
  ViewerFixture f;
  f.scene.bodies = {wall(Vec3(2, 0, 1), Vec3(0.1, 2, 2))};
  f.place_ball(3, 0, 1.6);
  CHECK_FALSE(f.look().sees_object(0));
  CHECK(f.fraction() == 0.0);
  f.place_ball(1.5, 0, 1.6);
  CHECK(f.look().sees_object(0));
  CHECK(f.fraction() == 1.0);
}

TEST_CASE("the observer's own head does not block its view", "[perception]") {
  ViewerFixture f;
  const std::vector<PlacedShape> shapes = world_shapes(f.scene, f.world);
  const SightIndex index(shapes);
  const Vec3 eye = eye_pose(f.scene, f.world, 0).translation();
  // The eye is inside the head sphere: with nothing ignored, the head blocks every line...
  CHECK_FALSE(index.line_clear(eye, Vec3(3, 0, 1.6), SightIgnore{}));
  // ...and perception ignores it.
  CHECK(perceive(f.scene, f.world, index, 0).sees_object(0));
}

TEST_CASE("an object outside the field of view is hidden, inside it seen", "[perception]") {
  ViewerFixture f;  // 120 degrees across, 90 degrees up and down
  auto at_bearing = [&f](double degrees) {
    const double a = degrees * M_PI / 180;
    f.place_ball(0.09 + 3 * std::cos(a), 3 * std::sin(a), 1.6);
    return f.look().sees_object(0);
  };
  CHECK(at_bearing(50));
  CHECK(at_bearing(-50));
  CHECK_FALSE(at_bearing(70));
  CHECK_FALSE(at_bearing(-70));
  CHECK_FALSE(at_bearing(180));
  // Above the eye: 40 degrees up is in view, 60 degrees up is not.
  f.place_ball(0.09 + 2, 0, 1.6 + 2 * std::tan(40 * M_PI / 180));
  CHECK(f.look().sees_object(0));
  f.place_ball(0.09 + 2, 0, 1.6 + 2 * std::tan(60 * M_PI / 180));
  CHECK_FALSE(f.look().sees_object(0));
}

TEST_CASE("an object beyond the observer's range is hidden, within it seen", "[perception]") {
  ViewerFixture f;
  f.scene.agents[0].range = 5;
  f.place_ball(4.5, 0, 1.6);
  CHECK(f.look().sees_object(0));
  f.place_ball(5.5, 0, 1.6);
  CHECK_FALSE(f.look().sees_object(0));
}

TEST_CASE("a partly covered object is seen or not by the visibility threshold", "[perception]") {
  ViewerFixture f;
  // A cube of 0.4 at eye height; a wall whose top (z = 1.55) is below the eye and the cube's
  // centre. Of its 15 sample points, the 5 below its centre (the bottom face and the four lower
  // corners) are hidden, the other 10 seen: fraction 2/3.
  ObjectModel cube;
  cube.id = "cube";
  cube.shape = Shape::box(0.4, 0.4, 0.4);
  f.scene.objects = {cube};
  f.place_ball(3, 0, 1.6);
  f.scene.bodies = {wall(Vec3(2.5, 0, 0.775), Vec3(0.05, 2, 1.55))};
  REQUIRE(f.fraction() == Approx(10.0 / 15));
  f.scene.visibility_threshold = 0.6;
  CHECK(f.look().sees_object(0));
  f.scene.visibility_threshold = 0.7;
  CHECK_FALSE(f.look().sees_object(0));
}

TEST_CASE("another agent behind a wall is hidden, in the open seen with its state",
          "[perception]") {
  ViewerFixture f;
  f.scene.agents.push_back(human_model("other"));
  f.world.agents.push_back(human_state(4, 0, 1.0));
  Percepts seen = f.look();
  REQUIRE(seen.sees_agent(1));
  CHECK(seen.agents[0].state.base == Pose2{4, 0, 1.0});
  CHECK(seen.agents[0].state.gaze_yaw == 1.0);
  CHECK_FALSE(seen.sees_agent(0));  // an observer does not perceive itself
  f.scene.bodies = {wall(Vec3(2, 0, 1.25), Vec3(0.1, 3, 2.5))};
  CHECK_FALSE(f.look().sees_agent(1));
}

TEST_CASE("a point behind a wall or outside the view is not in view", "[perception]") {
  ViewerFixture f;
  f.scene.bodies = {wall(Vec3(2, 0, 1), Vec3(0.1, 2, 2))};
  const SightIndex index(world_shapes(f.scene, f.world));
  CHECK(point_in_view(f.scene, f.world, index, 0, Vec3(1.5, 0, 1.2)));
  CHECK_FALSE(point_in_view(f.scene, f.world, index, 0, Vec3(3, 0, 1.2)));
  CHECK_FALSE(point_in_view(f.scene, f.world, index, 0, Vec3(-1.5, 0, 1.2)));
  // A present object at the point blocks it: the place is not seen empty.
  CHECK_FALSE(point_in_view(f.scene, f.world, index, 0, Vec3(3, 0, 1.6)));
}

TEST_CASE("an absent observer sees nothing and absent objects are not seen", "[perception]") {
  ViewerFixture f;
  f.world.objects[0].present = false;
  CHECK(f.look().objects.empty());
  f.world.objects[0].present = true;
  f.world.agents[0].present = false;
  CHECK(f.look().objects.empty());
}

namespace {

// The robot (agent 0) at the origin facing +x, its right hand in `posture` holding the football;
// a human (agent 1) at `viewer_x` on the x axis looking at the robot.
struct HeldFixture {
  SceneModel scene;
  WorldState world;
  int right = -1;
  HeldFixture(const std::string& posture, double viewer_x) {
    AgentModel robot;
    robot.name = "robot";
    robot.kind = AgentModel::Kind::kRobot;
    robot.robot = RobotModel::load(kRobotDir + "robot.urdf", kRobotDir + "robot.sidecar.json");
    robot.fov_horizontal_deg = robot.robot->eyes().fov_horizontal_deg;
    robot.fov_vertical_deg = robot.robot->eyes().fov_vertical_deg;
    robot.range = robot.robot->eyes().range;
    scene.agents = {robot, human_model("human")};
    ObjectModel football;
    football.id = "football";
    football.kind = "football";
    football.shape = Shape::capsule(0.07, 0.1);
    scene.objects = {football};

    right = robot.robot->find_hand("right");
    REQUIRE(right >= 0);
    AgentState robot_state;
    robot_state.base = Pose2{0, 0, 0};
    robot_state.joints = robot.robot->home();
    const int posture_index = robot.robot->find_posture(right, posture);
    REQUIRE(posture_index >= 0);
    apply_posture(*robot.robot, posture_index, robot_state.joints);
    robot_state.held = {-1, -1};
    robot_state.held[right] = 0;
    const double facing = viewer_x > 0 ? M_PI : 0;
    world.agents = {robot_state, human_state(viewer_x, 0, facing)};
    world.objects.resize(1);
    world.objects[0].holder = 0;
    world.objects[0].hand = right;
    apply_holding(scene, world);
  }
  Percepts look() const {
    const SightIndex index(world_shapes(scene, world));
    return perceive(scene, world, index, 1);
  }
  double football_fraction() const {
    const SightIndex index(world_shapes(scene, world));
    return object_visible_fraction(scene, world, index, 1, 0);
  }
};

}  // namespace

TEST_CASE("a hand behind the torso is hidden from a viewer in front and seen from behind",
          "[perception]") {
  const HeldFixture front("behind", 2.5);
  const Percepts from_front = front.look();
  CHECK(from_front.sees_agent(0));
  CHECK_FALSE(from_front.sees_object(0));
  CHECK_FALSE(from_front.sees_holding(0, 0));
  REQUIRE(from_front.sees_agent(0));
  CHECK(from_front.agents[0].state.held[front.right] == -1);  // not seen held
  CHECK(front.football_fraction() == 0.0);                    // wholly behind the torso

  const HeldFixture behind("behind", -2.5);
  const Percepts from_behind = behind.look();
  CHECK(from_behind.sees_object(0));
  CHECK(from_behind.sees_holding(0, 0));
  REQUIRE(from_behind.sees_agent(0));
  CHECK(from_behind.agents[0].state.held[behind.right] == 0);
  CHECK(behind.football_fraction() > 0.8);  // only the hand covers a little of it
}

TEST_CASE("an object carried in front is hidden from behind", "[perception]") {
  const HeldFixture behind("front", -2.5);
  CHECK_FALSE(behind.look().sees_object(0));
  CHECK(behind.football_fraction() == 0.0);
}

TEST_CASE("an object carried in front is seen held from in front", "[perception]") {
  const HeldFixture front("front", 2.5);
  const Percepts seen = front.look();
  CHECK(seen.sees_object(0));
  CHECK(seen.sees_holding(0, 0));
  REQUIRE(seen.holdings.size() == 1);
  CHECK(seen.holdings[0].hand == front.right);
}

TEST_CASE("in the competitive game's initial state the occluder hides the robot and its objects "
          "from the human, who sees the robot once it stands in the open middle",
          "[perception]") {
  const Scene game =
      load_scene(std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/scene.json");
  const SceneModel& scene = *game.model;
  const int human = scene.find_agent("human");
  const int robot = scene.find_agent("robot");
  REQUIRE(human >= 0);
  REQUIRE(robot >= 0);
  const SightIndex index(world_shapes(scene, game.initial));
  const Percepts seen = perceive(scene, game.initial, index, human);
  CHECK_FALSE(seen.sees_agent(robot));
  {
    WorldState middle = game.initial;
    middle.agents[robot].base.x = 0;
    const Percepts open = perceive(scene, middle, SightIndex(world_shapes(scene, middle)), human);
    CHECK(open.sees_agent(robot));
  }
  CHECK_FALSE(seen.sees_object(scene.find_object("cylinder")));
  CHECK_FALSE(seen.sees_object(scene.find_object("football")));
  // Determinism: the same world perceived again gives the same fractions.
  const Percepts again = perceive(scene, game.initial, index, human);
  REQUIRE(again.agents.size() == seen.agents.size());
  for (std::size_t i = 0; i < seen.agents.size(); ++i) {
    CHECK(again.agents[i].visible_fraction == seen.agents[i].visible_fraction);
  }
}

TEST_CASE("an observer feels its own body and what its hands hold, seen or not", "[perception]") {
  const HeldFixture fixture("behind", 2.5);  // the football behind the robot's back
  const SightIndex index(world_shapes(fixture.scene, fixture.world));
  const Percepts felt = perceive(fixture.scene, fixture.world, index, 0);
  CHECK_FALSE(felt.sees_object(0));  // its eyes look ahead
  REQUIRE(felt.self.embodied);
  CHECK(felt.self.body.base == fixture.world.agents[0].base);
  CHECK(felt.self.body.joints == fixture.world.agents[0].joints);
  REQUIRE(felt.self.holding.size() == 1);
  CHECK(felt.self.holding[0].agent == 0);
  CHECK(felt.self.holding[0].hand == fixture.right);
  CHECK(felt.self.holding[0].object == 0);
  CHECK(felt.self.holding_of(0) != nullptr);
  CHECK(felt.self.released.empty());

  WorldState away = fixture.world;
  away.agents[0].present = false;
  const SightIndex empty_index(world_shapes(fixture.scene, away));
  const Percepts nothing = perceive(fixture.scene, away, empty_index, 0);
  CHECK_FALSE(nothing.self.embodied);
  CHECK(nothing.self.holding.empty());
}

TEST_CASE("a release is felt for what was believed held and now lies in nobody's hand",
          "[perception]") {
  HeldFixture fixture("front", 2.5);
  WorldState world = fixture.world;
  world.objects[0].holder = -1;  // let go of: it lies where the hand left it
  world.objects[0].hand = -1;
  world.agents[0].held = {-1, -1};
  Kinematics kinematics;
  compute_kinematics(fixture.scene, world, kinematics);
  SightWorld prepared(fixture.scene, world, kinematics);
  Percepts felt;
  perceive(prepared, world, 0, {0}, felt);
  REQUIRE(felt.self.released.size() == 1);
  CHECK(felt.self.released_at(0) != nullptr);
  CHECK(felt.self.released[0].pose.isApprox(world.objects[0].pose));
  CHECK(felt.self.holding.empty());
  // Not believed held: nothing to feel of it.
  perceive(prepared, world, 0, {}, felt);
  CHECK(felt.self.released.empty());
  // Taken by another hand: nothing comes to rest.
  WorldState taken = world;
  taken.objects[0].holder = 1;
  taken.objects[0].hand = 0;
  SightWorld taken_prepared(fixture.scene, taken, kinematics);
  perceive(taken_prepared, taken, 0, {0}, felt);
  CHECK(felt.self.released.empty());
}
