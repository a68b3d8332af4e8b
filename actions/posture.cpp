// posture: the sidecar's arm values for the named posture, reached by an OMPL arm motion.
#include "actions/posture.hpp"

#include <cmath>

namespace selfsim::actions {

namespace {

bool in_posture(const ActionContext& context, const RobotPosture& posture) {
  const RobotModel& robot = *context.scene->agents[context.agent].robot;
  const Eigen::VectorXd& q = context.world->agents[context.agent].joints;
  const std::vector<int>& indices = robot.hands()[posture.hand].arm_q_indices;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (std::abs(q[indices[k]] - posture.arm_values[k]) > 1e-6) return false;
  }
  return true;
}

}  // namespace

PortList Posture::ports() {
  return {port("hand", PortType::kHand, "the hand whose arm moves"),
          port("posture", PortType::kPosture, "the named posture: front, side, behind, home, ...")};
}

Applicability Posture::applicable(const ActionContext& context) const {
  const Applicability robot = robot_applicability(context);
  if (!robot.applicable) return robot;
  if (context.scene->agents[context.agent].robot->postures().empty()) {
    return Applicability::no("the robot has no named postures");
  }
  return Applicability::yes();
}

void Posture::valid_parameters(const ActionContext& context, const ParameterVisitor& visit) const {
  if (!applicable(context).applicable) return;
  const RobotModel& robot = *context.scene->agents[context.agent].robot;
  for (int hand = 0; hand < static_cast<int>(robot.hands().size()); ++hand) {
    for (const RobotPosture& posture : robot.postures()) {
      if (posture.hand != hand || in_posture(context, posture)) continue;
      if (!visit(ActionParams{{"hand", robot.hands()[hand].name}, {"posture", posture.name}})) {
        return;
      }
    }
  }
}

ActionResult Posture::start(ActionContext& context, const ActionParams& params) {
  follower_.clear();
  const SceneModel& scene = *context.scene;
  const Expected<int> hand = params.hand("hand", scene, context.agent);
  if (!hand.ok()) return ActionResult::failure(hand.error());
  const Expected<int> index = params.posture("posture", scene, context.agent, hand.value());
  if (!index.ok()) return ActionResult::failure(index.error());
  const RobotPosture& posture = scene.agents[context.agent].robot->postures()[index.value()];
  if (in_posture(context, posture)) return ActionResult::success();
  MotionResult motion =
      planner_->plan_arm(*context.world, context.agent, hand.value(), posture.arm_values);
  if (!motion.solved()) {
    return ActionResult::failure(motion_failure(
        "of the " + hand_name(context, hand.value()) + " arm to '" + posture.name + "'", motion));
  }
  follower_.start(std::move(motion.trajectory));
  return ActionResult::running();
}

ActionResult Posture::tick(ActionContext& context) {
  return follower_.advance(context) ? ActionResult::success() : ActionResult::running();
}

void Posture::halt(ActionContext& context) {
  (void)context;
  follower_.clear();
}

}  // namespace selfsim::actions
