// Motion samples: a candidate plan simulated again with other motion seeds.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/goals/tracker.hpp"
#include "engine/sim/problem.hpp"
#include "planners/search.hpp"

namespace selfsim::search_detail {

/// Does the goal forbid being seen (`not-sees ...`, or `never ... sees ...`)?
bool forbids_being_seen(const GoalProgress& goal);

/// Simulates `steps` from the problem's start as one Sequence with a motion planner of its own
/// seeded `seed` (the problem's planner's settings), adding its frames to `frames` and stopping
/// at `max_frames`. Returns the index of the first goal that forbids being seen and was broken,
/// with its frame in `frame`, or -1 when none was.
int hidden_goal_broken(const Problem& problem, const std::vector<PlanStep>& steps,
                       std::uint64_t seed, long long& frames, long long max_frames,
                       std::int64_t& frame);

}  // namespace selfsim::search_detail
