// A human's body against the static bodies, by FCL, for `selfsim check`'s start warnings.
#include "planners/placement.hpp"

#include <fcl/fcl.h>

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

}  // namespace selfsim
