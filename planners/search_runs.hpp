// Whole sequences simulated again for the search's checks: from the start as one Sequence, or
// action by action from the boundaries the search kept.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/action/registry.hpp"
#include "engine/sim/simulator.hpp"
#include "planners/search.hpp"

namespace selfsim::search_detail {

/// An action boundary: the state on the frame an action ended, before that frame's minds and
/// goals were updated (a Sequence starts its next child on that same frame); or the start
/// (`initial`: the first action starts on the next frame).
struct Boundary {
  Simulator::Snapshot state;
  bool initial = false;
};
using BoundaryPtr = std::shared_ptr<const Boundary>;

/// A listener: the frames on which each action of a tree started and ended.
class StepFrames : public SimulationListener {
 public:
  void action_started(const Simulator& simulator, const bt::ActionNode& node) override;
  void action_ended(const Simulator& simulator, const bt::ActionNode& node,
                    const ActionResult& result) override;
  std::vector<std::int64_t> starts, ends;
};

/// How many goals would be met if the plan ended on the tracker's last frame.
int goals_met_if_ended(const GoalTracker& goals, std::int64_t frame);

/// The goal that tells how a tried sequence ended (`end` as in TriedSequence): for `violated`,
/// the first goal failed; for `unmet` and `repeated`, the first not met had it ended on `frame`;
/// otherwise (and when there is none) "".
std::string telling_goal(const GoalTracker& goals, std::int64_t frame, const std::string& end);

/// Books a sequence's end in each goal's fate: with `violated`, every goal failed on it counts
/// a violation (and its frame the earliest, if it is); otherwise every goal the plan would not
/// meet if it ended on `frame` counts as unmet.
void book_fates(const GoalTracker& goals, std::int64_t frame, bool violated,
                std::vector<GoalFate>& fates);

/// Simulates `steps` from `start` (the problem's start) as one Sequence, adding its frames to
/// `frames`; true when the tree succeeds and every goal is met. The steps' frames are then set
/// to those of this run.
bool meets_goals_from_start(Simulator& sim, const Simulator::Snapshot& start,
                            const ActionRegistry& registry, std::vector<PlanStep>& steps,
                            long long& frames);

/// Simulates steps[from..] action by action, each from the boundary its predecessor left, as
/// the search does (so the frames and motions are those of the Sequence); `chain` holds the
/// boundaries before each step (chain[k] after steps[0..k-1]) up to `from` and gets the rest.
/// Adds the frames to `frames`; true when every action succeeds and every goal is met, and then
/// the frames of steps[from..] are those of this run.
bool meets_goals_from(Simulator& sim, const ActionRegistry& registry, std::vector<PlanStep>& steps,
                      std::vector<BoundaryPtr>& chain, std::size_t from, long long& frames);

}  // namespace selfsim::search_detail
