// Goal-language clauses compiled against a scene: names become indices, once, before any frame.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "dsl/ast.hpp"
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

/// Is `agent` of `kind` (`agent` matches every agent; `human`, `robot` their own)?
bool agent_is(const SceneModel& scene, int agent, AgentKind kind);

/// Resolves a clause's names against the scene. `root_agent` is the owner of the root mind
/// (`me`/`self`; Mind::kAllSeeing when there is none). Throws InputError at the name's place
/// (with "did you mean") for unknown or misplaced names, for `me` without a root robot, for
/// `sees` of something that cannot be seen, and for paths deeper than the scene's mind_depth.
CompiledClausePtr compile_clause(const Clause& clause, const SceneModel& scene, int root_agent);

}  // namespace selfsim
