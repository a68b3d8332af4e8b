// Reading a robot's sidecar JSON: hands, eyes, home joint values, postures, allowed collisions.
#include "engine/model/robot_sidecar.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "dsl/diagnostics.hpp"
#include "dsl/input_file.hpp"
#include "dsl/names.hpp"
#include "engine/model/json_input.hpp"
#include "engine/model/robot_srdf.hpp"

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
  const NameLookup link = look_up_name(name, model.link_names(), "link",
                                       "the URDF has no link " + selfsim::quoted(name));
  if (!link.found()) value.fail(link.problem);
  return link.index;
}

// The message for a joint name that is not a moving joint of the URDF (`any`: "no joint" when
// no joint of any type has the name).
std::string no_moving_joint(const RobotModel& model, const std::string& name, bool any) {
  const std::string what = any ? "no joint " : "no moving joint ";
  return "the URDF has " + what + selfsim::quoted(name) +
         did_you_mean(name, model.moving_joint_names());
}

int read_q_index(const RobotModel& model, const JsonValue& value) {
  const std::string name = value.as_string();
  const int joint = find_joint(model, name);
  if (joint >= 0 && model.joints_[joint].mimic_q >= 0) {
    const std::string leader = model.joint_for_q(model.joints_[joint].mimic_q).name;
    value.fail("joint " + selfsim::quoted(name) + " mimics " + selfsim::quoted(leader) +
               " (URDF <mimic>): it moves with it; name " + selfsim::quoted(leader));
  }
  if (joint < 0 || model.joints_[joint].q_index < 0)
    value.fail(no_moving_joint(model, name, joint < 0));
  return model.joints_[joint].q_index;
}

double read_joint_value(const RobotModel& model, int q_index, const JsonValue& value) {
  const double x = value.as_number();
  const RobotJoint& joint = model.joint_for_q(q_index);
  if (x < joint.lower - 1e-9 || x > joint.upper + 1e-9) {
    value.fail("value " + value.raw().dump() + " is outside the limits of joint " +
               selfsim::quoted(joint.name) + " [" + format_number(joint.lower) + ", " +
               format_number(joint.upper) + "]");
  }
  return x;
}

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// The SRDF to read: the option's, else the sidecar's "srdf" (relative to the sidecar), else
// ROBOT.srdf beside ROBOT.urdf when that is a file; "" for none.
std::string srdf_path(const JsonValue& root, const std::string& sidecar,
                      const std::string& urdf_path, const RobotLoadOptions& options) {
  if (!options.srdf.empty()) return options.srdf;
  if (root.has("srdf")) {
    const JsonValue value = root.at("srdf");
    const std::string written = value.as_string();
    const std::string file =
        !written.empty() && written[0] == '/' ? written : directory_of(sidecar) + written;
    const std::string problem = input_file_problem(file);
    if (!problem.empty())
      value.fail("cannot read the SRDF " + selfsim::quoted(written) + ": " + problem);
    return file;
  }
  const std::string beside = std::filesystem::path(urdf_path).replace_extension(".srdf").string();
  std::error_code error;
  return std::filesystem::is_regular_file(beside, error) ? beside : std::string();
}

std::string srdf_place(const SrdfDescription& srdf, int line) {
  return srdf.path + ":" + std::to_string(line);
}

// The moving joints between the root and `link`, root first, as a list for a message.
std::string moving_joints_to(const RobotModel& model, int link) {
  std::vector<std::string> names;
  for (int at = link; model.links_[at].parent_joint >= 0;) {
    const RobotJoint& joint = model.joints_[model.links_[at].parent_joint];
    if (joint.q_index >= 0) names.insert(names.begin(), selfsim::quoted(joint.name));
    at = joint.parent_link;
  }
  if (names.empty()) return "none";
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  return list;
}

