// Damped least-squares inverse kinematics for reaching, pointing and looking.
#include "actions/reach.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "dsl/numbers.hpp"
#include "engine/model/robot_model.hpp"
#include "planners/collision.hpp"

namespace selfsim::actions {

namespace {

constexpr int kIterations = 200;
constexpr double kDamping = 0.05;
constexpr double kMaxStep = 0.3;  // rad per iteration: keeps the solver on one branch

double clamp_to_limits(const RobotModel& robot, int q_index, double value) {
  const RobotJoint& joint = robot.joint_for_q(q_index);
  if (joint.type == RobotJoint::Type::kContinuous) return value;
  return std::min(std::max(value, joint.lower), joint.upper);
}

// Minimises |error(q)| over the joint indices `indices` from `q`, by damped least squares with a
// numeric Jacobian; returns the final error norm and leaves the result in q.
template <class Error>
double solve(const RobotModel& robot, const std::vector<int>& indices, Eigen::VectorXd& q,
             const Error& error, double tolerance) {
  const int n = static_cast<int>(indices.size());
  Eigen::Vector3d e = error(q);
  for (int iteration = 0; iteration < kIterations && e.norm() > tolerance * 0.5; ++iteration) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> jacobian(3, n);
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd moved = q;
      moved[indices[k]] += 1e-6;
      jacobian.col(k) = (error(moved) - e) / 1e-6;
    }
    const Eigen::Matrix3d damped =
        jacobian * jacobian.transpose() + kDamping * kDamping * Eigen::Matrix3d::Identity();
    Eigen::VectorXd step = -jacobian.transpose() * damped.ldlt().solve(e);
    if (step.norm() > kMaxStep) step *= kMaxStep / step.norm();
    if (step.norm() < 1e-9) break;
    for (int k = 0; k < n; ++k) {
      q[indices[k]] = clamp_to_limits(robot, indices[k], q[indices[k]] + step[k]);
    }
    e = error(q);
  }
  return e.norm();
}

std::string metres(double value) { return fixed(value, 3) + " m"; }

// How far the grasp frame of `hand` can be from its arm's first joint, whatever the arm's values:
// the lengths of the chain's offsets from that joint to the grasp frame, summed (a bound, since
// rotations keep lengths). The first joint's position is fixed while only the arm moves. Nothing
// when no such bound holds: the first joint is not revolute, an arm joint lies off the chain, or
// a prismatic joint is on it.
struct ArmReach {
  int first_joint = -1;  // the arm's first joint, about which it turns
  double length = 0;     // m, the most the grasp frame can be from that joint's centre
};

std::optional<ArmReach> arm_reach(const RobotModel& robot, const RobotHand& hand) {
  if (hand.arm_q_indices.empty()) return std::nullopt;
  ArmReach reach;
  reach.length = hand.grasp.translation().norm();
  std::size_t arm_joints_on_chain = 0;
  for (int link = hand.link; reach.first_joint < 0;) {
    const int j = robot.links()[link].parent_joint;
    if (j < 0) return std::nullopt;  // the root: the first arm joint is not on the chain
    const RobotJoint& joint = robot.joints()[j];
    if (joint.type == RobotJoint::Type::kPrismatic) return std::nullopt;
    if (std::find(hand.arm_q_indices.begin(), hand.arm_q_indices.end(), joint.q_index) !=
        hand.arm_q_indices.end())
      ++arm_joints_on_chain;
    if (joint.q_index == hand.arm_q_indices.front())
      reach.first_joint = j;
    else
      reach.length += joint.origin.translation().norm();
    link = joint.parent_link;
  }
  if (arm_joints_on_chain != hand.arm_q_indices.size()) return std::nullopt;
  // A joint that mimics an arm joint may move the first joint itself: no bound then.
  for (const RobotJoint& joint : robot.joints()) {
    if (joint.mimic_q >= 0 && std::find(hand.arm_q_indices.begin(), hand.arm_q_indices.end(),
                                        joint.mimic_q) != hand.arm_q_indices.end())
      return std::nullopt;
  }
  return reach;
}

// The acting robot's arm of `hand` as it stands: where its first joint is and how far from
// there the grasp frame can be (nothing when arm_reach has no bound).
struct ArmFromPivot {
  Vec3 pivot;
  double length = 0;
};

std::optional<ArmFromPivot> arm_from_pivot(const ActionQuery& query, int hand) {
  const RobotModel& robot = *query.scene->agents[query.agent].robot;
  const std::optional<ArmReach> reach = arm_reach(robot, robot.hands()[hand]);
  if (!reach) return std::nullopt;
  const AgentState& state = query.world->agents[query.agent];
  std::vector<Pose> links;
  forward_kinematics(robot, state.base, state.joints, links);
  const RobotJoint& first = robot.joints()[reach->first_joint];
  return ArmFromPivot{(links[first.parent_link] * first.origin).translation(), reach->length};
}

