// Robots with collision meshes and an SRDF (tests/data/robots/mesh_manipulator): meshes read by
// Assimp, scaled and centred, shared; package:// through the package path; the SRDF's postures,
// arms and disabled pairs; bad meshes, packages and SRDFs as placed errors.
#include <stdlib.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "dsl/diagnostics.hpp"
#include "engine/model/mesh.hpp"
#include "engine/model/robot_model.hpp"

using namespace selfsim;

namespace {

const std::string kRobots = std::string(SELFSIM_SOURCE_DIR) + "/tests/data/robots";
const std::string kUrdfDir = kRobots + "/mesh_manipulator/urdf/";

RobotLoadOptions with_packages() {
  RobotLoadOptions options;
  options.packages.directories = {kRobots};
  options.packages.use_environment = false;
  return options;
}

std::shared_ptr<const RobotModel> mesh_robot() {
  static const auto model =
      RobotModel::load(kUrdfDir + "robot.urdf", kUrdfDir + "robot.sidecar.json", with_packages());
  return model;
}

const LinkShape& link_shape(const RobotModel& robot, const std::string& link) {
  const int index = robot.find_link(link);
  REQUIRE(index >= 0);
  REQUIRE(robot.links()[index].shapes.size() == 1);
  return robot.links()[index].shapes[0];
}

std::string load_error(const std::string& urdf, const std::string& sidecar,
                       const RobotLoadOptions& options) {
  try {
    RobotModel::load(urdf, sidecar, options);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// A scratch folder with a copy of the mesh robot, whose files a test then spoils.
struct Scratch {
  std::filesystem::path dir;
  Scratch() {
    dir = std::filesystem::temp_directory_path() /
          ("selfsim_meshes_" + std::to_string(::getpid()) + "_" + std::to_string(counter()++));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::filesystem::copy(kRobots + "/mesh_manipulator", dir / "mesh_manipulator",
                          std::filesystem::copy_options::recursive);
  }
  ~Scratch() { std::filesystem::remove_all(dir); }
  static int& counter() {
    static int n = 0;
    return n;
  }
  std::string path(const std::string& relative) const {
    return (dir / "mesh_manipulator" / relative).string();
  }
  void write(const std::string& relative, const std::string& text) const {
    std::ofstream(path(relative), std::ios::binary) << text;
  }
  // Replaces `from` by `to` in the file (which must hold it).
  void edit(const std::string& relative, const std::string& from, const std::string& to) const {
    std::ifstream in(path(relative), std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    write(relative, text);
  }
  RobotLoadOptions options() const {
    RobotLoadOptions o;
    o.packages.directories = {dir.string()};
    o.packages.use_environment = false;
    return o;
  }
  std::string error() const {
    return load_error(path("urdf/robot.urdf"), path("urdf/robot.sidecar.json"), options());
  }
};

}  // namespace

TEST_CASE("STL, COLLADA and OBJ meshes load scaled, centred on their boxes, in link frames",
          "[mesh]") {
  const RobotModel& robot = *mesh_robot();
  // The torso's STL spans z 0 to 0.95 in its file: the shape is centred, the origin moved up.
  const LinkShape& torso = link_shape(robot, "torso_link");
  REQUIRE(torso.shape.kind == ShapeKind::kMesh);
  CHECK(torso.shape.mesh->triangles.size() == 12);
  CHECK(torso.shape.size.isApprox(Vec3(0.25, 0.40, 0.95), 1e-6));
  CHECK(torso.origin.translation().isApprox(Vec3(0, 0, 0.475), 1e-6));
  // The head's COLLADA is in centimetres: 24 cm is 0.24 m.
  const LinkShape& head = link_shape(robot, "head_link");
  REQUIRE(head.shape.kind == ShapeKind::kMesh);
  CHECK(head.shape.size.isApprox(Vec3(0.24, 0.24, 0.24), 1e-5));
  // The forearms' OBJ is ten times too large and scaled by 0.1.
  const LinkShape& left = link_shape(robot, "left_forearm_link");
  const LinkShape& right = link_shape(robot, "right_forearm_link");
  CHECK(left.shape.size.isApprox(Vec3(0.08, 0.08, 0.28), 1e-6));
  // One file at one scale is read once, and its triangles shared by both links.
  CHECK(left.shape.mesh == right.shape.mesh);
  CHECK(left.shape.mesh->source == "../meshes/forearm.obj");
  // Every vertex lies within the box the shape reports.
  for (const Vec3& v : torso.shape.mesh->vertices) {
    CHECK((v.cwiseAbs() - torso.shape.size / 2).maxCoeff() <= 1e-9);
  }
}

TEST_CASE("an SRDF beside the URDF gives the hands their arms and the robot its postures",
          "[srdf]") {
  const RobotModel& robot = *mesh_robot();
  CHECK(robot.srdf_path() == kUrdfDir + "robot.srdf");
  const int left = robot.find_hand("left");
  const int right = robot.find_hand("right");
  REQUIRE(left >= 0);
  REQUIRE(right >= 0);
  // The sidecar names neither link nor arm: the end effectors and their groups do (the right
  // one names no parent group: the group whose chain ends at its link is its arm).
  CHECK(robot.hands()[left].link == robot.find_link("left_hand_link"));
  CHECK(robot.hands()[right].link == robot.find_link("right_hand_link"));
  const std::vector<std::string> names = robot.moving_joint_names();
  std::vector<std::string> right_arm;
  for (int q : robot.hands()[right].arm_q_indices) right_arm.push_back(names[q]);
  CHECK(right_arm == std::vector<std::string>{"right_shoulder_pitch", "right_shoulder_roll",
                                              "right_shoulder_yaw", "right_elbow"});
  // Group states are postures of every hand whose whole arm they set: "home" of the group of
  // both arms is a posture of each hand.
  for (const std::string& name : {"home", "front", "side", "behind"}) {
    INFO(name);
    CHECK(robot.find_posture(left, name) >= 0);
    CHECK(robot.find_posture(right, name) >= 0);
  }
  const RobotPosture& front = robot.postures()[robot.find_posture(left, "front")];
  CHECK(front.arm_values == std::vector<double>{0.5, 0.05, -0.45, 1.3});
  // disable_collisions is an allowed pair.
  const int head = robot.find_link("head_link");
  const int torso = robot.find_link("torso_link");
  const auto& allowed = robot.allowed_collisions();
  CHECK(std::find(allowed.begin(), allowed.end(),
                  std::make_pair(std::min(head, torso), std::max(head, torso))) != allowed.end());
}

TEST_CASE("package:// is found through ROS_PACKAGE_PATH, and its absence names the package",
          "[mesh]") {
  const std::string urdf = kUrdfDir + "robot.urdf";
  const std::string sidecar = kUrdfDir + "robot.sidecar.json";
  RobotLoadOptions from_environment;
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + kRobots).c_str(), 1);
  CHECK(load_error(urdf, sidecar, from_environment) == "");
  // A package path naming the package's own folder finds it too.
  RobotLoadOptions itself;
  itself.packages.directories = {kRobots + "/mesh_manipulator"};
  itself.packages.use_environment = false;
  CHECK(load_error(urdf, sidecar, itself) == "");
  ::unsetenv("ROS_PACKAGE_PATH");
  const std::string message = load_error(urdf, sidecar, from_environment);
  CHECK(message == urdf +
                       ":31: error: link `torso_link`: mesh "
                       "`package://mesh_manipulator/meshes/torso.stl`: package `mesh_manipulator` "
                       "not found (no package path: give --package-path DIR or set "
                       "ROS_PACKAGE_PATH)");
  RobotLoadOptions elsewhere;
  elsewhere.packages.directories = {"/nonexistent"};
  elsewhere.packages.use_environment = false;
  CHECK(load_error(urdf, sidecar, elsewhere)
            .find("package `mesh_manipulator` not found in the "
                  "package path (`/nonexistent`)") != std::string::npos);
}

TEST_CASE("a package is found by its package.xml below a workspace folder", "[mesh]") {
  const Scratch scratch;
  const std::filesystem::path workspace = scratch.dir / "ws";
  std::filesystem::create_directories(workspace / "src" / "robots");
  std::filesystem::rename(scratch.dir / "mesh_manipulator",
                          workspace / "src" / "robots" / "mesh_manipulator");
  const std::string base = (workspace / "src" / "robots" / "mesh_manipulator" / "urdf").string();
  RobotLoadOptions options;
  options.packages.directories = {workspace.string()};
  options.packages.use_environment = false;
  CHECK(load_error(base + "/robot.urdf", base + "/robot.sidecar.json", options) == "");
}

TEST_CASE("a file:// URI names a mesh by its path", "[mesh]") {
  const Scratch scratch;
  scratch.edit("urdf/robot.urdf", "package://mesh_manipulator/meshes/torso.stl",
               "file://" + scratch.path("meshes/torso.stl"));
  CHECK(scratch.error() == "");
}

TEST_CASE("bad meshes are errors at the mesh's URDF line naming the file", "[mesh]") {
  const std::string place_prefix =
      "robot.urdf:31: error: link `torso_link`: mesh "
      "`package://mesh_manipulator/meshes/torso.stl`: cannot read `";
  SECTION("an empty file") {
    const Scratch scratch;
    scratch.write("meshes/torso.stl", "");
    const std::string message = scratch.error();
    CHECK(message == scratch.path("urdf/") + place_prefix + scratch.path("meshes/torso.stl") +
                         "`: the file is empty");
  }
  SECTION("a file that is no mesh") {
    const Scratch scratch;
    scratch.write("meshes/torso.stl", "this is not a mesh\n");
    const std::string message = scratch.error();
    INFO(message);
    CHECK(message.rfind(scratch.path("urdf/") + place_prefix, 0) == 0);
  }
  SECTION("a mesh without triangles") {
    const Scratch scratch;
    scratch.write("meshes/torso.stl", "solid empty\nendsolid empty\n");
    const std::string message = scratch.error();
    INFO(message);
    CHECK(message.rfind(scratch.path("urdf/") + place_prefix, 0) == 0);
    CHECK((message.find("no triangles") != std::string::npos ||
           message.find("Assimp") != std::string::npos));
  }
  SECTION("a missing file") {
    const Scratch scratch;
    std::filesystem::remove(scratch.path("meshes/torso.stl"));
    CHECK(scratch.error() == scratch.path("urdf/") + place_prefix +
                                 scratch.path("meshes/torso.stl") + "`: no such file");
  }
  SECTION("an OBJ whose face names a vertex it lacks: the OBJ's line too") {
    const Scratch scratch;
    scratch.edit("meshes/forearm.obj", "f 2 8 4", "f 2 9 4");
    const std::string message = scratch.error();
    INFO(message);
    CHECK(message.find("link `left_forearm_link`: mesh `../meshes/forearm.obj`: cannot read `" +
                       scratch.path("urdf/../meshes/forearm.obj") +
                       "`: line 21: a face names vertex 9, but the file has 8") !=
          std::string::npos);
  }
  SECTION("a scale that is not positive") {
    const Scratch scratch;
    scratch.edit("urdf/robot.urdf", "scale=\"0.1 0.1 0.1\"", "scale=\"0.1 0 0.1\"");
    const std::string message = scratch.error();
    INFO(message);
    CHECK(message.find("link `left_forearm_link`: mesh `../meshes/forearm.obj`: the scale must "
                       "be above 0") != std::string::npos);
  }
}

TEST_CASE("bad SRDFs are errors at their line and column", "[srdf]") {
  const auto srdf_error = [](const std::string& from, const std::string& to) {
    const Scratch scratch;
    scratch.edit("urdf/robot.srdf", from, to);
    const std::string all = scratch.error();
    const std::string message = all.substr(0, all.find('\n'));  // FILE:LINE:COL: error: ...
    const std::string srdf = scratch.path("urdf/robot.srdf");
    return message.rfind(srdf, 0) == 0 ? message.substr(srdf.size()) : message;
  };
  CHECK(
      srdf_error("link2=\"torso_link\"", "link2=\"torso_lnk\"") ==
      ":65:41: error: invalid SRDF: the URDF has no link `torso_lnk`; did you mean `torso_link`?");
  CHECK(srdf_error("<group name=\"arms\">", "<group name=\"arms\"")
            .rfind(":11: error: invalid SRDF: malformed XML: ", 0) == 0);
  CHECK(srdf_error("<disable_collisions", "<disable_colisions") ==
        ":65:3: error: invalid SRDF: selfsim reads <group>, <group_state>, <end_effector>, "
        "<disable_collisions>, <virtual_joint>, <passive_joint> and <link_sphere_approximation>, "
        "not <disable_colisions>");
  CHECK(srdf_error("<joint name=\"left_elbow\" value=\"1.3\"/>",
                   "<joint name=\"left_elbow\" value=\"9\"/>") ==
        ":31:5: error: invalid SRDF: value 9 is outside the limits of joint `left_elbow` [0, 2.4]");
  CHECK(srdf_error("reason=\"Adjacent\"", "why=\"Adjacent\"") ==
        ":65:60: error: invalid SRDF: <disable_collisions> has no attribute `why` selfsim reads");
}

TEST_CASE("a hand on a link with no end effector takes the SRDF group whose chain ends there",
          "[srdf]") {
  // A MoveIt config of a bare arm has a group (`manipulator`: a chain from base_link to tool0)
  // and no end effector; the sidecar names the hand's link and leaves the arm to the SRDF.
  const Scratch scratch;
  scratch.edit("urdf/robot.srdf", "<end_effector name=\"left\"", "<!-- <end_effector name=\"l\"");
  scratch.edit("urdf/robot.srdf", "parent_group=\"left_arm\"/>", "parent_group=\"left_arm\"/> -->");
  scratch.edit("urdf/robot.sidecar.json", "{\"name\": \"left\",",
               "{\"name\": \"left\", \"link\": \"left_hand_link\",");
  const auto robot = RobotModel::load(scratch.path("urdf/robot.urdf"),
                                      scratch.path("urdf/robot.sidecar.json"), scratch.options());
  const std::vector<std::string> names = robot->moving_joint_names();
  std::vector<std::string> left_arm;
  for (int q : robot->hands()[robot->find_hand("left")].arm_q_indices) left_arm.push_back(names[q]);
  CHECK(left_arm == std::vector<std::string>{"left_shoulder_pitch", "left_shoulder_roll",
                                             "left_shoulder_yaw", "left_elbow"});
  CHECK(robot->find_posture(robot->find_hand("left"), "front") >= 0);
  // No group ends there either: the message says what to write, and which joints there are.
  scratch.edit("urdf/robot.srdf", "tip_link=\"left_hand_link\"", "tip_link=\"left_forearm_link\"");
  CHECK(scratch.error() ==
        scratch.path("urdf/robot.sidecar.json") +
            ": error: at /hands/0: hand `left` needs `arm_joints`: no group of the SRDF (" +
            scratch.path("urdf/robot.srdf") +
            ") has a chain that ends at link `left_hand_link`; list the arm's moving joints, "
            "shoulder first (between the root and that link: `left_shoulder_pitch`, "
            "`left_shoulder_roll`, `left_shoulder_yaw`, `left_elbow`)");
}

TEST_CASE("a posture both the sidecar and the SRDF define is refused", "[srdf]") {
  const Scratch scratch;
  scratch.edit("urdf/robot.sidecar.json", "\"home\": {",
               "\"postures\": {\"left\": {\"front\": [0, 0, 0, 0]}},\n  \"home\": {");
  const std::string message = scratch.error();
  CHECK(message == scratch.path("urdf/robot.sidecar.json") +
                       ": error: at /postures/left/front: posture `front` of hand `left` is also "
                       "a group state of the SRDF `" +
                       scratch.path("urdf/robot.srdf") + "`: give it in one place");
}

TEST_CASE("a sidecar hand on another link than its SRDF end effector is refused", "[srdf]") {
  const Scratch scratch;
  scratch.edit("urdf/robot.sidecar.json", "{\"name\": \"left\",",
               "{\"name\": \"left\", \"link\": \"left_forearm_link\",");
  const std::string message = scratch.error();
  INFO(message);
  CHECK(message.find("at /hands/0/link: hand `left` is on link `left_forearm_link` but the "
                     "SRDF's end effector `left`") != std::string::npos);
}
