// Reading a robot's sidecar JSON: hands, eyes, home joint values, postures, allowed collisions.
#include "engine/model/robot_sidecar.hpp"

#include <algorithm>
#include <set>

#include "dsl/names.hpp"
#include "engine/model/json_input.hpp"

namespace selfsim {

namespace {

int find_joint(const RobotModel& model, const std::string& name) {
  for (int j = 0; j < static_cast<int>(model.joints_.size()); ++j) {
    if (model.joints_[j].name == name) return j;
  }
  return -1;
}

int read_link(const RobotModel& model, const JsonValue& value) {
  const std::string name = value.as_string();
  const NameLookup link =
      look_up_name(name, model.link_names(), "link", "the URDF has no link " + quoted(name));
  if (!link.found()) value.fail(link.problem);
  return link.index;
}

// The message for a joint name that is not a moving joint of the URDF (`any`: "no joint" when
// no joint of any type has the name).
std::string no_moving_joint(const RobotModel& model, const std::string& name, bool any) {
  const std::string what = any ? "no joint " : "no moving joint ";
  return "the URDF has " + what + quoted(name) + did_you_mean(name, model.moving_joint_names());
}

int read_q_index(const RobotModel& model, const JsonValue& value) {
  const std::string name = value.as_string();
  const int joint = find_joint(model, name);
  if (joint < 0 || model.joints_[joint].q_index < 0)
    value.fail(no_moving_joint(model, name, joint < 0));
  return model.joints_[joint].q_index;
}

double read_joint_value(const RobotModel& model, int q_index, const JsonValue& value) {
  const double x = value.as_number();
  const RobotJoint& joint = model.joint_for_q(q_index);
  if (x < joint.lower - 1e-9 || x > joint.upper + 1e-9) {
    value.fail("value " + value.raw().dump() + " is outside the limits of joint \"" + joint.name +
               "\" [" + format_number(joint.lower) + ", " + format_number(joint.upper) + "]");
  }
  return x;
}

}  // namespace

void read_sidecar(RobotModel& model, const std::string& path) {
  const JsonDocument document = read_json_file(path, "the robot sidecar file");
  const JsonValue root = json_root(document);
  root.allow_only({"hands", "eyes", "home", "allowed_collisions", "postures"});

  for (const JsonValue& item : root.at("hands").as_array(1)) {
    item.allow_only({"name", "link", "grasp", "arm_joints", "reach"});
    RobotHand hand;
    hand.name = item.at("name").as_string();
    if (model.find_hand(hand.name) >= 0)
      item.at("name").fail("duplicate hand \"" + hand.name + "\"");
    hand.link = read_link(model, item.at("link"));
    if (item.has("grasp")) hand.grasp = read_pose(item.at("grasp"));
    for (const JsonValue& joint : item.at("arm_joints").as_array(1)) {
      hand.arm_q_indices.push_back(read_q_index(model, joint));
    }
    if (item.has("reach")) hand.reach = item.at("reach").as_positive();
    model.hands_.push_back(hand);
  }

  const JsonValue eyes = root.at("eyes");
  eyes.allow_only({"link", "offset", "fov_horizontal_deg", "fov_vertical_deg", "range"});
  model.eyes_.link = read_link(model, eyes.at("link"));
  if (eyes.has("offset")) model.eyes_.offset = read_pose(eyes.at("offset"));
  if (eyes.has("fov_horizontal_deg")) {
    model.eyes_.fov_horizontal_deg = eyes.at("fov_horizontal_deg").as_positive();
  }
  if (eyes.has("fov_vertical_deg")) {
    model.eyes_.fov_vertical_deg = eyes.at("fov_vertical_deg").as_positive();
  }
  if (eyes.has("range")) model.eyes_.range = eyes.at("range").as_positive();

  // Home: named joints; a joint not named is 0 (clamped into its limits).
  model.home_ = Eigen::VectorXd::Zero(model.dof_);
  for (int q = 0; q < model.dof_; ++q) {
    const RobotJoint& joint = model.joint_for_q(q);
    model.home_[q] = std::clamp(0.0, joint.lower, joint.upper);
  }
  if (root.has("home")) {
    const JsonValue home = root.at("home");
    for (const std::string& name : home.keys()) {
      const int joint = find_joint(model, name);
      if (joint < 0 || model.joints_[joint].q_index < 0) {
        home.at(name).fail(no_moving_joint(model, name, false));
      }
      const int q = model.joints_[joint].q_index;
      model.home_[q] = read_joint_value(model, q, home.at(name));
    }
  }

  if (root.has("allowed_collisions")) {
    std::set<std::pair<int, int>> pairs(model.allowed_.begin(), model.allowed_.end());
    for (const JsonValue& item : root.at("allowed_collisions").as_array()) {
      const std::vector<JsonValue> names = item.as_array();
      if (names.size() != 2) item.expected("a pair of link names [\"a\", \"b\"]");
      const int a = read_link(model, names[0]);
      const int b = read_link(model, names[1]);
      pairs.insert({std::min(a, b), std::max(a, b)});
    }
    model.allowed_.assign(pairs.begin(), pairs.end());
  }

  if (root.has("postures")) {
    const JsonValue postures = root.at("postures");
    for (const std::string& hand_name : postures.keys()) {
      const JsonValue per_hand = postures.at(hand_name);
      const NameLookup found = look_up_name(hand_name, model.hand_names(), "hand",
                                            "no hand " + quoted(hand_name) + " in \"hands\"");
      if (!found.found()) per_hand.fail(found.problem);
      const int hand = found.index;
      const std::vector<int>& arm = model.hands_[hand].arm_q_indices;
      for (const std::string& posture_name : per_hand.keys()) {
        const JsonValue values = per_hand.at(posture_name);
        const std::vector<JsonValue> items = values.as_array();
        if (items.size() != arm.size()) {
          values.fail("expected " + std::to_string(arm.size()) +
                      " joint values (one per arm "
                      "joint of hand \"" +
                      hand_name + "\"), got " + std::to_string(items.size()));
        }
        RobotPosture posture;
        posture.name = posture_name;
        posture.hand = hand;
        for (std::size_t i = 0; i < items.size(); ++i) {
          posture.arm_values.push_back(read_joint_value(model, arm[i], items[i]));
        }
        model.postures_.push_back(posture);
      }
    }
  }
}

}  // namespace selfsim
