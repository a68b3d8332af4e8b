// Goals followed over simulated frames: `eventually`, `always`, `never`, `finally` decided.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dsl/ast.hpp"
#include "engine/goals/compile.hpp"
#include "engine/mind/mind.hpp"
#include "engine/model/scene.hpp"

namespace selfsim {

/// Where a goal stands: not decided yet, met, or missed for good.
enum class GoalStatus { kPending, kSatisfied, kFailed };

/// `pending`, `satisfied`, `failed`.
const char* goal_status_name(GoalStatus status);

/// One goal followed over frames.
struct GoalProgress {
  Modality modality = Modality::kFinally;
  std::string text;  ///< canonical
  CompiledClausePtr clause;
  GoalStatus status = GoalStatus::kPending;
  std::int64_t frame = -1;  ///< the frame it was decided on; -1 while pending
  bool holds_now = false;   ///< the clause's value on the last frame observed
};

/// Follows a goal set's modalities over simulated frames (a plain value: copy it with the
/// simulator's snapshot). `eventually` is met on the first frame it holds; `always` / `never`
/// fail on the first frame that breaks them; `finally` is decided by `finish` on the last
/// frame; at `finish`, an `eventually` still pending fails and an unbroken `always` / `never`
/// is met.
class GoalTracker {
 public:
  GoalTracker() = default;
  /// Compiles the goals against the scene (throws InputError as compile_clause does).
  GoalTracker(const SceneModel& scene, const std::vector<Goal>& goals, int root_agent);

  /// Evaluates every goal on the frame whose root mind is `root`.
  void observe(const SceneModel& scene, const Mind& root, std::int64_t frame);
  /// The plan ends on this frame (observe it first): decides every goal still pending.
  void finish(std::int64_t frame);

  /// Would every goal be met if the plan ended on the last observed frame?
  bool met_if_ended_now() const;
  /// Has some goal failed for good (no continuation can meet it)?
  bool any_failed() const;
  const std::vector<GoalProgress>& goals() const { return goals_; }

 private:
  std::vector<GoalProgress> goals_;
};

}  // namespace selfsim