// A hand's link and arm from the sidecar, else from the SRDF's end effector of the hand's name
// (or the one "end_effector" names); where both say them, they must agree.
void read_hand_body(const RobotModel& model, const SrdfDescription& srdf, const JsonValue& item,
                    RobotHand& hand) {
  int effector = srdf.find_end_effector(hand.name);
  if (item.has("end_effector")) {
    const JsonValue value = item.at("end_effector");
    const std::string name = value.as_string();
    effector = srdf.find_end_effector(name);
    if (effector < 0) {
      std::vector<std::string> names;
      for (const auto& e : srdf.end_effectors) names.push_back(e.name);
      value.fail((srdf.path.empty() ? std::string("the robot has no SRDF, so no end effector ")
                                    : "the SRDF has no end effector ") +
                 selfsim::quoted(name) + did_you_mean(name, names));
    }
  }
  const SrdfDescription::EndEffector* from_srdf =
      effector >= 0 ? &srdf.end_effectors[effector] : nullptr;
  const std::string said_by = from_srdf
                                  ? "the SRDF's end effector " + selfsim::quoted(from_srdf->name) +
                                        " (" + srdf_place(srdf, from_srdf->line) + ")"
                                  : "";
  if (item.has("link") || !from_srdf) {
    hand.link = read_link(model, item.at("link"));
    if (from_srdf && hand.link != from_srdf->parent_link) {
      item.at("link").fail("hand " + selfsim::quoted(hand.name) + " is on link " +
                           selfsim::quoted(model.links_[hand.link].name) + " but " + said_by +
                           " hangs from " +
                           selfsim::quoted(model.links_[from_srdf->parent_link].name));
    }
  } else {
    hand.link = from_srdf->parent_link;
  }
  // Without an end effector, the arm is the SRDF group whose chain ends at the hand's link (a
  // MoveIt config of a bare arm: `manipulator`, a chain from base_link to tool0).
  const int chain_arm = from_srdf ? -1 : srdf.chain_group_ending_at(hand.link);
  const bool arm_in_srdf = (from_srdf && from_srdf->arm_group >= 0) || chain_arm >= 0;
  if (item.has("arm_joints") || !arm_in_srdf) {
    if (!item.has("arm_joints")) {
      const std::string why =
          from_srdf ? said_by + " names no parent group, and no group's chain ends at its link"
          : srdf.path.empty()
              ? "the robot has no SRDF with a group whose chain ends at link " +
                    selfsim::quoted(model.links_[hand.link].name)
              : "no group of the SRDF (" + srdf.path + ") has a chain that ends at link " +
                    selfsim::quoted(model.links_[hand.link].name);
      item.fail("hand " + selfsim::quoted(hand.name) + " needs " + selfsim::quoted("arm_joints") +
                ": " + why + "; list the arm's moving joints, shoulder first (between the root " +
                "and that link: " + moving_joints_to(model, hand.link) + ")");
    }
    for (const JsonValue& joint : item.at("arm_joints").as_array(1)) {
      hand.arm_q_indices.push_back(read_q_index(model, joint));
    }
    if (from_srdf && from_srdf->arm_group >= 0 &&
        hand.arm_q_indices != srdf.groups[from_srdf->arm_group].q_indices) {
      item.at("arm_joints")
          .fail("hand " + selfsim::quoted(hand.name) + ": these arm joints differ from group " +
                selfsim::quoted(srdf.groups[from_srdf->arm_group].name) + " of " + said_by);
    }
  } else {
    const SrdfDescription::Group& arm = srdf.groups[from_srdf ? from_srdf->arm_group : chain_arm];
    if (arm.q_indices.empty()) {
      item.fail("hand " + selfsim::quoted(hand.name) + ": group " + selfsim::quoted(arm.name) +
                " of " + (from_srdf ? said_by : "the SRDF (" + srdf.path + ")") +
                " has no moving joint");
    }
    hand.arm_q_indices = arm.q_indices;
  }
}

