// Sequences simulated again: from the start as one Sequence, or from kept boundaries.
#include "planners/search_runs.hpp"

namespace selfsim::search_detail {

void StepFrames::action_started(const Simulator& simulator, const bt::ActionNode& node) {
  (void)node;
  starts.push_back(simulator.frame());
}

void StepFrames::action_ended(const Simulator& simulator, const bt::ActionNode& node,
                              const ActionResult& result) {
  (void)node;
  (void)result;
  ends.push_back(simulator.frame());
}

int goals_met_if_ended(const GoalTracker& goals, std::int64_t frame) {
  GoalTracker ended = goals;
  ended.finish(frame);
  int met = 0;
  for (const GoalProgress& goal : ended.goals()) met += goal.status == GoalStatus::kSatisfied;
  return met;
}

namespace {

bool all_met(const Simulator& sim) {
  return goals_met_if_ended(sim.goals(), sim.frame()) ==
         static_cast<int>(sim.goals().goals().size());
}

}  // namespace

bool meets_goals_from_start(Simulator& sim, const Simulator::Snapshot& start,
                            const ActionRegistry& registry, std::vector<PlanStep>& steps,
                            long long& frames) {
  sim.restore(start);
  sim.set_tree(sequence_tree(steps, registry, "check"));
  StepFrames step_frames;
  sim.add_listener(&step_frames);
  while (!sim.idle() && !sim.goals().any_failed()) {
    sim.step();
    ++frames;
  }
  sim.remove_listener(&step_frames);
  if (sim.goals().any_failed() || sim.tree().status() != bt::Status::kSuccess) return false;
  if (!all_met(sim)) return false;
  for (std::size_t i = 0; i < steps.size() && i < step_frames.starts.size(); ++i) {
    steps[i].start_frame = step_frames.starts[i];
    steps[i].end_frame = i < step_frames.ends.size() ? step_frames.ends[i] : -1;
  }
  return true;
}

bool meets_goals_from(Simulator& sim, const ActionRegistry& registry, std::vector<PlanStep>& steps,
                      std::vector<BoundaryPtr>& chain, std::size_t from, long long& frames) {
  chain.resize(from + 1);
  std::vector<PlanStep> run = steps;
  for (std::size_t k = from; k < run.size(); ++k) {
    const Boundary& before = *chain[k];
    sim.restore(before.state);
    sim.set_tree(bt::Tree(run[k].action, bt::action(registry, run[k].action, run[k].params)));
    const std::int64_t start = before.initial ? sim.frame() + 1 : sim.frame();
    bt::Status status = before.initial ? sim.advance() : sim.tick_in_frame();
    while (status == bt::Status::kRunning) {
      sim.settle();
      ++frames;
      if (sim.goals().any_failed()) return false;
      status = sim.advance();
    }
    if (status != bt::Status::kSuccess) return false;
    run[k].start_frame = start;
    run[k].end_frame = sim.frame();
    auto after = std::make_shared<Boundary>();
    after->state = sim.snapshot();
    chain.push_back(std::move(after));
  }
  if (run.size() == from) sim.restore(chain.back()->state);  // the plan ends at `from`
  sim.settle();                                              // the last frame's minds and goals
  ++frames;
  if (sim.goals().any_failed() || !all_met(sim)) return false;
  steps = std::move(run);
  return true;
}

void book_fates(const GoalTracker& goals, std::int64_t frame, bool violated,
                std::vector<GoalFate>& fates) {
  const std::vector<GoalProgress>& progress = goals.goals();
  if (violated) {
    for (std::size_t g = 0; g < progress.size(); ++g) {
      if (progress[g].status != GoalStatus::kFailed) continue;
      GoalFate& fate = fates[g];
      ++fate.violated;
      if (fate.earliest_violation_frame < 0 || progress[g].frame < fate.earliest_violation_frame) {
        fate.earliest_violation_frame = progress[g].frame;
      }
    }
    return;
  }
  GoalTracker ended = goals;
  ended.finish(frame);
  for (std::size_t g = 0; g < progress.size(); ++g) {
    if (ended.goals()[g].status != GoalStatus::kSatisfied) ++fates[g].unmet;
  }
}

std::string telling_goal(const GoalTracker& goals, std::int64_t frame, const std::string& end) {
  if (end == "violated") {
    for (const GoalProgress& goal : goals.goals()) {
      if (goal.status == GoalStatus::kFailed) return goal.text;
    }
    return "";
  }
  if (end != "unmet" && end != "repeated") return "";
  GoalTracker ended = goals;
  ended.finish(frame);
  for (const GoalProgress& goal : ended.goals()) {
    if (goal.status != GoalStatus::kSatisfied) return goal.text;
  }
  return "";
}

}  // namespace selfsim::search_detail