// Tries each seed of the arm in turn; the first converged, collision-free solution wins.
Expected<std::vector<double>> search_arm(const ActionQuery& query, int hand,
                                         const ReachOptions& options, const Vec3& target,
                                         const char* verb) {
  const RobotModel& robot = *query.scene->agents[query.agent].robot;
  const RobotHand& robot_hand = robot.hands()[hand];
  const AgentState& state = query.world->agents[query.agent];
  const std::string hand_text = "the " + robot_hand.name + " hand";
  std::vector<Pose> links;
  // A target farther from the arm's first joint than the arm reaches, by more than the
  // tolerance, is missed from every seed: fail at once rather than iterate from each.
  if (const std::optional<ArmFromPivot> arm = arm_from_pivot(query, hand)) {
    const double distance = (target - arm->pivot).norm();
    if (distance > arm->length + options.tolerance + 1e-9) {
      return Unexpected{hand_text + " cannot " + verb + ": it is " + metres(distance) +
                        " from the arm's first joint, which the hand can be " +
                        metres(arm->length) + " from at most"};
    }
  }
  const auto error = [&](const Eigen::VectorXd& q) -> Eigen::Vector3d {
    forward_kinematics(robot, state.base, q, links);
    return (links[robot_hand.link] * robot_hand.grasp).translation() - target;
  };
  std::vector<std::vector<double>> seeds;
  std::vector<double> current;
  for (int index : robot_hand.arm_q_indices) current.push_back(state.joints[index]);
  seeds.push_back(current);
  for (const RobotPosture& posture : robot.postures()) {
    if (posture.hand == hand) seeds.push_back(posture.arm_values);
  }
  CollisionOptions collision;
  collision.padding = options.padding;
  collision.self_padding = options.padding;
  collision.ignored = options.ignored;
  CollisionWorld world(query.scene, *query.world, query.agent, collision);
  double closest = 1e300;
  std::string contact;
  for (const std::vector<double>& seed : seeds) {
    Eigen::VectorXd q = state.joints;
    for (std::size_t k = 0; k < seed.size(); ++k) q[robot_hand.arm_q_indices[k]] = seed[k];
    const double miss = solve(robot, robot_hand.arm_q_indices, q, error, options.tolerance);
    closest = std::min(closest, miss);
    if (miss > options.tolerance) continue;
    const std::optional<Contact> touching = world.first_contact(state.base, q);
    if (touching) {
      if (contact.empty()) contact = touching->description;
      continue;
    }
    std::vector<double> values;
    for (int index : robot_hand.arm_q_indices) values.push_back(q[index]);
    return values;
  }
  if (!contact.empty()) {
    return Unexpected{"every arm configuration with which " + hand_text + " can " + verb +
                      " collides (" + contact + ")"};
  }
  return Unexpected{hand_text + " cannot " + verb + ": it comes no closer than " + metres(closest)};
}

}  // namespace

double beyond_reach(const ActionQuery& query, int hand, const Vec3& target) {
  const std::optional<ArmFromPivot> arm = arm_from_pivot(query, hand);
  return arm ? (target - arm->pivot).norm() - arm->length : 0;
}

Expected<std::vector<double>> solve_reach(const ActionQuery& query, int hand, const Vec3& target,
                                          const ReachOptions& options) {
  return search_arm(query, hand, options, target, "reach there");
}

Expected<std::vector<double>> solve_point(const ActionQuery& query, int hand, const Vec3& target,
                                          const ReachOptions& options) {
  const RobotModel& robot = *query.scene->agents[query.agent].robot;
  const RobotHand& robot_hand = robot.hands()[hand];
  const AgentState& state = query.world->agents[query.agent];
  std::vector<Pose> links;
  forward_kinematics(robot, state.base, state.joints, links);
  const RobotJoint& first = robot.joint_for_q(robot_hand.arm_q_indices.front());
  const Vec3 shoulder = links[first.child_link].translation();
  // The arm's length: shoulder to grasp frame with every joint at zero (straight).
  Eigen::VectorXd straight = state.joints;
  for (int index : robot_hand.arm_q_indices) straight[index] = 0;
  forward_kinematics(robot, state.base, straight, links);
  const double length =
      ((links[robot_hand.link] * robot_hand.grasp).translation() - shoulder).norm();
  const Vec3 direction = target - shoulder;
  if (direction.norm() < 1e-6) return Unexpected{"the target is at the shoulder"};
  const Vec3 point = shoulder + direction.normalized() * std::min(direction.norm(), 0.9 * length);
  ReachOptions relaxed = options;
  relaxed.tolerance = std::max(options.tolerance, 0.03);
  return search_arm(query, hand, relaxed, point, "point there");
}

Expected<Eigen::VectorXd> solve_gaze(const ActionQuery& query, const Vec3& target) {
  const RobotModel& robot = *query.scene->agents[query.agent].robot;
  const AgentState& state = query.world->agents[query.agent];
  std::vector<int> indices;  // the moving joints from the eye link up to the root
  for (int link = robot.eyes().link; link >= 0;) {
    const int joint = robot.links()[link].parent_joint;
    if (joint < 0) break;
    if (robot.joints()[joint].q_index >= 0) indices.push_back(robot.joints()[joint].q_index);
    link = robot.joints()[joint].parent_link;
  }
  if (indices.empty()) return Unexpected{"the robot's eyes cannot turn (no joint moves them)"};
  std::vector<Pose> links;
  const auto error = [&](const Eigen::VectorXd& q) -> Eigen::Vector3d {
    forward_kinematics(robot, state.base, q, links);
    const Pose eye = links[robot.eyes().link] * robot.eyes().offset;
    const Vec3 wanted = (target - eye.translation()).normalized();
    return eye.linear().col(0) - wanted;
  };
  Eigen::VectorXd q = state.joints;
  const double miss = solve(robot, indices, q, error, 0.02);
  if (miss > 0.05) {
    return Unexpected{"the eyes cannot turn far enough to face the target (off by " +
                      std::to_string(static_cast<int>(std::lround(miss * 57.3))) + " deg)"};
  }
  return q;
}

}  // namespace selfsim::actions
