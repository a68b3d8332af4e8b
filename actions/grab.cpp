// grab: checks of hand and object, inverse kinematics to the object, an OMPL arm motion.
#include "actions/grab.hpp"

#include <algorithm>
#include <cmath>

#include "actions/reach.hpp"
#include "dsl/numbers.hpp"

namespace selfsim::actions {

namespace {

constexpr double kClearance = 0.02;  // m above the resting surface while held

}  // namespace

double grasp_lift(const Shape& shape) {
  return std::max(0.0, bounding_radius(shape) - half_height(shape)) + kClearance;
}

std::string grab_problem(const ActionQuery& query, int object, int hand) {
  const SceneModel& scene = *query.scene;
  const WorldState& world = *query.world;
  const AgentState& me = world.agents[query.agent];
  const RobotHand& robot_hand = scene.agents[query.agent].robot->hands()[hand];
  if (hand < static_cast<int>(me.held.size()) && me.held[hand] >= 0) {
    return "the " + robot_hand.name + " hand is full (it holds " + scene.objects[me.held[hand]].id +
           ")";
  }
  const ObjectModel& model = scene.objects[object];
  const ObjectState& state = world.objects[object];
  if (!model.graspable) return model.id + " is not graspable";
  if (!state.present) return model.id + " is not here";
  if (state.holder >= 0) return model.id + " is held by " + scene.agents[state.holder].name;
  const double distance = (state.pose.translation() - grasp_point(query, hand)).norm();
  if (distance > robot_hand.reach) {
    return model.id + " is out of reach of the " + robot_hand.name + " hand (" +
           fixed(distance, 2) + " m away, reach " + fixed(robot_hand.reach, 2) + " m)";
  }
  return "";
}

PortList Grab::ports() {
  return with_motion_seed({port("object", PortType::kObject, "the object to take"),
                           port("hand", PortType::kHand, "the free hand to take it with")});
}

Applicability Grab::applicable_to_robot(const ActionQuery& query) const {
  const std::vector<int> hands = free_hands(query);
  if (hands.empty()) return Applicability::no("every hand is full");
  for (int hand : hands) {
    for (int object = 0; object < static_cast<int>(query.scene->objects.size()); ++object) {
      if (grab_problem(query, object, hand).empty()) return Applicability::yes();
    }
  }
  return Applicability::no("no graspable object within reach of a free hand");
}

void Grab::valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const {
  if (!motion_ready(query).applicable) return;
  for (int hand : free_hands(query)) {
    for (int object = 0; object < static_cast<int>(query.scene->objects.size()); ++object) {
      if (!grab_problem(query, object, hand).empty()) continue;
      if (!visit(ActionParams{{"hand", hand_name(query, hand)},
                              {"object", query.scene->objects[object].id}})) {
        return;
      }
    }
  }
}

ActionResult Grab::plan(ActionContext& context, const ActionParams& params,
                        MotionPlanner& planner) {
  const ActionQuery query = context.query();
  const SceneModel& scene = *query.scene;
  const Expected<int> object = params.object("object", scene);
  if (!object.ok()) return ActionResult::failure(object.error());
  const Expected<int> hand = params.hand("hand", scene, query.agent);
  if (!hand.ok()) return ActionResult::failure(hand.error());
  const std::string problem = grab_problem(query, object.value(), hand.value());
  if (!problem.empty()) return ActionResult::failure(problem);

  const ObjectState& state = query.world->objects[object.value()];
  const Vec3 target =
      state.pose.translation() + Vec3(0, 0, grasp_lift(scene.objects[object.value()].shape));
  ReachOptions options;
  options.padding = planner.settings().padding;
  options.ignored = {ShapeOwner{ShapeOwner::Kind::kObject, object.value(), 0}};
  const Expected<std::vector<double>> arm = solve_reach(query, hand.value(), target, options);
  if (!arm.ok())
    return ActionResult::failure(scene.objects[object.value()].id + ": " + arm.error());
  MotionRequest request = this->request();
  request.ignored = options.ignored;
  MotionResult motion =
      planner.plan_arm(*query.world, query.agent, hand.value(), arm.value(), request);
  if (!motion.solved()) {
    return ActionResult::failure(motion_failure("to " + scene.objects[object.value()].id, motion));
  }
  return follow(std::move(motion.trajectory));
}

std::vector<Expectation> Grab::expectations(const ActionQuery& query,
                                            const ActionParams& params) const {
  const Expected<int> object = params.object("object", *query.scene);
  const Expected<int> hand = params.hand("hand", *query.scene, query.agent);
  if (!object.ok() || !hand.ok()) return {};
  return {Expectation::held(object.value(), query.agent, hand.value())};
}

}  // namespace selfsim::actions
