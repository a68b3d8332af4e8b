// navigate: a standing pose for a region, then an OMPL SE(2) base motion followed frame by frame.
#include "actions/navigate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "actions/conceal.hpp"
#include "dsl/names.hpp"
#include "planners/collision.hpp"
#include "planners/concealment.hpp"

namespace selfsim::actions {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRings[] = {0.5, 0.55, 0.6, 0.7, 0.8, 0.9, 1.0};
constexpr int kDirections = 24;  // every 15 degrees

bool near(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) < 1e-3 && std::abs(wrap_angle(a.yaw - b.yaw)) < 1e-3;
}

// Of `headings` (not empty), the one nearest `heading`.
double nearest(const std::vector<double>& headings, double heading) {
  double best = headings.front();
  for (double h : headings) {
    if (std::abs(wrap_angle(h - heading)) < std::abs(wrap_angle(best - heading))) best = h;
  }
  return best;
}

bool visit_pose(const Pose2& pose, const ParameterVisitor& visit) {
  char text[96];
  std::snprintf(text, sizeof text, "%.4f %.4f %.4f", pose.x, pose.y, pose.yaw * 180 / kPi);
  return visit(ActionParams{{"pose", text}});
}

// Out from `centre` along `direction`, ring by ring from `from` metres on: the first pose where
// the robot fits turned to the heading `turn(pose, ring)` gives there (none: no pose on this
// line), visited. False when the visitor says stop.
template <class Turn, class Fits>
bool first_fitting_ring(const Vec3& centre, double direction, double from, const Pose2& here,
                        const Turn& turn, const Fits& fits, const ParameterVisitor& visit) {
  for (double ring : kRings) {
    if (ring < from - 1e-6) continue;
    Pose2 pose{centre.x() + ring * std::cos(direction), centre.y() + ring * std::sin(direction), 0};
    const std::optional<double> heading = turn(pose, ring);
    if (!heading) return true;
    pose.yaw = *heading;
    if (near(pose, here)) return true;
    if (fits(pose)) return visit_pose(pose, visit);
  }
  return true;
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
  // (near, then far) turned to each concealing heading (actions/conceal.hpp); the heading turns
  // along the walk, so the hand stays beyond the body. Where the robot, arms as they are, does
  // not fit at that heading (checked with the padding the base's motion is planned with), the
  // pose goes out along its direction from the region's centre to the first ring where it fits,
  // turned there to the concealing heading nearest the one it had.
  if (concealing_headings(query, here.x, here.y).empty()) return;  // nothing secret held
  std::optional<CollisionWorld> world;
  const auto fits = [&](const Pose2& pose) {
    if (!world) {
      CollisionOptions options;
      options.padding = motion_planner(query)->settings().base_padding;
      world.emplace(query.scene, *query.world, query.agent, options);
      world->fix_joints(query.world->agents[query.agent].joints);
    }
    return world->is_valid_base(pose);
  };
  for (int region = 0; region < static_cast<int>(scene.regions.size()); ++region) {
    const Vec3 centre = scene.regions[region].pose.translation();
    for (const std::optional<Pose2>& at : {stands[region].near_pose, stands[region].far_pose}) {
      if (!at) continue;
      const double direction = wrap_angle(at->yaw + kPi);  // from the centre to the pose
      const double from = std::hypot(at->x - centre.x(), at->y - centre.y());
      for (double heading : concealing_headings(query, at->x, at->y)) {
        if (std::abs(wrap_angle(heading - at->yaw)) < kPi / 180) continue;  // offered above
        const auto turn = [&](const Pose2& pose, double ring) -> std::optional<double> {
          if (ring <= from + 1e-6) return heading;
          const std::vector<double> there = concealing_headings(query, pose.x, pose.y);
          if (there.empty()) return std::nullopt;
          return nearest(there, heading);
        };
        if (!first_fitting_ring(centre, direction, from, here, turn, fits, visit)) return;
      }
    }
  }
  // Then, for each held secret, each region the goals want it in and each of its watchers:
  // where the robot's body stands between that watcher and the region, so that the hand puts it
  // down out of the watcher's sight: from the region's centre towards the watcher, on the first
  // ring where the robot fits turned to hide the hand from that watcher.
  const Concealment* concealment = query.services->find<Concealment>();
  for (const Concealment::Secret& secret : concealment->secrets) {
    if (secret.object < 0 || secret.object >= static_cast<int>(query.world->objects.size()) ||
        query.world->objects[secret.object].holder != query.agent) {
      continue;
    }
    for (int region : secret.destinations) {
      if (region < 0 || region >= static_cast<int>(scene.regions.size()) ||
          !stands[region].near_pose) {
        continue;  // a room, or nowhere to stand
      }
      const Vec3 centre = scene.regions[region].pose.translation();
      for (int watcher : secret.watchers) {
        if (watcher == query.agent || watcher < 0 ||
            watcher >= static_cast<int>(query.world->agents.size()) ||
            !query.world->agents[watcher].present) {
          continue;
        }
        const Pose2& from = query.world->agents[watcher].base;
        const double direction = std::atan2(from.y - centre.y(), from.x - centre.x());
        const auto turn = [&](const Pose2& pose, double) -> std::optional<double> {
          for (const ConcealingHeading& h : concealing_headings_from(query, pose.x, pose.y)) {
            if (h.watcher == watcher) return h.heading;  // the hand beyond the body from him
          }
          return std::nullopt;
        };
        if (!first_fitting_ring(centre, direction, 0, here, turn, fits, visit)) return;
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
