// URDF <mimic> joints: a joint that follows another moves with its leader (it has no index of its
// own in the joint vector), and a mimic of a joint the robot lacks, of a fixed joint or of
// another mimic is refused at the <mimic>'s attribute.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "dsl/diagnostics.hpp"
#include "engine/model/robot_model.hpp"

using namespace selfsim;

namespace {

// A gripper as URDFs write one: `finger_left` slides along y, `finger_right` mimics it with
// multiplier -1 (the two close together), on a base turned by `wrist` about z. The <mimic> of
// finger_right is written `mimic` (the test changes it).
struct Gripper {
  std::string dir, urdf, sidecar;
  explicit Gripper(const std::string& mimic = "<mimic joint=\"finger_left\" multiplier=\"-1\"/>") {
    static int count = 0;
    dir = (std::filesystem::temp_directory_path() /
           ("selfsim_mimic_" + std::to_string(::getpid()) + "_" + std::to_string(count++)))
              .string();
    std::filesystem::create_directories(dir);
    urdf = dir + "/gripper.urdf";
    sidecar = dir + "/gripper.sidecar.json";
    const std::string box =
        "<collision><geometry><box size=\"0.02 0.02 0.08\"/></geometry>"
        "</collision>";
    std::ofstream(urdf)
        << "<robot name=\"gripper\">\n"
        << "<link name=\"base_link\"/>\n<link name=\"palm\">" << box << "</link>\n"
        << "<link name=\"left\">" << box << "</link>\n<link name=\"right\">" << box << "</link>\n"
        << "<joint name=\"wrist\" type=\"revolute\"><parent link=\"base_link\"/>"
        << "<child link=\"palm\"/><origin xyz=\"0 0 1\"/><axis xyz=\"0 0 1\"/>"
        << "<limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>\n"
        << "<joint name=\"finger_left\" type=\"prismatic\"><parent link=\"palm\"/>"
        << "<child link=\"left\"/><origin xyz=\"0 0.05 0\"/><axis xyz=\"0 1 0\"/>"
        << "<limit lower=\"-0.04\" upper=\"0.04\" effort=\"1\" velocity=\"1\"/></joint>\n"
        << "<joint name=\"finger_right\" type=\"prismatic\"><parent link=\"palm\"/>"
        << "<child link=\"right\"/><origin xyz=\"0 -0.05 0\"/><axis xyz=\"0 1 0\"/>"
        << "<limit lower=\"-0.04\" upper=\"0.04\" effort=\"1\" velocity=\"1\"/>\n"
        << mimic << "</joint>\n"
        << "<joint name=\"fixed_tip\" type=\"fixed\"><parent link=\"palm\"/>"
        << "<child link=\"tip\"/></joint>\n<link name=\"tip\"/>\n"
        << "</robot>\n";
    std::ofstream(sidecar) << "{\"hands\": [{\"name\": \"h\", \"link\": \"palm\", "
                              "\"arm_joints\": [\"wrist\", \"finger_left\"]}], "
                              "\"eyes\": {\"link\": \"base_link\"}}";
  }
  ~Gripper() { std::filesystem::remove_all(dir); }
  Gripper(const Gripper&) = delete;
  Gripper& operator=(const Gripper&) = delete;
  std::string error() const {
    try {
      RobotModel::load(urdf, sidecar);
    } catch (const InputError& error) {
      return error.what();
    }
    return "";
  }
};

}  // namespace

TEST_CASE("a mimic joint follows its leader and is no joint of its own") {
  const Gripper gripper;
  const auto robot = RobotModel::load(gripper.urdf, gripper.sidecar);
  CHECK(robot->dof() == 2);
  CHECK(robot->moving_joint_names() == std::vector<std::string>{"wrist", "finger_left"});
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
  q[1] = 0.03;  // finger_left opens by 3 cm: finger_right by 3 cm the other way
  std::vector<Pose> links;
  forward_kinematics(*robot, Pose2{0, 0, 0}, q, links);
  CHECK(links[robot->find_link("left")].translation().y() == Approx(0.08));
  CHECK(links[robot->find_link("right")].translation().y() == Approx(-0.08));
  q[0] = M_PI / 2;  // the wrist turns both
  forward_kinematics(*robot, Pose2{0, 0, 0}, q, links);
  CHECK(links[robot->find_link("right")].translation().x() == Approx(0.08));
}

TEST_CASE("a mimic offset is added to the leader's value times the multiplier") {
  const Gripper gripper("<mimic joint=\"finger_left\" multiplier=\"0.5\" offset=\"0.01\"/>");
  const auto robot = RobotModel::load(gripper.urdf, gripper.sidecar);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
  q[1] = 0.02;
  std::vector<Pose> links;
  forward_kinematics(*robot, Pose2{0, 0, 0}, q, links);
  CHECK(links[robot->find_link("right")].translation().y() == Approx(-0.05 + 0.02));
}

TEST_CASE("a mimic of a joint the robot lacks, of a fixed joint or of a mimic is refused") {
  {
    const Gripper gripper("<mimic joint=\"finger_lft\"/>");
    CHECK(gripper.error() == gripper.urdf +
                                 ":9:8: error: invalid URDF: joint `finger_right` mimics "
                                 "`finger_lft`, which the URDF lacks; did you mean "
                                 "`finger_left`?\n<mimic joint=\"finger_lft\"/></joint>\n"
                                 "       ^");
  }
  {
    const Gripper gripper("<mimic joint=\"fixed_tip\"/>");
    CHECK_THAT(gripper.error(),
               Catch::Contains("joint `finger_right` mimics `fixed_tip`, a fixed joint"));
  }
  {
    const Gripper gripper("<mimic joint=\"finger_right\"/>");
    CHECK_THAT(gripper.error(), Catch::Contains("joint `finger_right` mimics `finger_right`, "
                                                "which mimics another joint itself"));
  }
}

TEST_CASE("a sidecar naming a mimic joint is told to name its leader") {
  const Gripper gripper;
  std::ofstream(gripper.sidecar) << "{\"hands\": [{\"name\": \"h\", \"link\": \"palm\", "
                                    "\"arm_joints\": [\"wrist\", \"finger_right\"]}], "
                                    "\"eyes\": {\"link\": \"base_link\"}}";
  CHECK(gripper.error() == gripper.sidecar +
                               ": error: at /hands/0/arm_joints/1: joint `finger_right` mimics "
                               "`finger_left` (URDF <mimic>): it moves with it; name "
                               "`finger_left`");
}

TEST_CASE("an SRDF state may give a mimic joint a value: it follows its leader instead") {
  // MoveIt configurations list a gripper's mimic finger in their group states too.
  const Gripper gripper;
  std::ofstream(gripper.dir + "/gripper.srdf")
      << "<robot name=\"gripper\">\n<group name=\"arm\"><joint name=\"wrist\"/>"
      << "<joint name=\"finger_left\"/><joint name=\"finger_right\"/></group>\n"
      << "<group_state name=\"open\" group=\"arm\"><joint name=\"wrist\" value=\"0\"/>"
      << "<joint name=\"finger_left\" value=\"0.03\"/>"
      << "<joint name=\"finger_right\" value=\"-0.03\"/></group_state>\n</robot>\n";
  CHECK(gripper.error() == "");
}
