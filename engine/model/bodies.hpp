// Where every agent's body, eyes and hands are in a world state, and all shapes of a world.
#pragma once

#include <vector>

#include "engine/model/geometry.hpp"
#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"

namespace selfsim {

/// A human's gaze heading in `world`: toward its tracked agent's base (kTrack), else
/// AgentState::gaze_yaw. Robots look through their eye link instead.
double gaze_yaw(const SceneModel& scene, const WorldState& world, int agent);

/// Writes every human's gaze_yaw from gaze_yaw() (tracking humans turn to their target).
void update_gazes(const SceneModel& scene, WorldState& world);

/// The eye frame of an agent (looks along +x, z up) in `world`.
Pose eye_pose(const SceneModel& scene, const WorldState& world, int agent);

/// The world grasp frame of an agent's hand (robots: FK; humans: in front of the torso).
Pose hand_pose(const SceneModel& scene, const WorldState& world, int agent, int hand);

/// Appends the placed shapes of one agent's body (every robot link; a human's torso and head).
void append_agent_shapes(const SceneModel& scene, const WorldState& world, int agent,
                         std::vector<PlacedShape>& out);

/// The placed shape of one movable object (owner kObject) at its pose in `world`.
PlacedShape object_shape(const SceneModel& scene, const WorldState& world, int object);

/// Every shape in the world: static bodies, present objects, every present agent's body.
std::vector<PlacedShape> world_shapes(const SceneModel& scene, const WorldState& world);

/// Expectation: every held object (ObjectState::holder and ::hand set) is moved to its
/// holder's grasp frame.
void apply_holding(const SceneModel& scene, WorldState& world);

}  // namespace selfsim
