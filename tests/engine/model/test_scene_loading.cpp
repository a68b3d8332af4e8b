// Scene loading: fields, defaults and placement rules; the competitive game's layout; and every
// loading error with its exact message and place.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "dsl/diagnostics.hpp"
#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"

using namespace selfsim;

namespace {

const std::string kScenes = std::string(SELFSIM_SOURCE_DIR) + "/tests/data/scenes/";
const std::string kBad = kScenes + "bad/";
const std::string kGame = std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/scene.json";

std::string load_error(const std::string& path) {
  try {
    load_scene(path);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

// Does the segment a-b pass through the box (slab test)? Test-only, against static bodies.
bool segment_hits_box(const Vec3& a, const Vec3& b, const StaticBody& body) {
  const Vec3 local_a = body.pose.inverse() * a, local_b = body.pose.inverse() * b;
  const Vec3 half = body.shape.size / 2, direction = local_b - local_a;
  double enter = 0, leave = 1;
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(direction[axis]) < 1e-12) {
      if (std::abs(local_a[axis]) > half[axis]) return false;
      continue;
    }
    double t0 = (-half[axis] - local_a[axis]) / direction[axis];
    double t1 = (half[axis] - local_a[axis]) / direction[axis];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  return enter < leave;
}

bool blocked_by_statics(const SceneModel& scene, const Vec3& from, const Vec3& to) {
  for (const StaticBody& body : scene.bodies) {
    if (segment_hits_box(from, to, body)) return true;
  }
  return false;
}

// Points on an object's bounding box: the 8 corners pulled 10% toward the centre, and the centre.
std::vector<Vec3> sample_points(const PlacedShape& placed) {
  const Aabb box = bounding_box(placed);
  const Vec3 centre = (box.min + box.max) / 2;
  std::vector<Vec3> points = {centre};
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p((corner & 1) ? box.max.x() : box.min.x(), (corner & 2) ? box.max.y() : box.min.y(),
                 (corner & 4) ? box.max.z() : box.min.z());
    points.push_back(centre + 0.9 * (p - centre));
  }
  return points;
}

}  // namespace

TEST_CASE("a scene's settings default to 30 frames/s, mind depth 2 and threshold 0.3") {
  const Scene scene = load_scene(kScenes + "minimal.json");
  CHECK(scene.model->name == "minimal");
  CHECK(scene.model->frame_rate == 30);
  CHECK(scene.model->mind_depth == 2);
  CHECK(scene.model->visibility_threshold == Approx(0.3));
  CHECK(scene.model->root_agent == -1);
}

TEST_CASE("a scene's bodies, regions, objects and agents are read in order") {
  const Scene scene = load_scene(kScenes + "minimal.json");
  const SceneModel& model = *scene.model;
  REQUIRE(model.bodies.size() == 1);
  CHECK(model.bodies[0].shape.kind == ShapeKind::kBox);
  CHECK(model.bodies[0].pose.translation().isApprox(Vec3(2, 0, 1)));
  REQUIRE(model.regions.size() == 3);
  CHECK(model.regions[2].kind == "container");
  REQUIRE(model.objects.size() == 4);
  CHECK(model.objects[0].colour == "blue");
  CHECK(model.objects[1].colour.empty());
  CHECK_FALSE(model.objects[2].graspable);
  CHECK(model.objects[3].shape.kind == ShapeKind::kCapsule);
  REQUIRE(model.agents.size() == 3);
  CHECK(model.agents[0].kind == AgentModel::Kind::kRobot);
  CHECK(model.agents[0].hands == 2);
  CHECK(model.find_agent("anne") == 2);
  CHECK(model.find_object("toy") == 3);
  CHECK(model.find_region("basket") == 2);
  CHECK(model.find_region("nowhere") == -1);
  CHECK(scene.initial.objects.size() == 4);
  CHECK(scene.initial.agents.size() == 3);
}

