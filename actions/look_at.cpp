// look_at: gaze inverse kinematics, then a densely checked joint-space motion of the head.
#include "actions/look_at.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "actions/reach.hpp"
#include "engine/model/bodies.hpp"
#include "planners/collision.hpp"

namespace selfsim::actions {

namespace {

constexpr double kCheckStep = 3.14159265358979323846 / 180;  // one degree

}  // namespace

Expected<Vec3> target_point(const ActionContext& context, const std::string& name) {
  const SceneModel& scene = *context.scene;
  const WorldState& world = *context.world;
  const int object = scene.find_object(name);
  if (object >= 0) {
    if (!world.objects[object].present) return Unexpected{name + " is not here"};
    return Vec3(world.objects[object].pose.translation());
  }
  const int agent = scene.find_agent(name);
  if (agent >= 0) {
    if (!world.agents[agent].present) return Unexpected{name + " is not here"};
    return Vec3(eye_pose(scene, world, agent).translation());
  }
  const int region = scene.find_region(name);
  if (region >= 0) return Vec3(scene.regions[region].pose.translation());
  return Unexpected{"no object, agent or region '" + name + "'"};
}

PortList LookAt::ports() {
  return {port("target", PortType::kTarget, "the object, agent or region to look at")};
}

Applicability LookAt::applicable(const ActionContext& context) const {
  return robot_applicability(context);
}

void LookAt::valid_parameters(const ActionContext& context, const ParameterVisitor& visit) const {
  if (!applicable(context).applicable) return;
  const SceneModel& scene = *context.scene;
  for (int object = 0; object < static_cast<int>(scene.objects.size()); ++object) {
    if (!context.world->objects[object].present) continue;
    if (!visit(ActionParams{{"target", scene.objects[object].id}})) return;
  }
  for (int agent = 0; agent < static_cast<int>(scene.agents.size()); ++agent) {
    if (agent == context.agent || !context.world->agents[agent].present) continue;
    if (!visit(ActionParams{{"target", scene.agents[agent].name}})) return;
  }
}

ActionResult LookAt::start(ActionContext& context, const ActionParams& params) {
  follower_.clear();
  const Expected<std::string> name = params.text("target");
  if (!name.ok()) return ActionResult::failure(name.error());
  const Expected<Vec3> target = target_point(context, name.value());
  if (!target.ok()) return ActionResult::failure(target.error());
  const Expected<Eigen::VectorXd> goal = solve_gaze(context, target.value());
  if (!goal.ok()) return ActionResult::failure(goal.error());
  const AgentState& state = context.world->agents[context.agent];
  const Eigen::VectorXd& start = state.joints;
  const double largest = (goal.value() - start).cwiseAbs().maxCoeff();
  if (largest < 1e-6) return ActionResult::success();
  // A straight joint-space motion is a real one here only because every state along it is
  // checked, densely, against the same collision world the planners use.
  CollisionOptions options;
  options.padding = planner_->settings().padding;
  CollisionWorld world(context.scene, *context.world, context.agent, options);
  const int steps = std::max(1, static_cast<int>(std::ceil(largest / kCheckStep)));
  for (int k = 0; k <= steps; ++k) {
    const Eigen::VectorXd q = start + (goal.value() - start) * (static_cast<double>(k) / steps);
    const std::optional<Contact> contact = world.first_contact(state.base, q);
    if (contact) {
      return ActionResult::failure("no motion to look at " + name.value() + ": " +
                                   contact->description);
    }
  }
  follower_.start(time_parameterise({state.base, state.base}, {start, goal.value()},
                                    planner_->speed_limits(context.agent)));
  return ActionResult::running();
}

ActionResult LookAt::tick(ActionContext& context) {
  return follower_.advance(context) ? ActionResult::success() : ActionResult::running();
}

void LookAt::halt(ActionContext& context) {
  (void)context;
  follower_.clear();
}

}  // namespace selfsim::actions
