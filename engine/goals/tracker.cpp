// Goals followed over simulated frames: each modality decided on its frame.
#include "engine/goals/tracker.hpp"

#include "engine/goals/evaluate.hpp"

namespace selfsim {

const char* goal_status_name(GoalStatus status) {
  switch (status) {
    case GoalStatus::kPending:
      return "pending";
    case GoalStatus::kSatisfied:
      return "satisfied";
    case GoalStatus::kFailed:
      return "failed";
  }
  return "pending";
}

GoalTracker::GoalTracker(const SceneModel& scene, const std::vector<Goal>& goals, int root_agent) {
  for (const Goal& goal : goals) {
    GoalProgress progress;
    progress.modality = goal.modality;
    progress.text = goal.text();
    progress.clause = compile_clause(*goal.clause, scene, root_agent);
    goals_.push_back(std::move(progress));
  }
}

void GoalTracker::observe(const SceneModel& scene, const Mind& root, std::int64_t frame) {
  for (GoalProgress& goal : goals_) {
    goal.holds_now = holds(*goal.clause, scene, root);
    if (goal.status != GoalStatus::kPending) continue;
    switch (goal.modality) {
      case Modality::kEventually:
        if (goal.holds_now) goal.status = GoalStatus::kSatisfied, goal.frame = frame;
        break;
      case Modality::kAlways:
        if (!goal.holds_now) goal.status = GoalStatus::kFailed, goal.frame = frame;
        break;
      case Modality::kNever:
        if (goal.holds_now) goal.status = GoalStatus::kFailed, goal.frame = frame;
        break;
      case Modality::kFinally:
        break;
    }
  }
}

void GoalTracker::finish(std::int64_t frame) {
  for (GoalProgress& goal : goals_) {
    if (goal.status != GoalStatus::kPending) continue;
    const bool met = goal.modality == Modality::kFinally ? goal.holds_now
                                                         : goal.modality != Modality::kEventually;
    goal.status = met ? GoalStatus::kSatisfied : GoalStatus::kFailed;
    goal.frame = frame;
  }
}

bool GoalTracker::met_if_ended_now() const {
  for (const GoalProgress& goal : goals_) {
    if (goal.status == GoalStatus::kFailed) return false;
    if (goal.modality == Modality::kFinally && !goal.holds_now) return false;
    if (goal.modality == Modality::kEventually && goal.status != GoalStatus::kSatisfied) {
      return false;
    }
  }
  return true;
}

bool GoalTracker::any_failed() const {
  for (const GoalProgress& goal : goals_) {
    if (goal.status == GoalStatus::kFailed) return true;
  }
  return false;
}

}  // namespace selfsim
