// turn: a heading from the parameters, then an in-place SE(2) motion followed frame by frame.
#include "actions/turn.hpp"

#include <cmath>
#include <cstdio>

#include "actions/conceal.hpp"
#include "dsl/names.hpp"

namespace selfsim::actions {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kAlreadyFacing = 1e-3;  // rad

double heading_to(const WorldState& world, int from, int to) {
  const Pose2& a = world.agents[from].base;
  const Pose2& b = world.agents[to].base;
  return std::atan2(b.y - a.y, b.x - a.x);
}

}  // namespace

PortList Turn::ports() {
  return with_motion_seed(
      {choice_port("target", "heading", PortType::kAngle, "the heading to turn to (degrees)"),
       choice_port("target", "agent", PortType::kAgent, "an agent to turn and face")});
}

void Turn::valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const {
  if (!applicable(query).applicable) return;
  const WorldState& world = *query.world;
  for (int agent = 0; agent < static_cast<int>(query.scene->agents.size()); ++agent) {
    if (agent == query.agent || !world.agents[agent].present) continue;
    const double change =
        wrap_angle(heading_to(world, query.agent, agent) - world.agents[query.agent].base.yaw);
    if (std::abs(change) < kAlreadyFacing) continue;
    if (!visit(ActionParams{{"agent", query.scene->agents[agent].name}})) return;
  }
  // Then each concealing heading where the robot stands (actions/conceal.hpp), while it holds
  // what the goals forbid some watcher to see.
  const Pose2& base = world.agents[query.agent].base;
  for (double heading : concealing_headings(query, base.x, base.y)) {
    if (std::abs(wrap_angle(heading - base.yaw)) < kPi / 180) continue;
    char text[32];
    std::snprintf(text, sizeof text, "%.4f", heading * 180 / kPi);
    if (!visit(ActionParams{{"heading", text}})) return;
  }
}

ActionResult Turn::plan(ActionContext& context, const ActionParams& params,
                        MotionPlanner& planner) {
  const ActionQuery query = context.query();
  if (params.has("heading") == params.has("agent")) {
    return ActionResult::failure("give exactly one of `heading` and `agent`");
  }
  const Pose2 base = query.world->agents[query.agent].base;
  double heading = 0;
  std::string what;
  if (params.has("heading")) {
    const Expected<double> degrees = params.number("heading");
    if (!degrees.ok()) return ActionResult::failure(degrees.error());
    heading = wrap_angle(degrees.value() * kPi / 180);
    what = "to heading " + params.text("heading").value();
  } else {
    const Expected<int> agent = params.agent("agent", *query.scene);
    if (!agent.ok()) return ActionResult::failure(agent.error());
    if (agent.value() == query.agent) return ActionResult::failure("an agent cannot face itself");
    if (!query.world->agents[agent.value()].present) {
      return ActionResult::failure("agent " + quoted(params.text("agent").value()) +
                                   " is not here");
    }
    heading = heading_to(*query.world, query.agent, agent.value());
    what = "to face " + params.text("agent").value();
  }
  if (std::abs(wrap_angle(heading - base.yaw)) < kAlreadyFacing) return ActionResult::success();
  MotionResult motion =
      planner.plan_base(*query.world, query.agent, Pose2{base.x, base.y, heading}, request());
  if (!motion.solved()) return ActionResult::failure(motion_failure(what, motion));
  return follow(std::move(motion.trajectory));
}

}  // namespace selfsim::actions
