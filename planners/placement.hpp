// Where agents stand at the start: the static bodies a human's torso or head stands inside.
#pragma once

#include <optional>
#include <string>

#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"

namespace selfsim {

/// The first static body (wall, table) that the torso or head of agent `agent`, a human, touches
/// at its place in `world`, described ("torso touches static body 'wall'"); nothing when it
/// stands free or is absent. Robots are checked by CollisionWorld::first_contact.
std::optional<std::string> human_body_contact(const SceneModel& scene, const WorldState& world,
                                              int agent);

}  // namespace selfsim
