// Motion samples: a candidate's motions made again with other planner seeds, and the goals that
// forbid being seen checked against each.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/action/registry.hpp"
#include "engine/goals/tracker.hpp"
#include "engine/sim/problem.hpp"
#include "engine/sim/simulator.hpp"
#include "planners/search.hpp"

namespace selfsim::search_detail {

/// Does the goal forbid being seen (`not-sees ...`, or `never ... sees ...`)?
bool forbids_being_seen(const GoalProgress& goal);

/// The first goal of `goals` that forbids being seen and is broken, or -1.
int broken_hidden_goal(const GoalTracker& goals);

/// The key of `type`'s seed port (the first of type PortType::kSeed), or "" when it has none.
std::string seed_port(const ActionType& type);

/// The seed of motion sample `k` of a motion bound to `seed`: `seed` itself for k = 0 (the
/// plan's own motion), else splitmix64(seed + k).
std::uint64_t motion_sample_seed(std::uint64_t seed, int k);

/// `steps` with the seed of every step that has one replaced by that of sample `k`.
std::vector<PlanStep> motion_sample(const std::vector<PlanStep>& steps,
                                    const ActionRegistry& registry, int k);

/// What one motion sample broke: a goal that forbids being seen and its frame, or goal -1.
struct SampleBreak {
  int goal = -1;
  std::int64_t frame = -1;
};

/// True when nothing broke; else books the break in its goal's fate (violated, earliest frame).
bool held(const SampleBreak& broken, std::vector<GoalFate>& fates);

/// Motion samples 1 .. options.motion_samples - 1 of one action (`type`, `params` with its seed
/// bound), each run in `sampler` from `state`, a boundary of the search (`initial`: the start,
/// where the first action starts on the next frame), to the action's end; counted in
/// `stats.motion_checks` and `stats.frames`, within the options' frame limits. The first goal
/// that forbids being seen one of them broke, if any (none for an action without a seed port).
SampleBreak action_samples_broken(Simulator& sampler, const Simulator::Snapshot& state,
                                  bool initial, const ActionRegistry& registry,
                                  const ActionType& type, const ActionParams& params,
                                  const SearchOptions& options, SearchStats& stats);

/// Samples 1 .. options.motion_samples - 1 of `steps` (motion_sample), each simulated from the
/// problem's start as one Sequence; counted as above. The first goal that forbids being seen one
/// of them broke, if any.
SampleBreak plan_samples_broken(const Problem& problem, const std::vector<PlanStep>& steps,
                                const SearchOptions& options, SearchStats& stats);

}  // namespace selfsim::search_detail
