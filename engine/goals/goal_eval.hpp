// Goal-language clauses on the tree of minds: names resolved once, then evaluated every frame.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsl/ast.hpp"
#include "engine/mind/mind.hpp"
#include "engine/model/scene.hpp"

namespace selfsim {

/// A scene entity named in a clause.
struct EntityRef {
  enum class Kind { kObject, kAgent, kRegion };
  Kind kind = Kind::kObject;
  int index = -1;
};

/// One resolved step of an agent path: one agent, or every / some agent of a kind.
struct ResolvedSpecifier {
  enum class Kind { kAgent, kEvery, kSome };
  Kind kind = Kind::kAgent;
  int agent = -1;                            ///< kAgent
  AgentKind agent_kind = AgentKind::kAgent;  ///< kEvery, kSome
};

struct CompiledClause;
/// Compiled clauses are constant and shared, like the goal ASTs they come from.
using CompiledClausePtr = std::shared_ptr<const CompiledClause>;

/// A clause whose names are scene indices; `kind` says which fields are used (as in Clause).
struct CompiledClause {
  Clause::Kind kind = Clause::Kind::kFact;
  Relation relation = Relation::kIn;             ///< kFact
  EntityRef args[2];                             ///< kFact
  AttitudeKind attitude = AttitudeKind::kKnows;  ///< kAttitude
  ResolvedSpecifier agent;                       ///< kAttitude: this step, from the enclosing mind
  std::optional<EntityRef> object;               ///< kAttitude `sees O` / `not-sees O`
  std::vector<CompiledClausePtr> operands;       ///< kNot, kAttitude (the inner clause), kAnd, kOr
};

/// Resolves a clause's names against the scene. `root_agent` is the owner of the root mind
/// (`me`/`self`; Mind::kAllSeeing when there is none). Throws InputError at the name's place
/// (with "did you mean") for unknown or misplaced names, for `me` without a root robot, for
/// `sees` of something that cannot be seen, and for paths deeper than the scene's mind_depth.
CompiledClausePtr compile_clause(const Clause& clause, const SceneModel& scene, int root_agent);

/// Does the clause hold in `mind` (facts: in its believed world; attitudes: in its models)?
/// `knows C` = the model believes C and C holds in `mind`; `sees` asks the model's percepts.
bool holds(const CompiledClause& clause, const SceneModel& scene, const Mind& mind);

/// The most specific region holding the entity in `world` (objects: their position; agents:
/// their place on the floor), or -1 when it is absent or in no region.
int region_of(const SceneModel& scene, const WorldState& world, EntityRef entity);

/// The most specific region holding where `mind` believes the object or agent is, or -1 when
/// it is believed nowhere (unknown).
int believed_region(const SceneModel& scene, const Mind& mind, EntityRef entity);

/// Is the believed entity inside region `region` (or one of the regions inside it)?
bool believed_in(const SceneModel& scene, const Mind& mind, EntityRef entity, int region);

/// The model reached from `mind` by one agent after another (an agent's own name stays in its
/// own mind), or null when the path leaves the depth of the minds.
const Mind* follow_path(const Mind& mind, const std::vector<int>& agents);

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
