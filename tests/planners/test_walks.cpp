// People who walk like people: planned walks through doorways, doors that block sight while
// closed, leaving a room for the space outside it, crowds, and questions about the past.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "engine/model/bodies.hpp"
#include "engine/replay/replay.hpp"
#include "fixtures.hpp"
#include "planners/walks.hpp"

using namespace selfsim;

namespace {

std::string source(const std::string& relative) {
  return std::string(SELFSIM_SOURCE_DIR) + "/" + relative;
}

struct Replay {
  explicit Replay(const std::string& scene_file) : scene(load_scene(source(scene_file))) {}
  Observer observer() { return Observer(scene.model, scene.initial, &walks); }
  Scene scene;
  PlannedWalks walks;
};

// The distance on the floor from a point to a body's box (an upright box, turned or not).
double floor_distance(const StaticBody& body, const Eigen::Vector2d& point) {
  const Vec3 local = body.pose.inverse() * Vec3(point.x(), point.y(), body.pose.translation().z());
  const Eigen::Vector2d half = body.shape.size.head<2>() / 2;
  const Eigen::Vector2d outside = (local.head<2>().cwiseAbs() - half).cwiseMax(0.0);
  return outside.norm();
}

}  // namespace

TEST_CASE("a planned walk into a room keeps clear of every wall and goes in by its doorway") {
  Replay replay("examples/false_belief/scene.json");
  const SceneModel& scene = *replay.scene.model;
  const int sally = scene.find_agent("sally");
  const Region& den = scene.regions[scene.find_region("den")];
  const Eigen::Vector2d goal = den.pose.translation().head<2>() + Eigen::Vector2d(0, -2.4);
  const WalkPlan plan = replay.walks.plan(scene, replay.scene.initial, sally, {goal});
  REQUIRE(plan.found);
  // Checked densely and independently of FCL: every 1 cm of the way is a torso's radius from
  // every wall, and the way crosses the den's south wall line only within its doorway.
  const Door& door = scene.doors[scene.find_door("den_door")];
  bool through_door = false;
  for (std::size_t i = 1; i < plan.points.size(); ++i) {
    const Eigen::Vector2d a = plan.points[i - 1], b = plan.points[i];
    const int steps = std::max(1, static_cast<int>((b - a).norm() / 0.01));
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (double(k) / steps);
      for (const StaticBody& body : scene.bodies) {
        if (body.door >= 0) continue;  // an open door's body is not there
        INFO("at (" << p.x() << ", " << p.y() << ") near " << body.name);
        CHECK(floor_distance(body, p) >= scene.agents[sally].body.torso_radius);
      }
      if (std::abs(p.y() - door.at.y()) < 0.01 && std::abs(p.x() - door.at.x()) < door.width / 2)
        through_door = true;
    }
  }
  CHECK(through_door);
  CHECK((plan.points.back() - goal).norm() < 1e-9);
}

