// point_at: the arm stretched along the shoulder-to-object line, reached by an OMPL arm motion.
#include "actions/point_at.hpp"

#include "actions/reach.hpp"

namespace selfsim::actions {

namespace {

// The free hand whose shoulder is nearest `point`, else the nearest hand of all.
int default_hand(const ActionContext& context, const Vec3& point) {
  const int count = static_cast<int>(context.scene->agents[context.agent].robot->hands().size());
  const std::vector<int> free = free_hands(context);
  std::vector<int> all;
  for (int hand = 0; hand < count; ++hand) all.push_back(hand);
  const std::vector<int>& candidates = free.empty() ? all : free;
  int best = candidates.front();
  for (int hand : candidates) {
    if ((shoulder_point(context, hand) - point).norm() <
        (shoulder_point(context, best) - point).norm()) {
      best = hand;
    }
  }
  return best;
}

}  // namespace

PortList PointAt::ports() {
  return {port("object", PortType::kObject, "the object to point at"),
          optional_port("hand", PortType::kHand, "the hand to point with")};
}

Applicability PointAt::applicable(const ActionContext& context) const {
  const Applicability robot = robot_applicability(context);
  if (!robot.applicable) return robot;
  if (context.scene->agents[context.agent].robot->hands().empty()) {
    return Applicability::no("the robot has no hands");
  }
  return Applicability::yes();
}

void PointAt::valid_parameters(const ActionContext& context, const ParameterVisitor& visit) const {
  if (!applicable(context).applicable) return;
  const SceneModel& scene = *context.scene;
  for (int object = 0; object < static_cast<int>(scene.objects.size()); ++object) {
    const ObjectState& state = context.world->objects[object];
    if (!state.present || state.holder == context.agent) continue;
    const int hand = default_hand(context, state.pose.translation());
    if (!visit(ActionParams{{"hand", hand_name(context, hand)},
                            {"object", scene.objects[object].id}})) {
      return;
    }
  }
}

ActionResult PointAt::start(ActionContext& context, const ActionParams& params) {
  follower_.clear();
  const SceneModel& scene = *context.scene;
  const Expected<int> object = params.object("object", scene);
  if (!object.ok()) return ActionResult::failure(object.error());
  const ObjectState& state = context.world->objects[object.value()];
  if (!state.present)
    return ActionResult::failure(scene.objects[object.value()].id + " is not here");
  if (state.holder == context.agent) {
    return ActionResult::failure("the robot holds " + scene.objects[object.value()].id);
  }
  int hand = default_hand(context, state.pose.translation());
  if (params.has("hand")) {
    const Expected<int> named = params.hand("hand", scene, context.agent);
    if (!named.ok()) return ActionResult::failure(named.error());
    hand = named.value();
  }
  ReachOptions options;
  options.padding = planner_->settings().padding;
  const Expected<std::vector<double>> arm =
      solve_point(context, hand, state.pose.translation(), options);
  if (!arm.ok())
    return ActionResult::failure(scene.objects[object.value()].id + ": " + arm.error());
  MotionResult motion = planner_->plan_arm(*context.world, context.agent, hand, arm.value());
  if (!motion.solved()) {
    return ActionResult::failure(
        motion_failure("to point at " + scene.objects[object.value()].id, motion));
  }
  follower_.start(std::move(motion.trajectory));
  return ActionResult::running();
}

ActionResult PointAt::tick(ActionContext& context) {
  return follower_.advance(context) ? ActionResult::success() : ActionResult::running();
}

void PointAt::halt(ActionContext& context) {
  (void)context;
  follower_.clear();
}

}  // namespace selfsim::actions
