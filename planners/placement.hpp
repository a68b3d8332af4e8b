// Where agents and objects are at the start: the static bodies a human's torso or head stands
// inside, and those an object lies inside.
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

/// The first static body that object `object` overlaps at its place in `world` by more than
/// 2 mm (a quarter of its smallest extent for a smaller object), named ("static body `shelf`");
/// nothing when it is free, rests on a body's surface, is held or is absent. An object inside a
/// table or an occluder is hidden there and no hand reaches it without touching the body.
std::optional<std::string> object_body_contact(const SceneModel& scene, const WorldState& world,
                                               int object);

}  // namespace selfsim
