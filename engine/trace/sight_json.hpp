// The trace's sight: every agent's eye, and the sight lines that decided each goal (docs/trace.md).
#pragma once

#include <nlohmann/json.hpp>

#include "engine/goals/tracker.hpp"
#include "engine/mind/mind.hpp"
#include "engine/model/scene.hpp"

namespace selfsim {

/// Every present agent's eye in `world`: position, forward and up, fields of view, range.
nlohmann::ordered_json eyes_json(const SceneModel& scene, const WorldState& world);

/// The sight lines that decided each goal's clause on this frame, evaluated on the tree of
/// minds under `root`: for each agent whose sight a goal asks (down its path) and each thing
/// whose being seen it asks, the one line that tells the verdict, with where it was blocked.
nlohmann::ordered_json sight_lines_json(const SceneModel& scene, const Mind& root,
                                        const GoalTracker& goals);

}  // namespace selfsim
