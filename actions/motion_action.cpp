// The motion actions' shared start, tick and halt, and where their planner comes from.
#include "actions/motion_action.hpp"

#include <algorithm>
#include <utility>

#include "actions/reach.hpp"
#include "dsl/names.hpp"
#include "engine/model/bodies.hpp"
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

namespace {

// `first` then `second` (which starts where `first` ends), as one trajectory.
Trajectory joined(const Trajectory& first, const Trajectory& second) {
  std::vector<TrajectoryPoint> points = first.waypoints();
  for (std::size_t i = 1; i < second.waypoints().size(); ++i) {
    TrajectoryPoint point = second.waypoints()[i];
    point.time += first.duration();
    points.push_back(std::move(point));
  }
  return Trajectory(std::move(points));
}

}  // namespace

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
  // The padding the motion's start will be checked with.
  const double padding =
      moves_base() ? planner->settings().base_padding : planner->settings().padding;
  const ReleasedTouch touched = released_in_touch(context.query(), padding);
  if (touched.objects.empty()) return plan(context, params, *planner);
  // First off what the hand let go of; then the motion asked for, from there.
  Expected<Trajectory> off = move_off(context.query(), touched, padding, *planner);
  if (!off.ok()) return ActionResult::failure(off.error());
  WorldState lifted = *context.world;
  const TrajectoryPoint& end = off.value().waypoints().back();
  lifted.agents[context.agent].base = end.base;
  lifted.agents[context.agent].joints = end.joints;
  apply_holding(*context.scene, lifted);
  ActionContext from_there = context;
  from_there.world = &lifted;
  const ActionResult result = plan(from_there, params, *planner);
  if (result.status == Status::kFailure) return result;
  follower_.start(joined(off.value(), follower_.trajectory()));
  return ActionResult::running();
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

// The hand whose arm's joints move `link` (it lies below one of them on the way up), or -1.
int hand_moving(const RobotModel& robot, int link) {
  for (int at = link; at >= 0;) {
    const int joint = robot.links()[at].parent_joint;
    if (joint < 0) return -1;
    const int q = robot.joints()[joint].q_index;
    for (std::size_t hand = 0; hand < robot.hands().size(); ++hand) {
      const std::vector<int>& arm = robot.hands()[hand].arm_q_indices;
      if (q >= 0 && std::find(arm.begin(), arm.end(), q) != arm.end())
        return static_cast<int>(hand);
    }
    at = robot.joints()[joint].parent_link;
  }
  return -1;
}

// Whether `contact` is a robot link on an object no one holds.
bool link_on_resting_object(const WorldState& world, const Contact& contact) {
  return contact.other.kind == ShapeOwner::Kind::kObject &&
         contact.robot_part.kind == ShapeOwner::Kind::kAgent &&
         world.objects[contact.other.index].holder < 0;
}

}  // namespace

int arm_on_resting_object(const SceneModel& scene, const WorldState& world, int agent,
                          const Contact& contact) {
  const RobotModel* robot = scene.agents[agent].robot.get();
  if (robot == nullptr || !link_on_resting_object(world, contact)) return -1;
  return hand_moving(*robot, contact.robot_part.part);
}

ReleasedTouch released_in_touch(const ActionQuery& query, double padding) {
  const AgentModel& agent = query.scene->agents[query.agent];
  if (agent.robot == nullptr) return {};
  const AgentState& state = query.world->agents[query.agent];
  CollisionOptions options;
  options.padding = padding;
  ReleasedTouch touched;
  // Each found contact is left out and the check asked again: at most one round per object.
  for (std::size_t round = 0; round <= query.scene->objects.size(); ++round) {
    const CollisionWorld world(query.scene, *query.world, query.agent, options);
    const std::optional<Contact> contact = world.first_contact(state.base, state.joints);
    if (!contact || !link_on_resting_object(*query.world, *contact)) break;
    const int hand = hand_moving(*agent.robot, contact->robot_part.part);
    if (hand < 0 || (touched.hand >= 0 && hand != touched.hand)) return {};
    touched.hand = hand;
    touched.objects.push_back(contact->other);
    options.ignored = touched.objects;
  }
  return touched;
}

ActionResult MotionAction::follow(Trajectory trajectory) {
  follower_.start(std::move(trajectory));
  return ActionResult::running();
}

MotionRequest MotionAction::request() const {
  MotionRequest request;
  request.seed = seed_;
  return request;
}

Expected<Trajectory> MotionAction::move_off(const ActionQuery& query, const ReleasedTouch& touched,
                                            double padding, MotionPlanner& planner) const {
  const AgentState& state = query.world->agents[query.agent];
  const RobotHand& hand = query.scene->agents[query.agent].robot->hands()[touched.hand];
  const Vec3 grasp = grasp_point(query, touched.hand);
  ReachOptions reach;
  reach.padding = planner.settings().padding;
  reach.ignored = touched.objects;
  CollisionOptions whole;  // the end of the lift is checked against everything
  whole.padding = padding;
  const CollisionWorld world(query.scene, *query.world, query.agent, whole);
  for (double lift : {0.04, 0.08, 0.12, 0.16}) {
    const Expected<std::vector<double>> arm =
        solve_reach(query, touched.hand, grasp + Vec3(0, 0, lift), reach);
    if (!arm.ok()) continue;
    Eigen::VectorXd q = state.joints;
    for (std::size_t k = 0; k < arm.value().size(); ++k) q[hand.arm_q_indices[k]] = arm.value()[k];
    if (world.first_contact(state.base, q)) continue;
    MotionRequest off = request();
    off.ignored = touched.objects;
    MotionResult motion =
        planner.plan_arm(*query.world, query.agent, touched.hand, arm.value(), off);
    if (motion.solved()) return std::move(motion.trajectory);
  }
  return Unexpected{"the " + hand.name + " hand cannot be lifted off " +
                    quoted(query.scene->objects[touched.objects.front().index].id) +
                    ", which it let go of (up to 16 cm)"};
}

}  // namespace selfsim::actions
