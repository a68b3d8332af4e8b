// place: a resting spot in the region, inverse kinematics above it, an OMPL arm motion.
#include "actions/place.hpp"

#include <cmath>

#include "actions/grab.hpp"
#include "actions/reach.hpp"
#include "dsl/numbers.hpp"
#include "engine/model/bodies.hpp"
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

}  // namespace

std::optional<Pose> resting_pose(const ActionQuery& query, int object, int region) {
  const SceneModel& scene = *query.scene;
  const WorldState& world = *query.world;
  const Region& area = scene.regions[region];
  const Shape& shape = scene.objects[object].shape;
  const double floor = -half_extent(area.shape, 2) + half_extent(shape, 2);
  const double room = half_extent(area.shape, 0) - half_extent(shape, 0);
  const double step = 2 * half_extent(shape, 0) + 0.02;
  for (int k = 0; k * step / 2 <= room + 1e-9; ++k) {
    // Spots: 0, +step, -step, +2 step, ... along the region's own x axis.
    const double offset = (k % 2 == 1 ? 1 : -1) * ((k + 1) / 2) * step;
    if (std::abs(offset) > room + 1e-9) continue;
    Pose local = Pose::Identity();
    local.translation() = Vec3(offset, 0, floor);
    Pose pose = area.pose * local;
    pose.linear() = Eigen::Matrix3d::Identity();  // upright, whatever the region's heading
    PlacedShape candidate{shape, pose, ShapeOwner{ShapeOwner::Kind::kObject, object, 0}};
    bool free = true;
    for (int other = 0; other < static_cast<int>(scene.objects.size()) && free; ++other) {
      if (other == object || !world.objects[other].present || world.objects[other].holder >= 0) {
        continue;
      }
      free = !shapes_overlap(candidate, object_shape(scene, world, other));
    }
    if (free) return pose;
  }
  return std::nullopt;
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
