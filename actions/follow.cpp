// Following a planned trajectory frame by frame, and the built-in actions' shared helpers.
#include "actions/follow.hpp"

#include <utility>
#include <vector>

#include "dsl/names.hpp"
#include "engine/model/bodies.hpp"

namespace selfsim::actions {

void TrajectoryFollower::start(Trajectory trajectory) {
  trajectory_ = std::move(trajectory);
  elapsed_ = 0;
}

bool TrajectoryFollower::advance(ActionContext& context) {
  if (trajectory_.empty()) return true;
  elapsed_ += context.dt;
  // A frame that lands within a microsecond of the end counts as the end (no extra frame).
  const bool done = elapsed_ >= trajectory_.duration() - 1e-6;
  const TrajectoryPoint point = trajectory_.sample(done ? trajectory_.duration() : elapsed_);
  AgentState& agent = context.world->agents[context.agent];
  agent.base = point.base;
  agent.joints = point.joints;
  return done;
}

void TrajectoryFollower::clear() {
  trajectory_ = Trajectory();
  elapsed_ = 0;
}

Applicability robot_applicability(const ActionQuery& query) {
  if (!query.scene || query.world == nullptr) return Applicability::no("no scene or world");
  if (query.agent < 0 || query.agent >= static_cast<int>(query.scene->agents.size())) {
    return Applicability::no("no acting agent");
  }
  const AgentModel& agent = query.scene->agents[query.agent];
  if (agent.kind != AgentModel::Kind::kRobot || !agent.robot) {
    return Applicability::no(quoted(agent.name) + " is not a robot");
  }
  return Applicability::yes();
}

std::string motion_failure(const std::string& what, const MotionResult& result) {
  std::string text = "no motion " + what + " (" + motion_status_name(result.status) + ")";
  if (!result.reason.empty()) text += ": " + result.reason;
  return text;
}

Vec3 grasp_point(const ActionQuery& query, int hand) {
  return hand_pose(*query.scene, *query.world, query.agent, hand).translation();
}

Vec3 shoulder_point(const ActionQuery& query, int hand) {
  const RobotModel& robot = *query.scene->agents[query.agent].robot;
  const AgentState& state = query.world->agents[query.agent];
  std::vector<Pose> links;
  forward_kinematics(robot, state.base, state.joints, links);
  const RobotJoint& shoulder = robot.joint_for_q(robot.hands()[hand].arm_q_indices.front());
  return links[shoulder.child_link].translation();
}

std::string hand_name(const ActionQuery& query, int hand) {
  return query.scene->agents[query.agent].robot->hands()[hand].name;
}

std::vector<int> free_hands(const ActionQuery& query) {
  std::vector<int> hands;
  const AgentState& state = query.world->agents[query.agent];
  const int count = static_cast<int>(query.scene->agents[query.agent].robot->hands().size());
  for (int hand = 0; hand < count; ++hand) {
    const bool holds = hand < static_cast<int>(state.held.size()) && state.held[hand] >= 0;
    if (!holds) hands.push_back(hand);
  }
  return hands;
}

}  // namespace selfsim::actions
