// place: a resting spot in the region, inverse kinematics above it, an OMPL arm motion.
#include "actions/place.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "actions/grab.hpp"
#include "actions/reach.hpp"
#include "dsl/numbers.hpp"
#include "engine/model/bodies.hpp"
#include "planners/box_overlap.hpp"
#include "planners/collision.hpp"

namespace selfsim::actions {

namespace {

double half_extent(const Shape& shape, int axis) {
  switch (shape.kind) {
    case ShapeKind::kBox:
    case ShapeKind::kMesh:  // as its bounding box
      return shape.size[axis] / 2;
    case ShapeKind::kCylinder:
      return axis == 2 ? shape.length / 2 : shape.radius;
    case ShapeKind::kSphere:
      return shape.radius;
    case ShapeKind::kCapsule:
      return axis == 2 ? shape.length / 2 + shape.radius : shape.radius;
  }
  return 0;
}

// Whether `pose` is free of the objects at rest (other than `object` itself).
bool spot_free(const ActionQuery& query, int object, const Pose& pose) {
  const SceneModel& scene = *query.scene;
  const WorldState& world = *query.world;
  PlacedShape candidate{scene.objects[object].shape, pose,
                        ShapeOwner{ShapeOwner::Kind::kObject, object, 0}};
  for (int other = 0; other < static_cast<int>(scene.objects.size()); ++other) {
    if (other == object || !world.objects[other].present || world.objects[other].holder >= 0) {
      continue;
    }
    if (shapes_overlap(candidate, object_shape(scene, world, other))) return false;
  }
  return true;
}

// The offsets along one of the region's axes where the object fits: 0, +step, -step, +2 step...
std::vector<double> spot_offsets(const Shape& area, const Shape& shape, int axis) {
  const double room = half_extent(area, axis) - half_extent(shape, axis);
  const double step = 2 * half_extent(shape, axis) + 0.02;
  std::vector<double> offsets;
  for (int k = 0; k * step / 2 <= room + 1e-9; ++k) {
    const double offset = (k % 2 == 1 ? 1 : -1) * ((k + 1) / 2) * step;
    if (std::abs(offset) <= room + 1e-9) offsets.push_back(offset);
  }
  return offsets;
}

// The spot at (x, y) in the region's frame on the region's floor, upright whatever its heading.
Pose spot_at(const Region& area, double x, double y, double floor) {
  Pose local = Pose::Identity();
  local.translation() = Vec3(x, y, floor);
  Pose pose = area.pose * local;
  pose.linear() = Eigen::Matrix3d::Identity();
  return pose;
}

}  // namespace

std::optional<Pose> resting_pose(const ActionQuery& query, int object, int region) {
  const SceneModel& scene = *query.scene;
  const Region& area = scene.regions[region];
  const Shape& shape = scene.objects[object].shape;
  const double floor = -half_extent(area.shape, 2) + half_extent(shape, 2);
  std::optional<Pose> first;  // the first free spot along the region's middle line
  for (double x : spot_offsets(area.shape, shape, 0)) {
    const Pose pose = spot_at(area, x, 0, floor);
    if (spot_free(query, object, pose)) {
      first = pose;
      break;
    }
  }
  // Held by the acting robot, and that spot beyond the arm's reach where it stands (a deep
  // region approached from its side): the free spot of the whole region nearest to the arm, if
  // the arm reaches that one.
  const ObjectState& state = query.world->objects[object];
  if (!first || state.holder != query.agent || state.hand < 0) return first;
  const double tolerance = ReachOptions{}.tolerance;
  const Vec3 lift(0, 0, grasp_lift(shape));
  if (beyond_reach(query, state.hand, first->translation() + lift) <= tolerance) return first;
  std::optional<Pose> nearest;
  double nearest_beyond = tolerance;
  // A round region's corners are outside it: there the footprint must lie within its radius.
  const bool round = is_round(area.shape);
  const double footprint = std::max(half_extent(shape, 0), half_extent(shape, 1));
  for (double y : spot_offsets(area.shape, shape, 1)) {
    for (double x : spot_offsets(area.shape, shape, 0)) {
      if (round && std::hypot(x, y) + footprint > half_extent(area.shape, 0) + 1e-9) continue;
      const Pose pose = spot_at(area, x, y, floor);
      const double beyond = beyond_reach(query, state.hand, pose.translation() + lift);
      // Strictly nearer only: of spots equally far, the first in this order wins.
      if (beyond < nearest_beyond - 1e-9 && spot_free(query, object, pose)) {
        nearest = pose;
        nearest_beyond = beyond;
      }
    }
  }
  return nearest ? nearest : first;
}

PortList Place::ports() {
  return with_motion_seed({port("object", PortType::kObject, "the held object to put down"),
                           port("region", PortType::kRegion, "the region to put it in")});
}

std::string Place::problem(const ActionQuery& query, int object, int region) const {
  const SceneModel& scene = *query.scene;
  const ObjectState& state = query.world->objects[object];
  if (state.holder != query.agent || state.hand < 0) {
    return scene.objects[object].id + " is not in the robot's hands";
  }
  const std::optional<Pose> pose = resting_pose(query, object, region);
  if (!pose)
    return "no free spot for " + scene.objects[object].id + " in " + scene.regions[region].name;
  const RobotHand& hand = scene.agents[query.agent].robot->hands()[state.hand];
  const double distance = (pose->translation() - grasp_point(query, state.hand)).norm();
  if (distance > hand.reach) {
    return scene.regions[region].name + " is out of reach of the " + hand.name + " hand (" +
           fixed(distance, 2) + " m away, reach " + fixed(hand.reach, 2) + " m)";
  }
  return "";
}

Applicability Place::applicable_to_robot(const ActionQuery& query) const {
  for (int object : query.world->agents[query.agent].held) {
    if (object >= 0) return Applicability::yes();
  }
  return Applicability::no("the robot holds nothing");
}

void Place::valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const {
  if (!applicable(query).applicable) return;
  const SceneModel& scene = *query.scene;
  for (int object : query.world->agents[query.agent].held) {
    if (object < 0) continue;
    for (int region = 0; region < static_cast<int>(scene.regions.size()); ++region) {
      if (scene.regions[region].kind == "room" || !problem(query, object, region).empty()) {
        continue;
      }
      if (!visit(ActionParams{{"object", scene.objects[object].id},
                              {"region", scene.regions[region].name}})) {
        return;
      }
    }
  }
}

ActionResult Place::plan(ActionContext& context, const ActionParams& params,
                         MotionPlanner& planner) {
  const ActionQuery query = context.query();
  const SceneModel& scene = *query.scene;
  const Expected<int> object = params.object("object", scene);
  if (!object.ok()) return ActionResult::failure(object.error());
  const Expected<int> region = params.region("region", scene);
  if (!region.ok()) return ActionResult::failure(region.error());
  const std::string why = problem(query, object.value(), region.value());
  if (!why.empty()) return ActionResult::failure(why);

  const int hand = query.world->objects[object.value()].hand;
  const Pose rest = *resting_pose(query, object.value(), region.value());
  const Vec3 target =
      rest.translation() + Vec3(0, 0, grasp_lift(scene.objects[object.value()].shape));
  ReachOptions options;
  options.padding = planner.settings().padding;
  const Expected<std::vector<double>> arm = solve_reach(query, hand, target, options);
  if (!arm.ok())
    return ActionResult::failure(scene.regions[region.value()].name + ": " + arm.error());
  MotionResult motion = planner.plan_arm(*query.world, query.agent, hand, arm.value(), request());
  if (!motion.solved()) {
    return ActionResult::failure(
        motion_failure("to " + scene.regions[region.value()].name, motion));
  }
  resting_ = rest;
  return follow(std::move(motion.trajectory));
}

std::vector<Expectation> Place::expectations(const ActionQuery& query,
                                             const ActionParams& params) const {
  const Expected<int> object = params.object("object", *query.scene);
  const Expected<int> region = params.region("region", *query.scene);
  if (!object.ok() || !region.ok()) return {};
  // Before start (a search asking ahead), the spot it would choose in the queried state.
  const std::optional<Pose> pose =
      resting_ ? resting_ : resting_pose(query, object.value(), region.value());
  if (!pose) return {};
  return {Expectation::placed(object.value(), region.value(), *pose)};
}

}  // namespace selfsim::actions
