// The robot model's loading (URDF, then sidecar) and its look-ups by name.
#include "engine/model/robot_model.hpp"

#include "dsl/names.hpp"
#include "engine/model/robot_sidecar.hpp"
#include "engine/model/robot_urdf.hpp"

namespace selfsim {

std::shared_ptr<const RobotModel> RobotModel::load(const std::string& urdf_path,
                                                   const std::string& sidecar_path,
                                                   const RobotLoadOptions& options) {
  auto model = std::make_shared<RobotModel>();
  read_urdf(*model, urdf_path, options.packages);
  read_sidecar(*model, sidecar_path, urdf_path, options);
  return model;
}

int RobotModel::find_link(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(links_.size()); ++i) {
    if (links_[i].name == name) return i;
  }
  return -1;
}

int RobotModel::find_hand(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(hands_.size()); ++i) {
    if (hands_[i].name == name) return i;
  }
  return -1;
}

int RobotModel::find_posture(int hand, const std::string& name) const {
  for (int i = 0; i < static_cast<int>(postures_.size()); ++i) {
    if (postures_[i].hand == hand && postures_[i].name == name) return i;
  }
  return -1;
}

std::vector<std::string> RobotModel::link_names() const {
  return names_of(links_, &RobotLink::name);
}

std::vector<std::string> RobotModel::hand_names() const {
  return names_of(hands_, &RobotHand::name);
}

std::vector<std::string> RobotModel::moving_joint_names() const {
  std::vector<std::string> names;
  for (int q = 0; q < dof_; ++q) names.push_back(joint_for_q(q).name);
  return names;
}

}  // namespace selfsim
