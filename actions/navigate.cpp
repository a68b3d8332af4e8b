// navigate: a standing pose for a region, then an OMPL SE(2) base motion followed frame by frame.
#include "actions/navigate.hpp"

#include <cmath>

#include "planners/collision.hpp"

namespace selfsim::actions {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRings[] = {0.5, 0.55, 0.6, 0.7, 0.8, 0.9, 1.0};
constexpr int kDirections = 24;  // every 15 degrees

bool near(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) < 1e-3 && std::abs(wrap_angle(a.yaw - b.yaw)) < 1e-3;
}

}  // namespace

std::optional<Pose2> stand_pose(const ActionContext& context, int region, double padding) {
  const AgentState& state = context.world->agents[context.agent];
  CollisionOptions options;
  options.padding = padding;
  CollisionWorld world(context.scene, *context.world, context.agent, options);
  world.fix_joints(state.joints);
  const Vec3 centre = context.scene->regions[region].pose.translation();
  for (double ring : kRings) {
    std::optional<Pose2> best;
    double best_distance = 1e300;
    for (int k = 0; k < kDirections; ++k) {
      const double angle = 2 * kPi * k / kDirections;
      Pose2 pose{centre.x() + ring * std::cos(angle), centre.y() + ring * std::sin(angle),
                 wrap_angle(angle + kPi)};
      const double distance = std::hypot(pose.x - state.base.x, pose.y - state.base.y);
      // Ties (equal distance) go to the first direction, so the choice is deterministic.
      if (distance < best_distance - 1e-9 && world.is_valid_base(pose)) {
        best = pose;
        best_distance = distance;
      }
    }
    if (best) return best;
  }
  return std::nullopt;
}

PortList Navigate::ports() {
  return {choice_port("target", "region", PortType::kRegion, "the region to go and stand beside"),
          choice_port("target", "pose", PortType::kPose, "a floor pose to go to: \"X Y YAW_DEG\"")};
}

Applicability Navigate::applicable(const ActionContext& context) const {
  return robot_applicability(context);
}

void Navigate::valid_parameters(const ActionContext& context, const ParameterVisitor& visit) const {
  if (!applicable(context).applicable) return;
  const SceneModel& scene = *context.scene;
  for (int region = 0; region < static_cast<int>(scene.regions.size()); ++region) {
    if (scene.regions[region].kind == "room") continue;
    const std::optional<Pose2> pose = stand_pose(context, region, planner_->settings().padding);
    if (!pose || near(*pose, context.world->agents[context.agent].base)) continue;
    if (!visit(ActionParams{{"region", scene.regions[region].name}})) return;
  }
}

ActionResult Navigate::start(ActionContext& context, const ActionParams& params) {
  follower_.clear();
  const SceneModel& scene = *context.scene;
  if (params.has("region") == params.has("pose")) {
    return ActionResult::failure("give exactly one of 'region' and 'pose'");
  }
  Pose2 goal;
  std::string what;
  if (params.has("region")) {
    const Expected<int> region = params.region("region", scene);
    if (!region.ok()) return ActionResult::failure(region.error());
    const std::optional<Pose2> pose =
        stand_pose(context, region.value(), planner_->settings().padding);
    if (!pose) {
      return ActionResult::failure("no free place to stand beside region '" +
                                   scene.regions[region.value()].name + "'");
    }
    goal = *pose;
    what = "to region '" + scene.regions[region.value()].name + "'";
  } else {
    const Expected<Pose2> pose = params.pose("pose");
    if (!pose.ok()) return ActionResult::failure(pose.error());
    goal = pose.value();
    what = "to pose " + params.text("pose").value();
  }
  if (near(goal, context.world->agents[context.agent].base)) return ActionResult::success();
  MotionResult motion = planner_->plan_base(*context.world, context.agent, goal);
  if (!motion.solved()) return ActionResult::failure(motion_failure(what, motion));
  follower_.start(std::move(motion.trajectory));
  return ActionResult::running();
}

ActionResult Navigate::tick(ActionContext& context) {
  return follower_.advance(context) ? ActionResult::success() : ActionResult::running();
}

void Navigate::halt(ActionContext& context) {
  (void)context;
  follower_.clear();
}

}  // namespace selfsim::actions