TEST_CASE("a region's parent is the smallest region that contains it") {
  const Scene scene = load_scene(kScenes + "minimal.json");
  const SceneModel& model = *scene.model;
  CHECK(model.regions[0].parent == -1);  // room
  CHECK(model.regions[1].parent == 0);   // shelf in room
  CHECK(model.regions[2].parent == 1);   // basket in shelf
  CHECK(model.region_at(Vec3(1, 1, 0.05)) == 2);
  CHECK(model.region_at(Vec3(1.25, 1, 0.05)) == 1);
  CHECK(model.region_at(Vec3(-2, -2, 1)) == 0);
  CHECK(model.region_at(Vec3(10, 0, 1)) == -1);
}

TEST_CASE("an object placed in a region rests on its floor at its centre") {
  const Scene scene = load_scene(kScenes + "minimal.json");
  // The ball (radius 0.05) in the basket, whose floor is at z = 0.
  CHECK(scene.initial.objects[0].pose.translation().isApprox(Vec3(1, 1, 0.05), 1e-12));
  CHECK(scene.model->region_at(scene.initial.objects[0].pose.translation()) == 2);
  // The can by pose, turned 90 degrees.
  CHECK(scene.initial.objects[1].pose.linear().col(0).isApprox(Vec3::UnitY(), 1e-12));
}

TEST_CASE("objects in the same region are spread along its x axis in the order listed") {
  const Scene scene = load_scene(kGame);
  const SceneModel& model = *scene.model;
  const Vec3 cylinder = scene.initial.objects[model.find_object("cylinder")].pose.translation();
  const Vec3 football = scene.initial.objects[model.find_object("football")].pose.translation();
  // robot_repository: x in [-1.5, -0.9], floor at the table top 0.75.
  CHECK(cylinder.isApprox(Vec3(-1.35, 0.35, 0.75 + 0.07), 1e-12));
  CHECK(football.isApprox(Vec3(-1.05, 0.35, 0.75 + 0.05 + 0.07), 1e-12));
  CHECK(model.region_at(cylinder) == model.find_region("robot_repository"));
  CHECK(model.region_at(football) == model.find_region("robot_repository"));
}

TEST_CASE("an object held_by a hand starts in that hand") {
  const Scene scene = load_scene(kScenes + "minimal.json");
  const ObjectState& toy = scene.initial.objects[3];
  CHECK(toy.holder == 0);
  CHECK(toy.hand == 1);
  CHECK(scene.initial.agents[0].held == std::vector<int>{-1, 3});
  CHECK(toy.pose.isApprox(hand_pose(*scene.model, scene.initial, 0, 1), 1e-12));
}

TEST_CASE("hand names: a robot's from its sidecar, a human's left then right, as many as it has") {
  const Scene scene = load_scene(kScenes + "minimal.json");
  const SceneModel& model = *scene.model;
  const int anne = model.find_agent("anne");  // a human with one hand
  CHECK(model.hand_names(0) == std::vector<std::string>{"left", "right"});
  CHECK(model.hand_names(anne) == std::vector<std::string>{"left"});
  CHECK(model.hand_names(-1).empty());
  CHECK(model.hand_name(0, 1) == "right");
  CHECK(model.hand_name(anne, 0) == "left");
  CHECK(model.hand_name(0, 5) == "5");
  CHECK(model.hand_name(0, -1).empty());
  CHECK(human_hand_names() == std::vector<std::string>{"left", "right"});
}

TEST_CASE("a robot starts from home with the named postures and joints applied") {
  const Scene scene = load_scene(kScenes + "minimal.json");
  const RobotModel& robot = *scene.model->agents[0].robot;
  Eigen::VectorXd expected = robot.home();
  apply_posture(robot, robot.find_posture(1, "front"), expected);
  expected[0] = 0.2;  // head_pan
  CHECK(scene.initial.agents[0].joints.isApprox(expected));
  CHECK(scene.model->agents[0].fov_horizontal_deg == robot.eyes().fov_horizontal_deg);
}

