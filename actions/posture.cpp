// posture: the sidecar's arm values for the named posture, reached by an OMPL arm motion.
#include "actions/posture.hpp"

#include <cmath>

#include "dsl/names.hpp"

namespace selfsim::actions {

namespace {

bool in_posture(const ActionQuery& query, const RobotPosture& posture) {
  const RobotModel& robot = *query.scene->agents[query.agent].robot;
  const Eigen::VectorXd& q = query.world->agents[query.agent].joints;
  const std::vector<int>& indices = robot.hands()[posture.hand].arm_q_indices;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (std::abs(q[indices[k]] - posture.arm_values[k]) > 1e-6) return false;
  }
  return true;
}

}  // namespace

PortList Posture::ports() {
  return with_motion_seed(
      {port("hand", PortType::kHand, "the hand whose arm moves"),
       port("posture", PortType::kPosture, "the named posture: front, side, behind, home, ...")});
}

Applicability Posture::applicable_to_robot(const ActionQuery& query) const {
  if (query.scene->agents[query.agent].robot->postures().empty()) {
    return Applicability::no("the robot has no named postures");
  }
  return Applicability::yes();
}

void Posture::valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const {
  if (!applicable(query).applicable) return;
  const RobotModel& robot = *query.scene->agents[query.agent].robot;
  for (int hand = 0; hand < static_cast<int>(robot.hands().size()); ++hand) {
    for (const RobotPosture& posture : robot.postures()) {
      if (posture.hand != hand || in_posture(query, posture)) continue;
      if (!visit(ActionParams{{"hand", robot.hands()[hand].name}, {"posture", posture.name}})) {
        return;
      }
    }
  }
}

ActionResult Posture::plan(ActionContext& context, const ActionParams& params,
                           MotionPlanner& planner) {
  const ActionQuery query = context.query();
  const SceneModel& scene = *query.scene;
  const Expected<int> hand = params.hand("hand", scene, query.agent);
  if (!hand.ok()) return ActionResult::failure(hand.error());
  const Expected<int> index = params.posture("posture", scene, query.agent, hand.value());
  if (!index.ok()) return ActionResult::failure(index.error());
  const RobotPosture& posture = scene.agents[query.agent].robot->postures()[index.value()];
  if (in_posture(query, posture)) return ActionResult::success();
  MotionResult motion =
      planner.plan_arm(*query.world, query.agent, hand.value(), posture.arm_values, request());
  if (!motion.solved()) {
    return ActionResult::failure(motion_failure(
        "of the " + hand_name(query, hand.value()) + " arm to " + quoted(posture.name), motion));
  }
  return follow(std::move(motion.trajectory));
}

}  // namespace selfsim::actions
