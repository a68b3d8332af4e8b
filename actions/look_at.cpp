// look_at: gaze inverse kinematics, then a densely checked joint-space motion of the head.
#include "actions/look_at.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "actions/reach.hpp"
#include "dsl/names.hpp"
#include "engine/model/bodies.hpp"
#include "planners/collision.hpp"

namespace selfsim::actions {

namespace {

constexpr double kCheckStep = 3.14159265358979323846 / 180;  // one degree

}  // namespace

Expected<Vec3> target_point(const ActionQuery& query, const std::string& name) {
  const SceneModel& scene = *query.scene;
  const WorldState& world = *query.world;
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
  return Unexpected{"no object, agent or region " + quoted(name)};
}

PortList LookAt::ports() {
  return {port("target", PortType::kTarget, "the object, agent or region to look at")};
}

void LookAt::valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const {
  if (!applicable(query).applicable) return;
  const SceneModel& scene = *query.scene;
  for (int object = 0; object < static_cast<int>(scene.objects.size()); ++object) {
    if (!query.world->objects[object].present) continue;
    if (!visit(ActionParams{{"target", scene.objects[object].id}})) return;
  }
  for (int agent = 0; agent < static_cast<int>(scene.agents.size()); ++agent) {
    if (agent == query.agent || !query.world->agents[agent].present) continue;
    if (!visit(ActionParams{{"target", scene.agents[agent].name}})) return;
  }
}

ActionResult LookAt::plan(ActionContext& context, const ActionParams& params,
                          MotionPlanner& planner) {
  const ActionQuery query = context.query();
  const Expected<std::string> name = params.text("target");
  if (!name.ok()) return ActionResult::failure(name.error());
  const Expected<Vec3> target = target_point(query, name.value());
  if (!target.ok()) return ActionResult::failure(target.error());
  const Expected<Eigen::VectorXd> goal = solve_gaze(query, target.value());
  if (!goal.ok()) return ActionResult::failure(goal.error());
  const AgentState& state = query.world->agents[query.agent];
  const Eigen::VectorXd& start = state.joints;
  const double largest = (goal.value() - start).cwiseAbs().maxCoeff();
  if (largest < 1e-6) return ActionResult::success();
  // A straight joint-space motion is a real one here only because every state along it is
  // checked, densely, against the same collision world the planners use.
  CollisionOptions options;
  options.padding = planner.settings().padding;
  CollisionWorld world(query.scene, *query.world, query.agent, options);
  const int steps = std::max(1, static_cast<int>(std::ceil(largest / kCheckStep)));
  for (int k = 0; k <= steps; ++k) {
    const Eigen::VectorXd q = start + (goal.value() - start) * (static_cast<double>(k) / steps);
    const std::optional<Contact> contact = world.first_contact(state.base, q);
    if (contact) {
      return ActionResult::failure("no motion to look at " + name.value() + ": " +
                                   contact->description);
    }
  }
  return follow(time_parameterise({state.base, state.base}, {start, goal.value()},
                                  planner.speed_limits(query.agent)));
}

}  // namespace selfsim::actions