// A posture for every hand from each SRDF group state that sets all of that hand's arm joints.
void add_srdf_postures(RobotModel& model, const SrdfDescription& srdf) {
  for (const SrdfDescription::State& state : srdf.states) {
    for (int h = 0; h < int(model.hands_.size()); ++h) {
      RobotPosture posture;
      posture.name = state.name;
      posture.hand = h;
      for (int q : model.hands_[h].arm_q_indices) {
        const auto it = std::find_if(state.values.begin(), state.values.end(),
                                     [q](const std::pair<int, double>& v) { return v.first == q; });
        if (it == state.values.end()) break;
        posture.arm_values.push_back(it->second);
      }
      if (posture.arm_values.size() != model.hands_[h].arm_q_indices.size()) continue;
      // Two states of different groups may both set one arm under one name: the first counts,
      // as MoveIt's first match does, unless they disagree.
      const int existing = model.find_posture(h, state.name);
      if (existing >= 0) {
        if (model.postures_[existing].arm_values != posture.arm_values) {
          Diagnostic diagnostic;
          diagnostic.place.file = srdf.path;
          diagnostic.place.line = state.line;
          diagnostic.message = "invalid SRDF: group state " + selfsim::quoted(state.name) +
                               " sets the arm of hand " + selfsim::quoted(model.hands_[h].name) +
                               " otherwise than an earlier state of that name";
          throw InputError(diagnostic);
        }
        continue;
      }
      model.postures_.push_back(posture);
    }
  }
}

}  // namespace

void read_sidecar(RobotModel& model, const std::string& path, const std::string& urdf_path,
                  const RobotLoadOptions& options) {
  const JsonDocument document = read_json_file(path, "the robot sidecar file");
  const JsonValue root = json_root(document);
  root.allow_only({"hands", "eyes", "home", "allowed_collisions", "postures", "srdf"});
  const std::string srdf_file = srdf_path(root, path, urdf_path, options);
  SrdfDescription srdf;
  if (!srdf_file.empty()) srdf = read_srdf(model, srdf_file);
  model.srdf_path_ = srdf.path;

  for (const JsonValue& item : root.at("hands").as_array(1)) {
    item.allow_only({"name", "link", "grasp", "arm_joints", "reach", "end_effector"});
    RobotHand hand;
    hand.name = item.at("name").as_string();
    if (model.find_hand(hand.name) >= 0)
      item.at("name").fail("duplicate hand " + selfsim::quoted(hand.name));
    read_hand_body(model, srdf, item, hand);
    if (item.has("grasp")) hand.grasp = read_pose(item.at("grasp"));
    if (item.has("reach")) hand.reach = item.at("reach").as_positive();
    model.hands_.push_back(hand);
  }
  add_srdf_postures(model, srdf);
  if (!srdf.disabled_collisions.empty()) {
    std::set<std::pair<int, int>> pairs(model.allowed_.begin(), model.allowed_.end());
    pairs.insert(srdf.disabled_collisions.begin(), srdf.disabled_collisions.end());
    model.allowed_.assign(pairs.begin(), pairs.end());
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
      const NameLookup found =
          look_up_name(hand_name, model.hand_names(), "hand",
                       "no hand " + selfsim::quoted(hand_name) + " in " + selfsim::quoted("hands"));
      if (!found.found()) per_hand.fail(found.problem);
      const int hand = found.index;
      const std::vector<int>& arm = model.hands_[hand].arm_q_indices;
      for (const std::string& posture_name : per_hand.keys()) {
        const JsonValue values = per_hand.at(posture_name);
        const std::vector<JsonValue> items = values.as_array();
        if (items.size() != arm.size()) {
          values.fail("expected " + std::to_string(arm.size()) +
                      " joint values (one per arm "
                      "joint of hand " +
                      selfsim::quoted(hand_name) + "), got " + std::to_string(items.size()));
        }
        if (model.find_posture(hand, posture_name) >= 0) {
          values.fail("posture " + selfsim::quoted(posture_name) + " of hand " +
                      selfsim::quoted(hand_name) + " is also a group state of the SRDF " +
                      selfsim::quoted(srdf.path) + ": give it in one place");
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
