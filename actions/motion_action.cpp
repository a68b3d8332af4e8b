// The motion actions' shared start, tick and halt, and where their planner comes from.
#include "actions/motion_action.hpp"

#include <algorithm>
#include <utility>

#include "planners/collision.hpp"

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

namespace {

// Whether one of the robot's arm joints moves `link` (it lies below the joint on the way up).
bool moved_by_an_arm(const RobotModel& robot, int link) {
  for (int at = link; at >= 0;) {
    const int joint = robot.links()[at].parent_joint;
    if (joint < 0) return false;
    const int q = robot.joints()[joint].q_index;
    for (const RobotHand& hand : robot.hands()) {
      if (q >= 0 && std::find(hand.arm_q_indices.begin(), hand.arm_q_indices.end(), q) !=
                        hand.arm_q_indices.end())
        return true;
    }
    at = robot.joints()[joint].parent_link;
  }
  return false;
}

}  // namespace

std::vector<ShapeOwner> released_in_touch(const ActionQuery& query) {
  const MotionPlanner* planner = motion_planner(query);
  const AgentModel& agent = query.scene->agents[query.agent];
  if (planner == nullptr || agent.robot == nullptr) return {};
  const AgentState& state = query.world->agents[query.agent];
  CollisionOptions options;
  options.padding = planner->settings().padding;
  // Each found contact is left out and the check asked again: at most one round per object.
  for (std::size_t round = 0; round <= query.scene->objects.size(); ++round) {
    const CollisionWorld world(query.scene, *query.world, query.agent, options);
    const std::optional<Contact> contact = world.first_contact(state.base, state.joints);
    if (!contact || contact->other.kind != ShapeOwner::Kind::kObject ||
        contact->robot_part.kind != ShapeOwner::Kind::kAgent ||
        query.world->objects[contact->other.index].holder >= 0 ||
        !moved_by_an_arm(*agent.robot, contact->robot_part.part))
      break;
    options.ignored.push_back(contact->other);
  }
  return options.ignored;
}

MotionRequest MotionAction::request() const {
  MotionRequest request;
  request.seed = seed_;
  return request;
}

MotionRequest MotionAction::request(const ActionQuery& query) const {
  MotionRequest made = request();
  made.ignored = released_in_touch(query);
  return made;
}

ActionResult MotionAction::follow(Trajectory trajectory) {
  follower_.start(std::move(trajectory));
  return ActionResult::running();
}

}  // namespace selfsim::actions
