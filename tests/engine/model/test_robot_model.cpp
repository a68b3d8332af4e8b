// The robot model: URDF and sidecar loading, forward kinematics against hand-computed
// transforms, the named postures checked geometrically, and loading errors.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dsl/diagnostics.hpp"
#include "engine/model/robot_model.hpp"

using namespace selfsim;

namespace {

const std::string kRobotDir = std::string(SELFSIM_SOURCE_DIR) + "/robots/mobile_manipulator/";
const std::string kBadDir = std::string(SELFSIM_SOURCE_DIR) + "/tests/data/scenes/bad/";

std::shared_ptr<const RobotModel> robot() {
  static const auto model =
      RobotModel::load(kRobotDir + "robot.urdf", kRobotDir + "robot.sidecar.json");
  return model;
}

int q_of(const RobotModel& model, const std::string& joint) {
  for (const RobotJoint& j : model.joints()) {
    if (j.name == joint) return j.q_index;
  }
  FAIL("no joint " << joint);
  return -1;
}

std::vector<Pose> fk(const RobotModel& model, const Eigen::VectorXd& q, Pose2 base = {}) {
  std::vector<Pose> links;
  forward_kinematics(model, base, q, links);
  return links;
}

Vec3 grasp_point(const RobotModel& model, const std::vector<Pose>& links, int hand) {
  return (links[model.hands()[hand].link] * model.hands()[hand].grasp).translation();
}

Eigen::VectorXd posture_q(const RobotModel& model, const std::string& hand,
                          const std::string& posture) {
  Eigen::VectorXd q = model.home();
  const int index = model.find_posture(model.find_hand(hand), posture);
  REQUIRE(index >= 0);
  apply_posture(model, index, q);
  return q;
}

// Torso box in the base frame (from the URDF): x in +-0.125, y in +-0.2, z in [0.25, 1.2].
constexpr double kTorsoFront = 0.125, kTorsoHalfWidth = 0.2, kTorsoBottom = 0.25, kTorsoTop = 1.2;

// Distance from a point (base frame) to the torso box.
double distance_to_torso(const Vec3& point) {
  const Vec3 centre(0, 0, (kTorsoBottom + kTorsoTop) / 2);
  const Vec3 half(kTorsoFront, kTorsoHalfWidth, (kTorsoTop - kTorsoBottom) / 2);
  return ((point - centre).cwiseAbs() - half).cwiseMax(0).norm();
}

std::string load_error(const std::string& urdf, const std::string& sidecar) {
  try {
    RobotModel::load(urdf, sidecar);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("the robot has a mobile base, torso, head and two four-joint arms") {
  const RobotModel& model = *robot();
  CHECK(model.name() == "mobile_manipulator");
  CHECK(model.links()[0].name == "base_link");
  CHECK(model.dof() == 10);
  REQUIRE(model.hands().size() == 2);
  CHECK(model.hands()[0].name == "left");
  CHECK(model.hands()[1].name == "right");
  for (const RobotHand& hand : model.hands()) {
    REQUIRE(hand.arm_q_indices.size() == 4);
    for (int q : hand.arm_q_indices) {
      const RobotJoint& joint = model.joint_for_q(q);
      CHECK(joint.type == RobotJoint::Type::kRevolute);
      CHECK(joint.lower < joint.upper);
      CHECK(joint.max_velocity > 0);
    }
  }
  // Joints are stored parents first, so one pass computes every link.
  for (const RobotJoint& joint : model.joints()) {
    const int parent_joint = model.links()[joint.parent_link].parent_joint;
    if (parent_joint >= 0) CHECK(&model.joints()[parent_joint] < &joint);
  }
  for (const RobotLink& link : model.links()) {
    for (const LinkShape& shape : link.shapes) CHECK(shape.shape.kind != ShapeKind::kCapsule);
  }
}

TEST_CASE("the robot is about 1.5 m tall with a torso 0.4 m wide") {
  const RobotModel& model = *robot();
  const std::vector<Pose> links = fk(model, Eigen::VectorXd::Zero(model.dof()));
  const int head = model.find_link("head_link");
  const Vec3 head_centre = links[head] * model.links()[head].shapes[0].origin.translation();
  const double top = head_centre.z() + model.links()[head].shapes[0].shape.radius;
  CHECK(top == Approx(1.52).margin(1e-9));
  const int torso = model.find_link("torso_link");
  CHECK(model.links()[torso].shapes[0].shape.size.y() == Approx(0.40));
}

TEST_CASE("forward kinematics at zero joints matches the URDF's offsets") {
  const RobotModel& model = *robot();
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  // Base at (1, 2) facing +y: the body's +y (left) points to world -x.
  const std::vector<Pose> links = fk(model, q, Pose2{1, 2, M_PI / 2});
  const Pose& left_hand = links[model.find_link("left_hand_link")];
  // Shoulder at (0, 0.26, 0.25 + 0.85) in the base; the arm hangs 0.30 + 0.28 straight down.
  CHECK(left_hand.translation().isApprox(Vec3(1 - 0.26, 2, 1.10 - 0.58), 1e-9));
  CHECK(left_hand.linear().isApprox(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix(),
                                    1e-9));
  const Pose& right_hand = links[model.find_link("right_hand_link")];
  CHECK(right_hand.translation().isApprox(Vec3(1 + 0.26, 2, 0.52), 1e-9));
}

TEST_CASE("shoulder pitch of +90 degrees raises the arm straight forward") {
  const RobotModel& model = *robot();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  q[q_of(model, "left_shoulder_pitch")] = M_PI / 2;
  const std::vector<Pose> links = fk(model, q);
  CHECK(links[model.find_link("left_forearm_link")].translation().isApprox(Vec3(0.30, 0.26, 1.10),
                                                                           1e-9));
  CHECK(grasp_point(model, links, 0).isApprox(Vec3(0.30 + 0.28 + 0.11, 0.26, 1.10), 1e-9));
}

TEST_CASE("an elbow of +90 degrees points the forearm forward from the hanging upper arm") {
  const RobotModel& model = *robot();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  q[q_of(model, "right_elbow")] = M_PI / 2;
  const std::vector<Pose> links = fk(model, q);
  CHECK(grasp_point(model, links, 1).isApprox(Vec3(0.39, -0.26, 0.80), 1e-9));
}

TEST_CASE("positive shoulder roll lifts either arm outward (mirrored axes)") {
  const RobotModel& model = *robot();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  q[q_of(model, "left_shoulder_roll")] = 0.5;
  q[q_of(model, "right_shoulder_roll")] = 0.5;
  const std::vector<Pose> links = fk(model, q);
  const double out = 0.58 * std::sin(0.5), down = 0.58 * std::cos(0.5);
  CHECK(links[model.find_link("left_hand_link")].translation().isApprox(
      Vec3(0, 0.26 + out, 1.10 - down), 1e-9));
  CHECK(links[model.find_link("right_hand_link")].translation().isApprox(
      Vec3(0, -0.26 - out, 1.10 - down), 1e-9));
}

TEST_CASE("shoulder yaw turns a bent forearm about the upper arm") {
  const RobotModel& model = *robot();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  q[q_of(model, "left_elbow")] = M_PI / 2;
  q[q_of(model, "left_shoulder_yaw")] = -M_PI / 2;  // inward for the left arm
  const std::vector<Pose> links = fk(model, q);
  CHECK(grasp_point(model, links, 0).isApprox(Vec3(0, 0.26 - 0.39, 0.80), 1e-9));
}

TEST_CASE("the eyes sit in the head and turn with head pan and tilt") {
  const RobotModel& model = *robot();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dof());
  q[q_of(model, "head_pan")] = M_PI / 2;
  std::vector<Pose> links = fk(model, q);
  Pose eye = links[model.eyes().link] * model.eyes().offset;
  // Head frame at 0.25 + 0.95 + 0.10; eye offset (0.10, 0, 0.12) turned to face +y.
  CHECK(eye.translation().isApprox(Vec3(0, 0.10, 1.42), 1e-9));
  CHECK(eye.linear().col(0).isApprox(Vec3::UnitY(), 1e-9));
  q[q_of(model, "head_pan")] = 0;
  q[q_of(model, "head_tilt")] = 0.4;
  links = fk(model, q);
  eye = links[model.eyes().link] * model.eyes().offset;
  CHECK(eye.linear().col(0).isApprox(Vec3(std::cos(0.4), 0, -std::sin(0.4)), 1e-9));
}

TEST_CASE("every hand has the postures home, front, side and behind within limits") {
  const RobotModel& model = *robot();
  for (const char* hand : {"left", "right"}) {
    for (const char* posture : {"home", "front", "side", "behind"}) {
      INFO(hand << " " << posture);
      CHECK(model.find_posture(model.find_hand(hand), posture) >= 0);
    }
  }
  for (int q = 0; q < model.dof(); ++q) {
    CHECK(model.home()[q] >= model.joint_for_q(q).lower);
    CHECK(model.home()[q] <= model.joint_for_q(q).upper);
  }
}

TEST_CASE("in the front posture the held object is in front of the chest") {
  const RobotModel& model = *robot();
  for (int hand = 0; hand < 2; ++hand) {
    const Vec3 grasp =
        grasp_point(model, fk(model, posture_q(model, model.hands()[hand].name, "front")), hand);
    INFO(grasp.transpose());
    CHECK(grasp.x() > kTorsoFront + 0.2);
    CHECK(std::abs(grasp.y()) < kTorsoHalfWidth);
    CHECK(grasp.z() > 0.8);
    CHECK(grasp.z() < kTorsoTop);
  }
}

TEST_CASE("in the behind posture the held object is behind the torso's back plane") {
  const RobotModel& model = *robot();
  for (int hand = 0; hand < 2; ++hand) {
    const Vec3 grasp =
        grasp_point(model, fk(model, posture_q(model, model.hands()[hand].name, "behind")), hand);
    INFO(grasp.transpose());
    // Behind the back and within the torso's silhouette seen from the front.
    CHECK(grasp.x() < -kTorsoFront - 0.1);
    CHECK(std::abs(grasp.y()) < kTorsoHalfWidth - 0.1);
    CHECK(grasp.z() > kTorsoBottom + 0.2);
    CHECK(grasp.z() < kTorsoTop - 0.2);
  }
}

TEST_CASE("in the side posture the held object hangs beside the hip within the torso's depth") {
  const RobotModel& model = *robot();
  for (int hand = 0; hand < 2; ++hand) {
    const Vec3 grasp =
        grasp_point(model, fk(model, posture_q(model, model.hands()[hand].name, "side")), hand);
    INFO(grasp.transpose());
    const double side = hand == 0 ? 1 : -1;
    CHECK(side * grasp.y() > kTorsoHalfWidth + 0.1);
    CHECK(std::abs(grasp.x()) < kTorsoFront);
    CHECK(grasp.z() > kTorsoBottom);
    CHECK(grasp.z() < 0.6);
  }
}

TEST_CASE("no posture puts the forearm or hand into the torso") {
  const RobotModel& model = *robot();
  for (const RobotPosture& posture : model.postures()) {
    Eigen::VectorXd q = model.home();
    apply_posture(model, static_cast<int>(&posture - &model.postures()[0]), q);
    const std::vector<Pose> links = fk(model, q);
    const RobotHand& hand = model.hands()[posture.hand];
    const Pose& forearm = links[model.find_link(hand.name + "_forearm_link")];
    double clearance = 1e9;
    // Sample the forearm's axis and the hand down to the grasp point (radius 0.04).
    for (int k = 0; k <= 50; ++k) {
      const Vec3 point = forearm * Vec3(0, 0, -(0.28 + 0.11) * k / 50.0);
      clearance = std::min(clearance, distance_to_torso(point) - 0.04);
    }
    INFO(hand.name << " " << posture.name);
    CHECK(clearance > 0.02);
  }
}

TEST_CASE("adjacent links and the sidecar's pairs are allowed to touch") {
  const RobotModel& model = *robot();
  auto allowed = [&](const std::string& a, const std::string& b) {
    const int i = model.find_link(a), j = model.find_link(b);
    const std::pair<int, int> pair{std::min(i, j), std::max(i, j)};
    for (const auto& p : model.allowed_collisions()) {
      if (p == pair) return true;
    }
    return false;
  };
  CHECK(allowed("base_link", "torso_link"));
  CHECK(allowed("left_upper_arm_link", "torso_link"));  // through shapeless shoulder links
  CHECK(allowed("left_forearm_link", "left_hand_link"));
  CHECK(allowed("head_link", "torso_link"));  // from the sidecar
  CHECK_FALSE(allowed("left_hand_link", "torso_link"));
  CHECK_FALSE(allowed("left_hand_link", "right_hand_link"));
}

namespace {

// One bad robot: the URDF and sidecar, what the case shows, and the exact error it must give.
struct BadRobot {
  std::string case_name;  ///< the behaviour the case pins
  std::string urdf;
  std::string sidecar;
  std::string expected;
};

const std::string kSidecar = kRobotDir + "robot.sidecar.json";
const std::string kUrdf = kRobotDir + "robot.urdf";

// Every robot loading error whose whole message is pinned, with its place.
const std::vector<BadRobot> kBadRobots = {
    {"a missing URDF file is a clear input error", kBadDir + "no_such_robot.urdf", kSidecar,
     kBadDir + "no_such_robot.urdf: error: cannot read the URDF file: no such file"},
    {"a URDF collision size that is not a positive length is an input error at its link",
     kBadDir + "robot_negative_radius.urdf", kSidecar,
     kBadDir + "robot_negative_radius.urdf:7: error: link `base_link`: collision cylinder radius "
               "must be a length above 0 and at most 100 m, got -0.28: give the shape a size, or "
               "remove the <collision> element if the link should collide with nothing"},
    {"a collision shape of no size says what to write instead", kBadDir + "robot_zero_length.urdf",
     kSidecar,
     kBadDir + "robot_zero_length.urdf:7: error: link `base_link`: collision cylinder length "
               "must be a length above 0 and at most 100 m, got 0: give the shape a size, or "
               "remove the <collision> element if the link should collide with nothing"},
    // urdfdom logs a cylinder without a radius as an error and loads the link without its
    // collision.
    {"an error urdfdom logs while carrying on is an input error, not a dropped collision",
     kBadDir + "robot_no_radius.urdf", kSidecar,
     kBadDir + "robot_no_radius.urdf:7: error: invalid URDF: Cylinder shape must have both length "
               "and radius attributes (link `base_link`)"},
    {"a URDF number that is not a decimal is refused at its attribute before urdfdom reads it",
     kBadDir + "robot_nan_radius.urdf", kSidecar,
     kBadDir +
         "robot_nan_radius.urdf:14:27: error: invalid URDF: link `base_link`: <cylinder> "
         "attribute `radius`: not a decimal number, got `nan`\n"
         "      <geometry><cylinder radius=\"nan\" length=\"0.25\"/></geometry>\n" +
         std::string(26, ' ') + "^"},
    {"a xacro file given as a URDF is refused at its first xacro element, not read in part",
     kBadDir + "robot_xacro.urdf", kSidecar,
     kBadDir +
         "robot_xacro.urdf:7:3: error: invalid URDF: <xacro:property>: this is xacro, not URDF: "
         "expand it first (`xacro FILE.urdf.xacro > FILE.urdf`, with its arguments) and give the "
         "expanded file\n"
         "  <xacro:property name=\"base_radius\" value=\"0.28\"/>\n"
         "  ^"},
    {"a xacro expression left in a URDF is refused at its attribute",
     kBadDir + "robot_xacro_expression.urdf", kSidecar,
     kBadDir +
         "robot_xacro_expression.urdf:14:23: error: invalid URDF: <mesh> attribute `filename` "
         "holds `$(find mobile_manipulator)/meshes/base.stl`: this is xacro, not URDF: expand it "
         "first (`xacro FILE.urdf.xacro > FILE.urdf`, with its arguments) and give the expanded "
         "file\n"
         "      <geometry><mesh filename=\"$(find "
         "mobile_manipulator)/meshes/base.stl\"/></geometry>\n" +
         std::string(22, ' ') + "^"},
    // urdfdom would tie a loop's links to each other and never free them (found by fuzz_urdf).
    {"a joint whose parent is its child is refused at its <child>",
     kBadDir + "robot_joint_self_loop.urdf", kSidecar,
     kBadDir + "robot_joint_self_loop.urdf:54:5: error: invalid URDF: joint `head_tilt`: its "
               "parent and child are the same link `head_link`: a robot's links form a tree"
               "\n    <child link=\"head_link\"/>\n    ^"},
    {"joints leading round in a loop are refused at the <child> that closes it",
     kBadDir + "robot_joint_loop.urdf", kSidecar,
     kBadDir + "robot_joint_loop.urdf:54:5: error: invalid URDF: joint `head_tilt`: the joints "
               "lead round in a loop through link `head_link`: a robot's links form a tree"
               "\n    <child link=\"head_link\"/>\n    ^"},
    {"a link that is the child of two joints is refused at the second <child>",
     kBadDir + "robot_two_parents.urdf", kSidecar,
     kBadDir + "robot_two_parents.urdf:206:5: error: invalid URDF: joint `right_wrist`: link "
               "`right_hand_link` is already the child of joint `left_wrist`: a link has one "
               "parent joint\n    <child link=\"right_hand_link\"/>\n    ^"},
    {"a URDF nested too deeply for TinyXML's recursion is refused before it is parsed",
     kBadDir + "robot_deep.urdf", kSidecar,
     kBadDir + "robot_deep.urdf:5: error: invalid URDF: elements nested more than 100 deep"},
    {"a URDF with a NUL byte is refused at its line (TinyXML would stop reading there)",
     kBadDir + "robot_nul.urdf", kSidecar,
     kBadDir + "robot_nul.urdf:7: error: invalid URDF: the file contains a NUL byte"},
    {"a URDF with bytes that are not UTF-8 is an input error at the first of them",
     kBadDir + "robot_not_utf8.urdf", kSidecar,
     kBadDir + "robot_not_utf8.urdf:6:19: error: the text is not UTF-8 (byte 0xE9)"},
    {"a URDF that is not well-formed XML is an input error at its line and column",
     kBadDir + "robot_unclosed.urdf", kSidecar,
     kBadDir +
         "robot_unclosed.urdf:49:59: error: invalid URDF: malformed XML: Failed to read Element "
         "name\n"
         "    <inertial><origin xyz=\"0 0 0.05\"/><mass value=\"0.5\"/><inertia\n" +
         std::string(58, ' ') + "^"},
    {"a collision mesh that is not there is an error at the mesh's line naming the file",
     kBadDir + "robot_mesh.urdf", kSidecar,
     kBadDir + "robot_mesh.urdf:12: error: link `hand_link`: mesh `hand.stl`: cannot read `" +
         kBadDir + "hand.stl`: no such file"},
    {"floating joints are rejected with their line", kBadDir + "robot_floating.urdf", kSidecar,
     kBadDir + "robot_floating.urdf:5: error: joint `world_joint`: only revolute, continuous, "
               "prismatic and fixed joints are supported (the base's planar pose is the agent's "
               "base, not a joint)"},
    {"a sidecar naming a link the URDF lacks fails at its JSON pointer with a suggestion", kUrdf,
     kBadDir + "sidecar_unknown_link.json",
     kBadDir + "sidecar_unknown_link.json: error: at /hands/1/link: the URDF has no link "
               "`right_hnd_link`; did you mean `right_hand_link`?"},
    {"a sidecar naming a joint the URDF lacks fails at its JSON pointer", kUrdf,
     kBadDir + "sidecar_unknown_joint.json",
     kBadDir + "sidecar_unknown_joint.json: error: at /hands/0/arm_joints/3: the URDF has no joint "
               "`left_wrist_roll`"},
    {"a posture with the wrong number of values is rejected", kUrdf,
     kBadDir + "sidecar_posture_count.json",
     kBadDir +
         "sidecar_posture_count.json: error: at /postures/left/front: expected 4 joint values "
         "(one per arm joint of hand `left`), got 3"},
};

}  // namespace

TEST_CASE("every bad robot fails with its exact message and place") {
  for (const BadRobot& bad : kBadRobots) {
    DYNAMIC_SECTION(bad.case_name) { CHECK(load_error(bad.urdf, bad.sidecar) == bad.expected); }
  }
}

TEST_CASE("a URDF joint naming a missing link is an input error at the joint") {
  // urdfdom names only the file; the joint it names is found in the document for the line.
  const std::string message =
      load_error(kBadDir + "robot_missing_link.urdf", kRobotDir + "robot.sidecar.json");
  INFO(message);
  CHECK(message.rfind(kBadDir + "robot_missing_link.urdf:111: error: invalid URDF: ", 0) == 0);
  CHECK(message.find("(joint `left_elbow`)") != std::string::npos);
  CHECK(message.find("parent link [left_upperarm_link] of joint [left_elbow] not found") !=
        std::string::npos);
}

TEST_CASE("a posture value outside its joint's limits is rejected with the limits") {
  const std::string limits =
      load_error(kRobotDir + "robot.urdf", kBadDir + "sidecar_posture_limits.json");
  CHECK(limits.rfind(kBadDir +
                         "sidecar_posture_limits.json: error: at /postures/right/side/3: value "
                         "-1 is outside the limits of joint `right_elbow`",
                     0) == 0);
}

namespace {

// A chain of `links` links without collision shapes, joined by revolute joints whose velocity
// limit is `velocity`; links on lines 2.., then joints; and a sidecar for it.
struct Chain {
  std::string urdf;
  std::string sidecar;
  Chain(int links, const std::string& velocity = "1") {
    const std::string dir =
        (std::filesystem::temp_directory_path() / ("selfsim_chain_" + std::to_string(::getpid()) +
                                                   "_" + std::to_string(links) + "_" + velocity))
            .string();
    std::filesystem::create_directories(dir);
    urdf = dir + "/chain.urdf";
    sidecar = dir + "/chain.sidecar.json";
    std::string text = "<robot name=\"chain\">\n";
    for (int i = 0; i < links; ++i) text += "<link name=\"l" + std::to_string(i) + "\"/>\n";
    for (int i = 1; i < links; ++i) {
      text += "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"l" +
              std::to_string(i - 1) + "\"/><child link=\"l" + std::to_string(i) +
              "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"" +
              velocity + "\"/></joint>\n";
    }
    std::ofstream(urdf) << text << "</robot>\n";
    std::ofstream(sidecar) << "{\"hands\": [{\"name\": \"h\", \"link\": \"l" << links - 1
                           << "\", \"arm_joints\": [\"j1\"]}], \"eyes\": {\"link\": \"l0\"}}";
  }
  ~Chain() { std::filesystem::remove_all(std::filesystem::path(urdf).parent_path()); }
  Chain(const Chain&) = delete;
  Chain& operator=(const Chain&) = delete;
};

}  // namespace

TEST_CASE("a chain of as many links as the cap, none with shapes, loads with linear pairs") {
  // Walking up to the nearest shaped ancestor from every link was quadratic (minutes here).
  const Chain chain(kMaxRobotLinks);
  const auto model = RobotModel::load(chain.urdf, chain.sidecar);
  REQUIRE(model->links().size() == static_cast<std::size_t>(kMaxRobotLinks));
  // Without shapes, only each link and its parent are adjacent.
  CHECK(model->allowed_collisions().size() == static_cast<std::size_t>(kMaxRobotLinks - 1));
}

TEST_CASE("a robot of more links than the cap is refused at the first link past it") {
  const Chain chain(kMaxRobotLinks + 1);
  CHECK(
      load_error(chain.urdf, chain.sidecar)
          .rfind(chain.urdf + ":10002:1: error: invalid URDF: the robot has more than 10000 links",
                 0) == 0);
}

TEST_CASE("a joint velocity limit of 0 or below is refused at the joint") {
  for (const std::string velocity : {"0", "-1"}) {
    const Chain chain(3, velocity);
    CHECK(load_error(chain.urdf, chain.sidecar) ==
          chain.urdf + ":5: error: joint `j1`: the velocity limit must be above 0, got " +
              velocity);
  }
}