TEST_CASE("a walk keeps clear of a robot's mesh links, not only of its primitive ones", "[mesh]") {
  // The mesh manipulator (tests/data/robots/mesh_manipulator) at the origin, facing +x, holds its
  // left arm straight ahead at 1.1 m: the upper arm (a cylinder) ends at x = 0.30, the forearm
  // (a mesh only, 0.08 m thick) spans x = 0.30 to 0.58 and the hand (a box) starts there. A thin
  // person (0.1 m with the walk's clearance) is to cross the arm along x = 0.44: the straight way
  // meets the forearm and nothing else of the robot.
  const std::string urdf = source("tests/data/robots/mesh_manipulator/urdf/");
  RobotLoadOptions options;
  options.packages.directories = {source("tests/data/robots")};
  AgentModel robot;
  robot.name = "robot";
  robot.kind = AgentModel::Kind::kRobot;
  robot.robot = RobotModel::load(urdf + "robot.urdf", urdf + "robot.sidecar.json", options);
  AgentModel ann;
  ann.name = "ann";
  ann.body.torso_radius = 0.05;
  Region room;
  room.name = "room";
  room.kind = "room";
  room.shape = Shape::box(6, 6, 3);
  room.pose.translation() = Vec3(0, 0, 1.5);
  auto scene = std::make_shared<SceneModel>();
  scene->agents = {robot, ann};
  scene->regions = {room};
  const std::vector<std::string> joints = robot.robot->moving_joint_names();
  const auto pitch = std::find(joints.begin(), joints.end(), "left_shoulder_pitch");
  REQUIRE(pitch != joints.end());
  WorldState world;
  world.agents.resize(2);
  world.agents[0].joints = robot.robot->home();
  world.agents[0].joints[pitch - joints.begin()] = M_PI / 2;
  world.agents[0].held.assign(robot.robot->hands().size(), -1);
  world.agents[1].held = {-1, -1};
  const int forearm = robot.robot->find_link("left_forearm_link");
  REQUIRE(robot.robot->links()[forearm].shapes.at(0).shape.kind == ShapeKind::kMesh);
  // The robot's collision checker against the person standing at `p`: the first contact.
  const auto contact_at = [&](const Eigen::Vector2d& p) {
    world.agents[1].base = Pose2{p.x(), p.y(), M_PI / 2};
    const CollisionWorld check(scene, world, 0);
    return check.first_contact(world.agents[0].base, world.agents[0].joints);
  };
  const auto across = contact_at({0.44, 0.26});
  REQUIRE(across.has_value());
  REQUIRE(across->robot_part.part == forearm);
  REQUIRE_FALSE(contact_at({0.44, -1.0}));
  world.agents[1].base = Pose2{0.44, -1.0, M_PI / 2};
  PlannedWalks walks;
  const WalkPlan plan = walks.plan(*scene, world, 1, {Eigen::Vector2d(0.44, 1.5)});
  REQUIRE(plan.found);
  // Every centimetre of the way, the person's body is clear of every link of the robot.
  std::string first_contact;
  for (std::size_t i = 1; i < plan.points.size() && first_contact.empty(); ++i) {
    const Eigen::Vector2d a = plan.points[i - 1], b = plan.points[i];
    const int steps = std::max(1, static_cast<int>((b - a).norm() / 0.01));
    for (int k = 0; k <= steps && first_contact.empty(); ++k) {
      const Eigen::Vector2d p = a + (b - a) * (double(k) / steps);
      if (const auto contact = contact_at(p))
        first_contact = "at (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ") " +
                        contact->description;
    }
  }
  CHECK(first_contact == "");
}

TEST_CASE("walking to a far room and back does not show a person the room beside its way") {
  // The old straight walk crossed the garden on the way to the den, so Sally learnt the apple.
  Replay replay("examples/false_belief/scene.json");
  Observer observer = replay.observer();
  observer.run_events("sally enters den\nsally exits den\n");
  CHECK(observer.ask("where is sally") == "outside");
  CHECK(observer.ask("where does sally think apple is") == "unknown");
  CHECK(observer.ask("where does sally think marble is") == "cupboard");  // she was in the den
}

TEST_CASE("of two rooms side by side, entering the far one shows nothing of the near one") {
  Replay replay("tests/data/people/side_by_side.json");
  Observer observer = replay.observer();
  observer.run_events("bob enters study\n");
  CHECK(observer.ask("where is bob") == "study");
  CHECK(observer.ask("where does bob think ball is") == "unknown");
  observer.run_events("bob exits study\nbob enters parlour\n");
  CHECK(observer.ask("where does bob think ball is") == "parlour_box");
}

TEST_CASE("exiting a room goes out to the region enclosing it, not back into the room before") {
  Replay replay("tests/data/people/nested.json");
  Observer beside = replay.observer();
  beside.run_events("bob enters hall\nbob enters attic\nbob exits attic\n");
  CHECK(beside.ask("where is bob") == "outside");  // the attic is beside the hall
  Observer inside = replay.observer();
  inside.run_events("bob enters hall\nbob enters closet\nbob exits closet\n");
  CHECK(inside.ask("where is bob") == "hall");  // the closet is inside the hall
  inside.run_events("bob enters closet\nbob exits closet to outside\n");
  CHECK(inside.ask("where is bob") == "outside");
  inside.run_events("bob goes to attic\n");
  CHECK(inside.ask("where is bob") == "attic");
}

TEST_CASE("a closed door blocks sight and walking; an open one does neither") {
  Replay replay("tests/data/people/door.json");
  Observer observer = replay.observer();
  const SceneModel& scene = observer.scene();
  const int door = scene.find_door("room_door");
  REQUIRE(door_closed(scene, observer.world(), door));
  // Ann faces the closed door from outside, the ball in line with it.
  CHECK(observer.ask("where does ann think ball is") == "unknown");
  CHECK_THROWS_WITH(
      observer.run_events("ann enters room\n"),
      Catch::Contains("no walk for `ann`") && Catch::Contains("(closed: `room_door`)"));
  Observer opened = replay.observer();
  // Bob opens it, and steps out of Ann's way.
  opened.run_events("bob opens room_door\nbob goes to outside\n");
  CHECK_FALSE(door_closed(scene, opened.world(), door));
  CHECK(opened.ask("where does ann think ball is") == "box");
  // Closed again, the door hides the move: Ann keeps the box.
  opened.run_events(
      "bob closes room_door\nbob opens room_door\nbob enters room\n"
      "bob closes room_door\nbob moves ball to bin\n");
  CHECK(opened.ask("where is ball") == "bin");
  CHECK(opened.ask("where does ann think ball is") == "box");
  CHECK(opened.ask("where does bob think ann thinks ball is") == "box");
}

