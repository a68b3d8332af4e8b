// Motion samples: the same actions with other motion seeds.
#include "planners/search_samples.hpp"

#include "planners/motion.hpp"

namespace selfsim::search_detail {

bool forbids_being_seen(const GoalProgress& goal) {
  const CompiledClause* clause = goal.clause.get();
  if (clause == nullptr || clause->kind != Clause::Kind::kAttitude) return false;
  if (clause->attitude == AttitudeKind::kNotSees) return true;
  return goal.modality == Modality::kNever && clause->attitude == AttitudeKind::kSees;
}

int hidden_goal_broken(const Problem& problem, const std::vector<PlanStep>& steps,
                       std::uint64_t seed, long long& frames, long long max_frames,
                       std::int64_t& frame) {
  const MotionPlanner* own = problem.services().find<MotionPlanner>();
  MotionPlanner planner(problem.scene().model, seed,
                        own != nullptr ? own->settings() : MotionSettings{});
  Simulator sample = problem.simulator();
  sample.services().provide(&planner);
  sample.set_tree(sequence_tree(steps, problem.registry(), "sample"));
  while (!sample.idle() && frames < max_frames) {
    sample.step();
    ++frames;
  }
  sample.finish_goals();
  for (std::size_t g = 0; g < sample.goals().goals().size(); ++g) {
    const GoalProgress& goal = sample.goals().goals()[g];
    if (goal.status == GoalStatus::kFailed && forbids_being_seen(goal)) {
      frame = goal.frame;
      return static_cast<int>(g);
    }
  }
  return -1;
}

}  // namespace selfsim::search_detail
