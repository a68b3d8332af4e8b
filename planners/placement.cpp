// A human's body, and each object, against the static bodies, by FCL, for `selfsim check`'s
// start warnings.
#include "planners/placement.hpp"

#include <fcl/fcl.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "dsl/names.hpp"
#include "engine/model/bodies.hpp"
#include "planners/collision_geometry.hpp"

namespace selfsim {

std::optional<std::string> human_body_contact(const SceneModel& scene, const WorldState& world,
                                              int agent) {
  if (scene.agents[agent].kind == AgentModel::Kind::kRobot || !world.agents[agent].present) {
    return std::nullopt;
  }
  std::vector<PlacedShape> body;
  append_agent_shapes(scene, world, agent, body);
  for (const PlacedShape& part : body) {
    const fcl::CollisionObjectd part_object(make_geometry(part.shape, 0), part.pose);
    for (const StaticBody& wall : scene.bodies) {
      const fcl::CollisionObjectd wall_object(make_geometry(wall.shape, 0), wall.pose);
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      fcl::collide(&part_object, &wall_object, request, result);
      if (!result.isCollision()) continue;
      return std::string(part.owner.part == 1 ? "head" : "torso") + " touches static body " +
             quoted(wall.name);
    }
  }
  return std::nullopt;
}

std::optional<std::string> object_body_contact(const SceneModel& scene, const WorldState& world,
                                               int object) {
  const ObjectState& state = world.objects[object];
  if (!state.present || state.holder >= 0) return std::nullopt;
  const Shape& shape = scene.objects[object].shape;
  double smallest = 0;
  switch (shape.kind) {
    case ShapeKind::kBox:
      smallest = shape.size.minCoeff();
      break;
    case ShapeKind::kCylinder:
      smallest = std::min(2 * shape.radius, shape.length);
      break;
    case ShapeKind::kSphere:
    case ShapeKind::kCapsule:
      smallest = 2 * shape.radius;
      break;
    case ShapeKind::kMesh:
      return std::nullopt;  // objects are primitives (docs/scene.md)
  }
  // Shrunk, the object no longer touches a surface it rests on: what it still touches, it is in.
  const double shrink = std::min(0.002, 0.25 * smallest);
  const fcl::CollisionObjectd object_shape(make_geometry(shape, -shrink), state.pose);
  for (const StaticBody& body : scene.bodies) {
    const fcl::CollisionObjectd body_shape(make_geometry(body.shape, 0), body.pose);
    if (objects_touch(&object_shape, &body_shape, 0)) return "static body " + quoted(body.name);
  }
  return std::nullopt;
}

}  // namespace selfsim
