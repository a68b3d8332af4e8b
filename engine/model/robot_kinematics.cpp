// Forward kinematics of a robot model and named postures applied to a joint vector.
#include <Eigen/Geometry>

#include "engine/model/robot_model.hpp"

namespace selfsim {

void apply_posture(const RobotModel& model, int posture, Eigen::VectorXd& q) {
  const RobotPosture& p = model.postures()[posture];
  const std::vector<int>& arm = model.hands()[p.hand].arm_q_indices;
  for (std::size_t i = 0; i < arm.size(); ++i) q[arm[i]] = p.arm_values[i];
}

void forward_kinematics(const RobotModel& model, const Pose2& base, const Eigen::VectorXd& q,
                        std::vector<Pose>& link_world) {
  link_world.resize(model.links().size());
  if (link_world.empty()) return;
  link_world[0] = to_pose(base);
  for (const RobotJoint& joint : model.joints()) {
    Pose motion = Pose::Identity();
    if (joint.moves()) {
      const double value = joint.value(q);
      if (joint.type == RobotJoint::Type::kPrismatic) {
        motion.translation() = joint.axis * value;
      } else {
        motion.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
      }
    }
    link_world[joint.child_link] = link_world[joint.parent_link] * joint.origin * motion;
  }
}

}  // namespace selfsim
