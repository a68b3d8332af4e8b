// The pieces of selfsim's JSON outputs (docs/simulator.md), public so renderers build on them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "engine/bt/tree.hpp"
#include "engine/goals/tracker.hpp"
#include "engine/mind/mind.hpp"
#include "engine/model/scene.hpp"
#include "engine/sim/action_log.hpp"

namespace selfsim {

/// [x, y, z] of a pose's translation.
nlohmann::ordered_json position_json(const Pose& pose);
/// The unit quaternion [w, x, y, z] of a pose's rotation.
nlohmann::ordered_json rotation_json(const Pose& pose);
/// An agent's name, or "" for -1 and indices out of range.
std::string agent_name(const SceneModel& scene, int agent);
/// An object's id, or "" for -1 and indices out of range.
std::string object_name(const SceneModel& scene, int object);
/// Whose a shape is: {kind, name[, part]}.
nlohmann::ordered_json owner_json(const SceneModel& scene, const ShapeOwner& owner);
/// A placed shape: owner, primitive, dimensions, position, rotation.
nlohmann::ordered_json shape_json(const SceneModel& scene, const PlacedShape& placed);
/// A world state: frame, every object and agent.
nlohmann::ordered_json world_json(const SceneModel& scene, const WorldState& world);
/// What one observer perceived: objects, agents and carries seen, with visible fractions.
nlohmann::ordered_json percepts_json(const SceneModel& scene, const Percepts& percepts);
/// How one belief is known, and when it was last seen.
nlohmann::ordered_json meta_json(const BeliefMeta& meta);
/// A mind and every model below it.
nlohmann::ordered_json mind_json(const SceneModel& scene, const Mind& mind);
/// Appends to `out` what every model below `mind` sees, each with its path of agent names
/// from the root (`path` is the path to `mind`).
void sees_json(const SceneModel& scene, const Mind& mind, nlohmann::ordered_json path,
               nlohmann::ordered_json& out);
/// Each goal: its text, status, the frame it was decided on, whether it holds now.
nlohmann::ordered_json goals_json(const GoalTracker& goals);
/// One action of the log: name, parameters, frames, seconds, outcome (and reason on failure).
nlohmann::ordered_json record_json(const ActionRecord& record);
/// A tree's node types and statuses, nested as the tree.
nlohmann::ordered_json statuses_json(const bt::Node& node);

}  // namespace selfsim
