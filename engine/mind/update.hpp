// One frame's update of a tree of minds: the worlds perceived in it and their kinematics, shared
// by every mind of the tree for that frame only (never part of a mind's value).
#pragma once

#include <vector>

#include "engine/mind/mind.hpp"
#include "engine/model/bodies.hpp"
#include "engine/sight/sight_world.hpp"

namespace selfsim {

/// What the minds of one update share: the scene, each world perceived (prepared once), scratch.
struct Mind::Update {
  Update(const SceneModel& scene, Sharing sharing) : scene(scene), worlds(scene, sharing) {}
  const SceneModel& scene;
  SightWorlds worlds;     ///< every world perceived in this update, prepared once
  std::vector<int> held;  ///< scratch: the objects a mind believes in its owner's hands

  /// Where `agent`'s eye is in `world` (by the update's shared kinematics).
  Vec3 eye(const WorldState& world, int agent) {
    return worlds.body_frames().frames(scene, world, agent).eye.translation();
  }
  /// Where `agent`'s hand `hand` is in `world`.
  Pose hand(const WorldState& world, int agent, int hand) {
    if (scene.agents[agent].kind == AgentModel::Kind::kRobot) {
      return worlds.body_frames().frames(scene, world, agent).hands[hand];
    }
    return hand_pose(scene, world, agent, hand);  // any hand index, as hand_pose() allows
  }
};

}  // namespace selfsim