TEST_CASE("a human's body, eyes, field of view and gaze are read with defaults") {
  const Scene scene = load_scene(kScenes + "minimal.json");
  const AgentModel& sally = scene.model->agents[1];
  const AgentModel& anne = scene.model->agents[2];
  CHECK(sally.body.eye_height == Approx(1.6));
  CHECK(sally.fov_horizontal_deg == 120);
  CHECK(sally.gaze.mode == Gaze::Mode::kFixed);
  CHECK(scene.initial.agents[1].gaze_yaw == Approx(170 * M_PI / 180));
  CHECK(scene.initial.agents[1].base.yaw == Approx(M_PI));
  CHECK(anne.body.eye_height == Approx(1.5));
  CHECK(anne.body.torso_height == Approx(1.35));
  CHECK(anne.fov_horizontal_deg == 100);
  CHECK(anne.range == 8);
  CHECK(anne.hands == 1);
  CHECK(scene.initial.agents[2].held.size() == 1);
  CHECK(anne.gaze.mode == Gaze::Mode::kTrack);
  CHECK(anne.gaze.target == 0);
  // Anne at (0, -2) tracks the robot at the origin: she looks along +y.
  CHECK(scene.initial.agents[2].gaze_yaw == Approx(M_PI / 2));
}

TEST_CASE("the names a scene offers goals: agents, objects, regions and object kinds") {
  const Scene scene = load_scene(kScenes + "minimal.json");
  const SceneModel& model = *scene.model;
  CHECK(model.names() == std::vector<std::string>{"robot", "sally", "anne", "ball", "can", "box",
                                                  "toy", "room", "shelf", "basket", "cylinder"});
  const NameTable table = name_table(model);
  REQUIRE(table.agents.size() == 3);
  CHECK(table.agents[0].kind == AgentKind::kRobot);
  CHECK(table.agents[1].kind == AgentKind::kHuman);
  CHECK(table.object_kinds == std::vector<std::string>{"ball", "cylinder", "box", "toy"});
}

TEST_CASE("the competitive game: the robot at +y, the human at -y, the robot as root") {
  const Scene scene = load_scene(kGame);
  const SceneModel& model = *scene.model;
  const int robot = model.find_agent("robot"), human = model.find_agent("human");
  CHECK(model.root_agent == robot);
  CHECK(scene.initial.agents[robot].base.y > 0.5);
  CHECK(scene.initial.agents[human].base.y < -0.5);
  CHECK(model.agents[human].gaze.mode == Gaze::Mode::kTrack);
  for (const char* region : {"robot_repository", "robot_goal", "human_repository", "human_goal"}) {
    CHECK(model.regions[model.find_region(region)].parent == model.find_region("room"));
  }
  // Repositories on the left (-x), goals on the right (+x).
  CHECK(model.regions[model.find_region("robot_repository")].pose.translation().x() < -0.5);
  CHECK(model.regions[model.find_region("robot_goal")].pose.translation().x() > 0.5);
}

TEST_CASE("the competitive game's occluders hide the robot's objects and goal from the human") {
  const Scene scene = load_scene(kGame);
  const SceneModel& model = *scene.model;
  const Vec3 eye = eye_pose(model, scene.initial, model.find_agent("human")).translation();
  for (const char* id : {"cylinder", "football"}) {
    const int object = model.find_object(id);
    for (const Vec3& point : sample_points(object_shape(model, scene.initial, object))) {
      INFO(id << " " << point.transpose());
      CHECK(blocked_by_statics(model, eye, point));
    }
  }
  const Region& goal = model.regions[model.find_region("robot_goal")];
  for (const Vec3& point : sample_points(PlacedShape{Shape::box(0.5, 0.2, 0.2), goal.pose, {}})) {
    CHECK(blocked_by_statics(model, eye, point));
  }
}

TEST_CASE("the competitive game: the robot's head shows above the occluder at its repository") {
  const Scene scene = load_scene(kGame);
  const SceneModel& model = *scene.model;
  const int robot = model.find_agent("robot");
  const Vec3 eye = eye_pose(model, scene.initial, model.find_agent("human")).translation();
  std::vector<PlacedShape> shapes;
  append_agent_shapes(model, scene.initial, robot, shapes);
  const int head = model.agents[robot].robot->find_link("head_link");
  for (const PlacedShape& shape : shapes) {
    if (shape.owner.part != head) continue;
    for (const Vec3& point : sample_points(shape))
      CHECK_FALSE(blocked_by_statics(model, eye, point));
  }
}

