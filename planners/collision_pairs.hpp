// Which of a robot's collision shapes are tested against each other for self-collision, and how
// a contact's parts are named.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/model/geometry.hpp"
#include "engine/model/robot_model.hpp"
#include "engine/model/scene.hpp"

namespace selfsim {

/// One of a robot's collision shapes: the link it moves with, and for a held object the hand
/// link holding it (-1 for the robot's own shapes).
struct SelfShape {
  int link = 0;
  int held_by_link = -1;
};

/// The pairs (i < k) of `shapes` tested for self-collision: two of the robot's own shapes unless
/// they are on one link, on adjacent links or on a pair RobotModel::allowed_collisions lists; a
/// held object and a link unless the link is its hand link or next to it; two held objects.
std::vector<std::pair<int, int>> self_collision_pairs(const RobotModel& robot,
                                                      const std::vector<SelfShape>& shapes);

/// Whether `owner` is in `owners`, agents matched on kind and index alone (every part).
bool owner_listed(const std::vector<ShapeOwner>& owners, const ShapeOwner& owner);

/// A shape's owner as contacts name it: "static body 'table'", "object 'cylinder'", "link
/// 'left_hand_link'" (a link of robot `agent`, the one checked), "agent 'human' torso".
std::string describe_owner(const SceneModel& scene, int agent, const ShapeOwner& owner);

}  // namespace selfsim
