// point_at: the arm stretched along the shoulder-to-object line, reached by an OMPL arm motion.
#include "actions/point_at.hpp"

#include "actions/reach.hpp"

namespace selfsim::actions {

namespace {

// The free hand whose shoulder is nearest `point`, else the nearest hand of all.
int default_hand(const ActionQuery& query, const Vec3& point) {
  const int count = static_cast<int>(query.scene->agents[query.agent].robot->hands().size());
  const std::vector<int> free = free_hands(query);
  std::vector<int> all;
  for (int hand = 0; hand < count; ++hand) all.push_back(hand);
  const std::vector<int>& candidates = free.empty() ? all : free;
  int best = candidates.front();
  for (int hand : candidates) {
    if ((shoulder_point(query, hand) - point).norm() <
        (shoulder_point(query, best) - point).norm()) {
      best = hand;
    }
  }
  return best;
}

}  // namespace

PortList PointAt::ports() {
  return with_motion_seed({port("object", PortType::kObject, "the object to point at"),
                           optional_port("hand", PortType::kHand, "the hand to point with")});
}

Applicability PointAt::applicable_to_robot(const ActionQuery& query) const {
  if (query.scene->agents[query.agent].robot->hands().empty()) {
    return Applicability::no("the robot has no hands");
  }
  return Applicability::yes();
}

void PointAt::valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const {
  if (!applicable(query).applicable) return;
  const SceneModel& scene = *query.scene;
  for (int object = 0; object < static_cast<int>(scene.objects.size()); ++object) {
    const ObjectState& state = query.world->objects[object];
    if (!state.present || state.holder == query.agent) continue;
    const int hand = default_hand(query, state.pose.translation());
    if (!visit(
            ActionParams{{"hand", hand_name(query, hand)}, {"object", scene.objects[object].id}})) {
      return;
    }
  }
}

ActionResult PointAt::plan(ActionContext& context, const ActionParams& params,
                           MotionPlanner& planner) {
  const ActionQuery query = context.query();
  const SceneModel& scene = *query.scene;
  const Expected<int> object = params.object("object", scene);
  if (!object.ok()) return ActionResult::failure(object.error());
  const ObjectState& state = query.world->objects[object.value()];
  if (!state.present)
    return ActionResult::failure(scene.objects[object.value()].id + " is not here");
  if (state.holder == query.agent) {
    return ActionResult::failure("the robot holds " + scene.objects[object.value()].id);
  }
  int hand = default_hand(query, state.pose.translation());
  if (params.has("hand")) {
    const Expected<int> named = params.hand("hand", scene, query.agent);
    if (!named.ok()) return ActionResult::failure(named.error());
    hand = named.value();
  }
  ReachOptions options;
  options.padding = planner.settings().padding;
  const Expected<std::vector<double>> arm =
      solve_point(query, hand, state.pose.translation(), options);
  if (!arm.ok())
    return ActionResult::failure(scene.objects[object.value()].id + ": " + arm.error());
  MotionResult motion = planner.plan_arm(*query.world, query.agent, hand, arm.value(), request());
  if (!motion.solved()) {
    return ActionResult::failure(
        motion_failure("to point at " + scene.objects[object.value()].id, motion));
  }
  return follow(std::move(motion.trajectory));
}

}  // namespace selfsim::actions
