// What the search knows before it simulates: which actions can touch the goals (relevance) and
// how many actions the goals still open need at least (the estimate that orders the search).
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "engine/action/ports.hpp"
#include "engine/action/registry.hpp"
#include "engine/goals/tracker.hpp"
#include "engine/mind/mind.hpp"
#include "engine/model/scene.hpp"

namespace selfsim::search_detail {

/// The scene entities the goals name: objects, regions and agents (every agent of a kind for
/// `every human` / `some robot`), each as (EntityRef::Kind, index).
using Entities = std::set<std::pair<int, int>>;
Entities goal_entities(const SceneModel& scene, const GoalTracker& goals);

/// Adds to `entities` the region holding each object they name that the robot `agent` does not
/// hold, in `world` (the most specific one; none for an object in no region): where the robot
/// goes to take it.
void add_places_of_objects(const SceneModel& scene, const WorldState& world, int agent,
                           Entities& entities);

/// An action with these parameters is relevant when every parameter that names a scene entity
/// (ports of type object, region, agent, target) names one the goals name, or the acting robot
/// itself, and every hand it names matters to the goals: the hand holds an object the goals
/// name, or it is free while some object the goals name is not held by the robot. Parameters
/// naming neither (a posture, a pose, seconds) never make an action irrelevant.
bool relevant(const ActionType& type, const ActionParams& params, const SceneModel& scene,
              const Entities& entities, int agent, const WorldState& world);

/// The objects a goal that forbids being seen (search_samples.hpp) is about: `A not-sees O`, or
/// the objects of the facts in `A not-sees P`; none for any other goal.
std::vector<int> hidden_objects(const GoalProgress& goal);

/// Named postures the search saw fail to hide an object: (object, hand, index into the robot's
/// postures). The search learns them as it goes (learn_failed_concealments).
using FailedConcealments = std::set<std::tuple<int, int, int>>;

/// The estimate of the actions still needed for the goals not met if the sequence ended now,
/// counted on the robot's believed `world` (which may carry an action's stated expectations)
/// and the minds of `root` (docs/planning.md, "The estimate"):
///   `X in R` not holding: 1 (place), +1 (grab) when the robot does not hold X and +1 more when
///   no free hand has X within its reach (a walk, turn or posture first), +1 (navigate) when
///   the robot stands farther than 1 m from R's centre; the acting robot carries O: 1 (grab),
///   +1 when O is out of every free hand's reach; other `carries` and `X near Y`: 1;
///   an attitude (`knows`, `believes`, `sees`, `not-sees`) not holding: 1 + what its inner
///   clause needs; `not`: 1; `and`: the sum; `or`: the least. `always`/`never` goals not yet
///   broken need nothing, except a goal that forbids being seen (`not-sees`, `never ... sees`):
///   1 while an object it is about is carried by the robot, or is to be carried (an open
///   `O in R` does not hold), and not in an arm at one of the robot's named postures, or only
///   at one in `failed`; `finally`/`eventually` goals need their clause's count.
int open_goal_steps(const SceneModel& scene, const GoalTracker& goals, const Mind& root,
                    const WorldState& world, int agent,
                    const FailedConcealments& failed = FailedConcealments());

/// After a sequence was cut because a goal that forbids being seen broke, on the frame `world`
/// and `goals` show: every named posture in which the robot carried, on that frame, an object
/// the broken goal is about joins `failed`. True when one was new.
bool learn_failed_concealments(const SceneModel& scene, const GoalTracker& goals,
                               const WorldState& world, int agent, FailedConcealments& failed);

/// What makes two action boundaries the same state for the search: the robot's believed world
/// (every agent's base to 1 cm and 0.01 rad, joints and gazes to 0.01 rad, who holds which object
/// in which hand, objects' positions to 1 cm) and each goal's status and current value. Minds
/// are not compared beyond what the goals ask of them. A 64-bit digest of those numbers.
std::uint64_t state_key(const WorldState& world, const GoalTracker& goals);

/// What decides whether an action can start, for the search's memory of actions that failed at
/// once: every agent's base and joints and who holds what, objects' poses, quantised as in
/// state_key; gazes and goals are left out. A 64-bit digest.
std::uint64_t world_key(const WorldState& world);

/// The key under which the search remembers that action `type` with `params` failed at once
/// from a world of key `world` (world_key).
std::uint64_t failure_key(const std::string& type, const ActionParams& params, std::uint64_t world);

}  // namespace selfsim::search_detail
