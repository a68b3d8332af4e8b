// A found plan simulated again and reported: the readable account and the `--json` plan object.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "engine/sim/action_log.hpp"
#include "engine/sim/problem.hpp"
#include "engine/sim/simulator.hpp"
#include "planners/search.hpp"

namespace selfsim {

/// Runs `tree` (the plan's) in `simulator` (fresh from the problem, with the motion planner the
/// search used) to its end, logging its actions in `log`, and decides the goals on its last
/// frame. Returns whether the tree succeeded and every goal was met: what `simulate` would say.
bool replay_plan(Simulator& simulator, const bt::Tree& tree, ActionLog& log,
                 std::int64_t max_frames);

/// How a goal was decided, in words: "held first on frame 212 (7.07 s)", "held on none of
/// frames 1..480", "broken on frame 95 (3.17 s)".
std::string goal_account(const GoalProgress& goal, std::int64_t last_frame, double dt);

/// The plan object of `selfsim plan --json` (docs/planning.md): status (`found` /
/// `not_found`), goalset, seed, actions (from the replay), goals (from the replay, each with
/// its account), fates (over the search), stats, and the tree in the form `simulate` reads.
nlohmann::ordered_json plan_json(const Problem& problem, const SearchResult& result,
                                 const Simulator& replay, const ActionLog& log,
                                 const bt::Tree& tree, bool found);

}  // namespace selfsim
