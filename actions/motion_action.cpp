// The motion actions' shared start, tick and halt, and where their planner comes from.
#include "actions/motion_action.hpp"

#include <utility>

namespace selfsim::actions {

MotionPlanner* motion_planner(const ActionQuery& query) { return query.service<MotionPlanner>(); }

PortSpec motion_seed_port() {
  return optional_port("seed", PortType::kSeed,
                       "the motion planner's seed for this motion (default: the simulation's)");
}

PortList with_motion_seed(PortList ports) {
  ports.push_back(motion_seed_port());
  return ports;
}

Applicability motion_ready(const ActionQuery& query) {
  const Applicability robot = robot_applicability(query);
  if (!robot.applicable) return robot;
  if (motion_planner(query) == nullptr) {
    return Applicability::no(
        "no motion planner: the simulator's user provides one (services().provide(&planner))");
  }
  return Applicability::yes();
}

Applicability MotionAction::applicable(const ActionQuery& query) const {
  const Applicability ready = motion_ready(query);
  if (!ready.applicable) return ready;
  return applicable_to_robot(query);
}

Applicability MotionAction::applicable_to_robot(const ActionQuery& query) const {
  (void)query;
  return Applicability::yes();
}

ActionResult MotionAction::start(ActionContext& context, const ActionParams& params) {
  follower_.clear();
  forget();
  seed_.reset();
  MotionPlanner* planner = motion_planner(context.query());
  if (planner == nullptr) return ActionResult::failure(motion_ready(context.query()).reason);
  if (params.has("seed")) {
    const Expected<std::uint64_t> seed = params.seed("seed");
    if (!seed.ok()) return ActionResult::failure(seed.error());
    seed_ = seed.value();
  }
  return plan(context, params, *planner);
}

ActionResult MotionAction::tick(ActionContext& context) {
  return follower_.advance(context) ? ActionResult::success() : ActionResult::running();
}

void MotionAction::halt(ActionContext& context) {
  (void)context;
  follower_.clear();
  forget();
}

MotionRequest MotionAction::request() const {
  MotionRequest request;
  request.seed = seed_;
  return request;
}

ActionResult MotionAction::follow(Trajectory trajectory) {
  follower_.start(std::move(trajectory));
  return ActionResult::running();
}

}  // namespace selfsim::actions
