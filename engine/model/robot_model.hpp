// The robot's constant description: links, joints and collision primitives from URDF (urdfdom),
// plus the sidecar (hands, eyes, named postures); forward kinematics with Eigen (robot_urdf.cpp,
// robot_sidecar.cpp and robot_kinematics.cpp hold the three).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "engine/model/geometry.hpp"
#include "engine/model/packages.hpp"

namespace selfsim {

/// The most links a robot may have, and the most joints (a URDF with more is refused at the
/// first element past the cap).
inline constexpr int kMaxRobotLinks = 10000;

/// How a robot's files are found: the packages its URDF's `package://` URIs name, and its SRDF.
struct RobotLoadOptions {
  PackagePath packages;
  /// The SRDF to read; "" for the sidecar's `srdf`, else ROBOT.srdf beside ROBOT.urdf if there.
  std::string srdf;
};

/// A collision shape attached to a link: a primitive, or a mesh (Shape::mesh).
struct LinkShape {
  Shape shape;
  Pose origin = Pose::Identity();  ///< link from shape
};

/// A rigid body of the robot.
struct RobotLink {
  std::string name;
  int parent_joint = -1;  ///< joint whose child this link is; -1 for the root link
  std::vector<LinkShape> shapes;
};

/// A joint; joints are stored parents first, so one forward pass computes every link.
struct RobotJoint {
  enum class Type { kFixed, kRevolute, kContinuous, kPrismatic };
  std::string name;
  Type type = Type::kFixed;
  int parent_link = 0;
  int child_link = 0;
  Pose origin = Pose::Identity();  ///< parent link from joint frame at q = 0
  Vec3 axis = Vec3::UnitZ();
  double lower = 0, upper = 0;  ///< position limits (continuous: unbounded)
  double max_velocity = 1;      ///< rad/s or m/s, from the URDF
  int q_index = -1;             ///< index into the joint vector; -1 for fixed and mimic joints
  /// A joint that mimics another (URDF `<mimic joint multiplier offset>`): it has no index of
  /// its own; its value is multiplier * q[mimic_q] + offset, mimic_q being the leader's index.
  int mimic_q = -1;
  double mimic_multiplier = 1, mimic_offset = 0;
  /// Whether the joint moves with the joint vector (its own index, or its leader's).
  bool moves() const { return q_index >= 0 || mimic_q >= 0; }
  /// The index of the joint vector that moves it: its own, or its leader's (-1: fixed).
  int moved_by() const { return q_index >= 0 ? q_index : mimic_q; }
  /// Its value for the joint vector `q` (0 for a fixed joint or an index past `q`).
  double value(const Eigen::VectorXd& q) const {
    const int at = moved_by();
    if (at < 0 || at >= q.size()) return 0.0;
    return q_index >= 0 ? q[at] : mimic_multiplier * q[at] + mimic_offset;
  }
};

/// A hand: the link it is on, the grasp frame in which a held object sits, and its arm's joints.
struct RobotHand {
  std::string name;  ///< e.g. "left", "right"
  int link = 0;
  Pose grasp = Pose::Identity();   ///< link from grasp frame
  std::vector<int> arm_q_indices;  ///< joint-vector indices of this arm, shoulder first
  double reach = 0.8;              ///< how far from the hand an object may be to be grabbed
};

/// A named arm posture for one hand: target values of that arm's joints.
struct RobotPosture {
  std::string name;  ///< e.g. "front", "side", "behind"
  int hand = 0;
  std::vector<double> arm_values;  ///< one per RobotHand::arm_q_indices
};

/// Where the robot sees from.
struct RobotEyes {
  int link = 0;
  Pose offset = Pose::Identity();  ///< link from eye frame; the eye looks along its +x
  double fov_horizontal_deg = 90;
  double fov_vertical_deg = 70;
  double range = 10;
};

/// The robot's kinematic and collision model. Constant once loaded; shared as shared_ptr<const>.
class RobotModel {
 public:
  /// Reads a URDF (through urdfdom, meshes through Assimp), its SRDF when it has one (tinyxml2)
  /// and its sidecar JSON; throws InputError with the place.
  static std::shared_ptr<const RobotModel> load(const std::string& urdf_path,
                                                const std::string& sidecar_path,
                                                const RobotLoadOptions& options = {});

  const std::string& name() const { return name_; }
  const std::vector<RobotLink>& links() const { return links_; }
  const std::vector<RobotJoint>& joints() const { return joints_; }
  const std::vector<RobotHand>& hands() const { return hands_; }
  const std::vector<RobotPosture>& postures() const { return postures_; }
  const RobotEyes& eyes() const { return eyes_; }
  int dof() const { return dof_; }
  const Eigen::VectorXd& home() const { return home_; }  ///< the sidecar's initial joint vector
  /// Joint index of a moving joint by its q index, for limits and velocities.
  const RobotJoint& joint_for_q(int q_index) const { return joints_[q_to_joint_[q_index]]; }
  int find_link(const std::string& name) const;               ///< -1 if absent
  int find_hand(const std::string& name) const;               ///< -1 if absent
  int find_posture(int hand, const std::string& name) const;  ///< -1 if absent
  /// The links' names in link order, for look-ups and "did you mean".
  std::vector<std::string> link_names() const;
  /// The hands' names in hand order ("left", "right" on our robots).
  std::vector<std::string> hand_names() const;
  /// The moving joints' names in joint-vector order.
  std::vector<std::string> moving_joint_names() const;
  /// The SRDF read with the robot ("" when none was).
  const std::string& srdf_path() const { return srdf_path_; }
  /// Link pairs that never collide with each other (adjacent links, the SRDF's disabled
  /// collisions and the sidecar's list).
  const std::vector<std::pair<int, int>>& allowed_collisions() const { return allowed_; }

  // Filled by the loader (and by tests that build a model by hand).
  std::string name_;
  std::vector<RobotLink> links_;
  std::vector<RobotJoint> joints_;
  std::vector<int> q_to_joint_;
  std::vector<RobotHand> hands_;
  std::vector<RobotPosture> postures_;
  std::vector<std::pair<int, int>> allowed_;
  std::string srdf_path_;
  RobotEyes eyes_;
  int dof_ = 0;
  Eigen::VectorXd home_;
};

/// Sets the arm joints of posture `posture` (an index into postures()) in the joint vector `q`.
void apply_posture(const RobotModel& model, int posture, Eigen::VectorXd& q);

/// World pose of every link for a base pose and joint vector (Pinocchio style: model in, data out).
void forward_kinematics(const RobotModel& model, const Pose2& base, const Eigen::VectorXd& q,
                        std::vector<Pose>& link_world);

}  // namespace selfsim
