// Compiled clauses evaluated on a tree of minds: facts in believed worlds, attitudes in models.
#pragma once

#include <vector>

#include "engine/goals/compile.hpp"
#include "engine/mind/mind.hpp"
#include "engine/model/scene.hpp"

namespace selfsim {

/// Does the clause hold in `mind` (facts: in its believed world; attitudes: in its models)?
/// `knows C` = the model believes C and C holds in `mind`; `sees` asks the model's percepts.
bool holds(const CompiledClause& clause, const SceneModel& scene, const Mind& mind);

/// Does evaluating the clause in a mind of `owner` ask that owner's own percepts (a `sees` or
/// `not-sees` whose step names the owner itself, as `robot sees cup` asked of the robot's mind)?
/// Steps into other agents' models do not count: those models perceive on their own.
bool asks_own_sight(const CompiledClause& clause, const SceneModel& scene, int owner);

/// The most specific region holding the entity in `world` (objects: their position; agents:
/// their place on the floor), or -1 when it is absent or in no region.
int region_of(const SceneModel& scene, const WorldState& world, EntityRef entity);

/// The most specific region holding where `mind` believes the object or agent is, or -1 when
/// it is believed nowhere (unknown).
int believed_region(const SceneModel& scene, const Mind& mind, EntityRef entity);

/// Is the entity inside region `region` (or one of the regions inside it) in `world`?
bool in_region(const SceneModel& scene, const WorldState& world, EntityRef entity, int region);

/// Does a world fact (`in`, `carries`, `near`) hold in `world`? (An object held in a hand is in
/// no region.) A fact asked of a mind is this, on its believed world.
bool fact_holds_in(const CompiledClause& clause, const SceneModel& scene, const WorldState& world);

/// The model reached from `mind` by one agent after another (an agent's own name stays in its
/// own mind), or null when the path leaves the depth of the minds.
const Mind* follow_path(const Mind& mind, const std::vector<int>& agents);

}  // namespace selfsim