// Eight people facing the middle of a room cannot all see each other with a 120 degree view (at
// most six can, whatever way they face: docs/events.md), so second-order beliefs rest on the
// attention rule, and on each mind knowing it of the others: a person not seen turning to the
// one who moves an object is expected to have turned (engine/mind/attention.cpp). Every ordered
// pair's second-order belief is the story's, before the move and after it.
TEST_CASE("eight people in one room: every first- and second-order belief is the story's") {
  Replay replay("tests/data/people/crowd8.json");
  Observer observer = replay.observer();
  std::string story;
  for (int p = 1; p <= 8; ++p) story += "p" + std::to_string(p) + " enters hall\n";
  story += "marble is in basket\n";
  observer.run_events(story);
  const auto check_pairs = [&observer](int people, const std::string& where) {
    for (int a = 1; a <= people; ++a) {
      for (int b = 1; b <= people; ++b) {
        if (a == b) continue;
        const std::string question = "where does p" + std::to_string(a) + " think p" +
                                     std::to_string(b) + " thinks marble is";
        INFO(question);
        CHECK(observer.ask(question) == where);
      }
    }
  };
  for (int a = 1; a <= 8; ++a)
    CHECK(observer.ask("where does p" + std::to_string(a) + " think marble is") == "basket");
  check_pairs(8, "basket");
  observer.run_events("p8 exits hall\np1 moves marble to box\n");
  CHECK(observer.ask("where does p8 think marble is") == "basket");
  for (int a = 1; a <= 7; ++a) {
    const std::string pa = "p" + std::to_string(a);
    CHECK(observer.ask("where does " + pa + " think marble is") == "box");
    CHECK(observer.ask("where does " + pa + " think p8 thinks marble is") == "basket");
    CHECK(observer.ask("where does p8 think " + pa + " thinks marble is") == "basket");
  }
  check_pairs(7, "box");  // the 42 pairs of those who stayed
}

TEST_CASE("questions about the past, for the truth and through the minds") {
  Replay replay("examples/false_belief/scene.json");
  Observer observer = replay.observer();
  const EventScript script = parse_event_script(
      "sally enters kitchen\nanne enters kitchen\nmarble is in basket\nsally exits kitchen\n"
      "anne moves marble to box\n"
      "? where was marble at the beginning\n"
      "? where was marble when marble is in basket\n"
      "? where was marble at line 5\n"
      "? where was sally at line 1\n"
      "? where did sally think marble was at the beginning\n"
      "? where did sally think marble was when sally exits kitchen\n"
      "? where did anne think marble was at line 4\n"
      "? where did anne think sally thought marble was when anne moves marble to box\n"
      "? where did anne think sally thought marble was at the start\n"
      "? where was marble at 0\n"
      "? where is marble\n",
      "past.events");
  const std::vector<QuestionAnswer> answers = observer.replay(script);
  const std::vector<std::string> expected = {"cupboard", "basket",   "box",    "kitchen",
                                             "unknown",  "basket",   "basket", "basket",
                                             "unknown",  "cupboard", "box"};
  REQUIRE(answers.size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    INFO(answers[i].question);
    CHECK(answers[i].answer == expected[i]);
  }
  // A moment the script has not reached is an error at the moment's place.
  Observer early = replay.observer();
  CHECK_THROWS_WITH(
      early.replay(parse_event_script("? where was marble when anne moves marble to box\n"
                                      "anne moves marble to box\n",
                                      "early.events")),
      Catch::Contains("early.events:1:20") &&
          Catch::Contains("no event `anne moves marble to box` comes before"));
}

TEST_CASE("planned replays are the same, byte for byte, run after run") {
  const std::string story =
      "sally enters kitchen\nanne enters kitchen\nmarble is in basket\nsally exits kitchen\n"
      "anne moves marble to box\nanne exits kitchen\nanne enters den\nsally enters kitchen\n";
  Replay first_replay("examples/false_belief/scene.json");
  Replay second_replay("examples/false_belief/scene.json");
  Observer first = first_replay.observer();
  Observer second = second_replay.observer();
  first.run_events(story);
  second.run_events(story);
  REQUIRE(first.world().frame == second.world().frame);
  for (std::size_t a = 0; a < first.world().agents.size(); ++a) {
    CHECK(same_bits(first.world().agents[a].base, second.world().agents[a].base));
  }
}