TEST_CASE("the competitive game: mid-path the human sees the robot's torso over the table") {
  const Scene scene = load_scene(kGame);
  const SceneModel& model = *scene.model;
  WorldState world = scene.initial;
  const int robot = model.find_agent("robot"), human = model.find_agent("human");
  world.agents[robot].base = Pose2{0, 0.9, 0};  // walking from repository to goal
  update_gazes(model, world);
  const Vec3 eye = eye_pose(model, world, human).translation();
  std::vector<PlacedShape> shapes;
  append_agent_shapes(model, world, robot, shapes);
  const int torso = model.agents[robot].robot->find_link("torso_link");
  int clear = 0, total = 0;
  for (const PlacedShape& shape : shapes) {
    if (shape.owner.part != torso) continue;
    for (const Vec3& point : sample_points(shape)) {
      ++total;
      clear += blocked_by_statics(model, eye, point) ? 0 : 1;
    }
  }
  // The table hides the torso's lowest points; the upper half and centre are in view.
  CHECK(clear >= total / 2 + 1);
}

namespace {

// One bad scene: the file, what it shows, and the exact error (place and message) it must give.
struct BadScene {
  std::string case_name;  ///< the behaviour the case pins
  std::string path;
  std::string expected;
  bool first_line_only = false;  ///< compare only the message's first line (no caret lines)
};

// Every loading error, with its exact message and place. A name that was looked up and not found
// is quoted in backticks, and a suggestion ends the message: "; did you mean `X`?".
const std::vector<BadScene> kBadScenes = {
    {"a scene file that does not exist is an input error", kScenes + "no_such_scene.json",
     kScenes + "no_such_scene.json: error: cannot read the scene file: no such file"},
    {"malformed JSON is reported with line, column and a caret", kBad + "malformed.json",
     kBad + "malformed.json:4:24: error: invalid JSON: syntax error while parsing object - "
            "unexpected string literal; expected '}'\n"
            "    {\"id\": \"ball\" \"kind\": \"ball\"}\n"
            "                       ^"},
    // nlohmann throws out_of_range (not parse_error) for it, with no place of its own.
    {"a number too large for a double is invalid JSON at its place, not a crash",
     kBad + "number_overflow.json",
     kBad + "number_overflow.json:3:30: error: invalid JSON: the number 1e400 is too large\n"
            "  \"settings\": {\"frame_rate\": 1e400}\n"
            "                             ^"},
    // 1e154 m is a finite double, but FCL's bounding volumes of such a box overflow and crash.
    {"a number beyond a million is refused at its pointer, before geometry overflows",
     kBad + "huge_number.json",
     kBad + "huge_number.json: error: at /bodies/0/shape/size/2: expected a number from -1000000 "
            "to 1000000, got 1e+154"},
    // 9 agents at depth 5: 1 + 9 + 9*8 + ... + 9*8^4 = 42130 minds.
    {"a mind tree too large to build is refused at the mind depth", kBad + "too_many_minds.json",
     kBad + "too_many_minds.json: error: at /settings/mind_depth: a mind depth of 5 with 9 agents "
            "makes 42130 minds, more than 10000: lower the depth"},
    // nlohmann would stop reading at the NUL and accept the file.
    {"a NUL byte in a JSON file is an error at its place, not the end of the file",
     kBad + "nul_byte.json",
     kBad + "nul_byte.json:4:1: error: invalid JSON: a NUL byte\n?" +
         " and whatever follows {{{\n^"},
    {"a key given twice in one object is an error at that object, not the last one winning",
     kBad + "duplicate_key.json",
     kBad + "duplicate_key.json: error: at /agents/2: the key `range` is given twice (JSON keeps "
            "only the last)"},
    {"a name that is a word of the goal language is refused", kBad + "reserved_name.json",
     kBad + "reserved_name.json: error: at /agents/1/name: `me` is a word of the goal language "
            "and cannot name anything in a scene (goals could not refer to it)"},
    {"a frame rate outside 1 to 1000 frames a second is refused", kBad + "frame_rate_too_high.json",
     kBad +
         "frame_rate_too_high.json: error: at /settings/frame_rate: expected a frame rate from 1 "
         "to 1000 frames a second, got 100000.0"},
    {"a field of the wrong type is reported at its JSON pointer with what was expected",
     kBad + "wrong_type.json",
     kBad +
         "wrong_type.json: error: at /agents/2/fov_deg: expected a positive number, got a string"},
    {"a missing field is reported at the object that lacks it", kBad + "missing_field.json",
     kBad + "missing_field.json: error: at /objects/1: missing field `shape`"},
    {"an unknown field is rejected with the closest known field", kBad + "unknown_field.json",
     kBad + "unknown_field.json: error: at /objects/0/color: unknown field `color`; did you mean "
            "`colour`?"},
    {"an unknown region is rejected with a suggestion", kBad + "unknown_region.json",
     kBad + "unknown_region.json: error: at /objects/2/in: unknown region `shelv`; did you mean "
            "`shelf`?"},
    {"an unknown tracked agent is rejected with a suggestion", kBad + "unknown_track.json",
     kBad + "unknown_track.json: error: at /agents/2/gaze/track: unknown agent `robott`; did you "
            "mean `robot`?"},
    {"an unknown shape type is rejected with the types and a suggestion",
     kBad + "unknown_shape.json",
     kBad + "unknown_shape.json: error: at /objects/0/shape/type: unknown shape type `sphre` "
            "(expected box, cylinder, sphere or capsule); did you mean `sphere`?"},
    {"an unknown posture is rejected with a suggestion among the hand's postures",
     kBad + "unknown_posture.json",
     kBad + "unknown_posture.json: error: at /agents/0/posture/right: hand `right` has no posture "
            "`behnd`; did you mean `behind`?"},
    {"an unknown agent kind is rejected with the kinds and a suggestion",
     kBad + "unknown_agent_kind.json",
     kBad + "unknown_agent_kind.json: error: at /agents/1/kind: unknown agent kind `humam`: "
            "expected `robot` or `human`; did you mean `human`?"},
    {"a hand the holder lacks is rejected (no hand name is close)", kBad + "unknown_hand.json",
     kBad + "unknown_hand.json: error: at /objects/3/held_by/hand: agent `robot` has no hand "
            "`middle`"},
    {"a name used twice is rejected, pointing at the first use", kBad + "duplicate_name.json",
     kBad + "duplicate_name.json: error: at /objects/1/id: the name `shelf` is already used by "
            "the region at /regions/1/name"},
    {"a visibility threshold out of (0, 1] is rejected with the range", kBad + "bad_threshold.json",
     kBad + "bad_threshold.json: error: at /settings/visibility_threshold: expected a fraction "
            "in (0, 1], got 1.5"},
    {"a joint value out of its limits is rejected with the limits",
     kBad + "joint_out_of_limits.json",
     kBad + "joint_out_of_limits.json: error: at /agents/0/joints/left_elbow: value 3.0 is "
            "outside the joint's limits [0, 2.4]"},
    {"a root agent that is not a robot is rejected", kBad + "root_not_robot.json",
     kBad + "root_not_robot.json: error: at /settings/root_agent: the root agent `sally` must "
            "be a robot"},
    {"an object with two placements is rejected", kBad + "two_placements.json",
     kBad + "two_placements.json: error: at /objects/1: object `can`: give exactly one of "
            "`pose`, `in` (a region) and `held_by`"},
    {"a robot whose URDF is missing fails at the scene's urdf field", kBad + "missing_urdf.json",
     kBad +
         "missing_urdf.json: error: at /agents/0/urdf: cannot read "
         "`../../../../robots/mobile_manipulator/no_such_robot.urdf` (" +
         SELFSIM_SOURCE_DIR + "/robots/mobile_manipulator/no_such_robot.urdf): no such file"},
    {"a robot whose URDF does not parse fails with the URDF's place", kBad + "bad_urdf.json",
     kBad + "robot_unclosed.urdf:49:59: error: invalid URDF: malformed XML: Failed to read "
            "Element name",
     true},
};

}  // namespace

TEST_CASE("every bad scene fails with its exact message and place") {
  for (const BadScene& bad : kBadScenes) {
    DYNAMIC_SECTION(bad.case_name) {
      const std::string message = load_error(bad.path);
      CHECK((bad.first_line_only ? message.substr(0, message.find('\n')) : message) ==
            bad.expected);
    }
  }
}
