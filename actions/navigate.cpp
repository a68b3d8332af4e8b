// navigate: a standing pose for a region, then an OMPL SE(2) base motion followed frame by frame.
#include "actions/navigate.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include "actions/conceal.hpp"
#include "dsl/names.hpp"
#include "planners/collision.hpp"

namespace selfsim::actions {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRings[] = {0.5, 0.55, 0.6, 0.7, 0.8, 0.9, 1.0};
constexpr int kDirections = 24;  // every 15 degrees

bool near(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) < 1e-3 && std::abs(wrap_angle(a.yaw - b.yaw)) < 1e-3;
}

bool visit_pose(const Pose2& pose, const ParameterVisitor& visit) {
  char text[96];
  std::snprintf(text, sizeof text, "%.4f %.4f %.4f", pose.x, pose.y, pose.yaw * 180 / kPi);
  return visit(ActionParams{{"pose", text}});
}

}  // namespace

std::optional<Pose2> stand_pose(const ActionQuery& query, int region, double padding,
                                bool farthest) {
  const AgentState& state = query.world->agents[query.agent];
  CollisionOptions options;
  options.padding = padding;
  CollisionWorld world(query.scene, *query.world, query.agent, options);
  world.fix_joints(state.joints);
  const Vec3 centre = query.scene->regions[region].pose.translation();
  for (double ring : kRings) {
    std::optional<Pose2> best;
    double best_distance = 1e300;
    for (int k = 0; k < kDirections; ++k) {
      const double angle = 2 * kPi * k / kDirections;
      Pose2 pose{centre.x() + ring * std::cos(angle), centre.y() + ring * std::sin(angle),
                 wrap_angle(angle + kPi)};
      const double distance = std::hypot(pose.x - state.base.x, pose.y - state.base.y);
      // Ties (equal distance) go to the first direction, so the choice is deterministic.
      const double key = farthest ? -distance : distance;
      if (key < best_distance - 1e-9 && world.is_valid_base(pose)) {
        best = pose;
        best_distance = key;
      }
    }
    if (best) return best;
  }
  return std::nullopt;
}

PortList Navigate::ports() {
  return with_motion_seed(
      {choice_port("target", "region", PortType::kRegion, "the region to go and stand beside"),
       choice_port("target", "pose", PortType::kPose, "a floor pose to go to: \"X Y YAW_DEG\"")});
}

void Navigate::valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const {
  if (!applicable(query).applicable) return;
  const SceneModel& scene = *query.scene;
  const double padding = motion_planner(query)->settings().padding;
  const Pose2& here = query.world->agents[query.agent].base;
  // Each region's standing poses, nearest and farthest from the robot (none for rooms), found
  // once: each search of the rings checks up to 168 base poses against the world.
  struct Stands {
    std::optional<Pose2> near_pose, far_pose;
  };
  std::vector<Stands> stands(scene.regions.size());
  for (int region = 0; region < static_cast<int>(scene.regions.size()); ++region) {
    if (scene.regions[region].kind == "room") continue;
    stands[region].near_pose = stand_pose(query, region, padding);
    stands[region].far_pose = stand_pose(query, region, padding, true);
    if (stands[region].far_pose && stands[region].near_pose &&
        near(*stands[region].near_pose, *stands[region].far_pose)) {
      stands[region].far_pose.reset();  // one pose: the near one
    }
  }
  for (int region = 0; region < static_cast<int>(scene.regions.size()); ++region) {
    const std::optional<Pose2>& pose = stands[region].near_pose;
    if (!pose || near(*pose, here)) continue;
    if (!visit(ActionParams{{"region", scene.regions[region].name}})) return;
  }
  // Then the other end of each region's ring: the free standing pose farthest from the robot,
  // as a pose (which hand is nearer the region, and what stands between, depend on it).
  for (const Stands& stand : stands) {
    if (!stand.far_pose || near(*stand.far_pose, here)) continue;
    if (!visit_pose(*stand.far_pose, visit)) return;
  }
  // Last, while the robot holds what the goals forbid some watcher to see: each standing pose
  // (near, then far) turned to each concealing heading (actions/conceal.hpp) at which the base
  // is free there; the heading turns along the walk, so the hand stays beyond the body.
  if (concealing_headings(query, here.x, here.y).empty()) return;  // nothing secret held
  std::optional<CollisionWorld> world;
  for (const Stands& stand : stands) {
    for (const std::optional<Pose2>& at : {stand.near_pose, stand.far_pose}) {
      if (!at) continue;
      for (double heading : concealing_headings(query, at->x, at->y)) {
        const Pose2 pose{at->x, at->y, heading};
        if (std::abs(wrap_angle(heading - at->yaw)) < kPi / 180 || near(pose, here)) continue;
        if (!world) {
          CollisionOptions options;
          options.padding = padding;
          world.emplace(query.scene, *query.world, query.agent, options);
          world->fix_joints(query.world->agents[query.agent].joints);
        }
        if (world->is_valid_base(pose) && !visit_pose(pose, visit)) return;
      }
    }
  }
}

ActionResult Navigate::plan(ActionContext& context, const ActionParams& params,
                            MotionPlanner& planner) {
  const ActionQuery query = context.query();
  const SceneModel& scene = *query.scene;
  if (params.has("region") == params.has("pose")) {
    return ActionResult::failure("give exactly one of `region` and `pose`");
  }
  Pose2 goal;
  std::string what;
  if (params.has("region")) {
    const Expected<int> region = params.region("region", scene);
    if (!region.ok()) return ActionResult::failure(region.error());
    const std::optional<Pose2> pose = stand_pose(query, region.value(), planner.settings().padding);
    if (!pose) {
      return ActionResult::failure("no free place to stand beside region " +
                                   quoted(scene.regions[region.value()].name));
    }
    goal = *pose;
    what = "to region " + quoted(scene.regions[region.value()].name);
  } else {
    const Expected<Pose2> pose = params.pose("pose");
    if (!pose.ok()) return ActionResult::failure(pose.error());
    goal = pose.value();
    what = "to pose " + params.text("pose").value();
  }
  if (near(goal, query.world->agents[query.agent].base)) return ActionResult::success();
  MotionResult motion = planner.plan_base(*query.world, query.agent, goal, request());
  if (!motion.solved()) return ActionResult::failure(motion_failure(what, motion));
  return follow(std::move(motion.trajectory));
}

}  // namespace selfsim::actions
