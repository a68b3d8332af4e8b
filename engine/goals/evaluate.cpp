// Evaluating compiled clauses on a tree of minds: facts in believed worlds, attitudes in models.
#include "engine/goals/evaluate.hpp"

#include <cmath>

#include "engine/model/regions.hpp"

namespace selfsim {
namespace {

constexpr double kNearDistance = 0.8;  // metres on the floor: an arm's reach

/// Where the mind believes an entity is on the floor plan and in height, if anywhere.
std::optional<Vec3> position_in(const SceneModel& scene, const WorldState& world,
                                EntityRef entity) {
  switch (entity.kind) {
    case EntityRef::Kind::kObject:
      if (!world.objects[entity.index].present) return std::nullopt;
      return world.objects[entity.index].pose.translation();
    case EntityRef::Kind::kAgent: {
      const AgentState& agent = world.agents[entity.index];
      if (!agent.present) return std::nullopt;
      return Vec3(agent.base.x, agent.base.y, 0);
    }
    case EntityRef::Kind::kRegion:
      return scene.regions[entity.index].pose.translation();
  }
  return std::nullopt;
}

bool sees_entity(const Mind& model, EntityRef entity) {
  if (entity.kind == EntityRef::Kind::kObject) return model.percepts().sees_object(entity.index);
  if (entity.kind == EntityRef::Kind::kAgent) return model.percepts().sees_agent(entity.index);
  return false;
}

bool fact_holds(const CompiledClause& clause, const SceneModel& scene, const Mind& mind) {
  return fact_holds_in(clause, scene, mind.believed());
}

/// Is the clause's content in the model's percepts (a fact seen: its objects seen and true)?
bool seen_holds(const CompiledClause& clause, const SceneModel& scene, const Mind& model) {
  switch (clause.kind) {
    case Clause::Kind::kFact:
      if (clause.relation == Relation::kCarries) {
        return model.percepts().sees_holding(clause.args[0].index, clause.args[1].index);
      }
      for (const EntityRef& arg : clause.args) {
        if (arg.kind != EntityRef::Kind::kRegion && !sees_entity(model, arg)) return false;
      }
      return fact_holds(clause, scene, model);
    case Clause::Kind::kNot:
      return !seen_holds(*clause.operands[0], scene, model);
    case Clause::Kind::kAnd:
      for (const CompiledClausePtr& operand : clause.operands) {
        if (!seen_holds(*operand, scene, model)) return false;
      }
      return true;
    case Clause::Kind::kOr:
      for (const CompiledClausePtr& operand : clause.operands) {
        if (seen_holds(*operand, scene, model)) return true;
      }
      return false;
    case Clause::Kind::kAttitude:
      return false;  // rejected by compile_clause
  }
  return false;
}

bool attitude_holds_in(const CompiledClause& clause, const SceneModel& scene, const Mind& mind,
                       const Mind& model) {
  switch (clause.attitude) {
    case AttitudeKind::kBelieves:
      return holds(*clause.operands[0], scene, model);
    case AttitudeKind::kKnows:
      return holds(*clause.operands[0], scene, model) && holds(*clause.operands[0], scene, mind);
    case AttitudeKind::kSees:
    case AttitudeKind::kNotSees: {
      const bool seen = clause.object ? sees_entity(model, *clause.object)
                                      : seen_holds(*clause.operands[0], scene, model);
      return clause.attitude == AttitudeKind::kSees ? seen : !seen;
    }
  }
  return false;
}

const Mind* step(const Mind& mind, int agent) {
  return agent == mind.owner() ? &mind : mind.model_of(agent);
}

}  // namespace

bool holds(const CompiledClause& clause, const SceneModel& scene, const Mind& mind) {
  switch (clause.kind) {
    case Clause::Kind::kFact:
      return fact_holds(clause, scene, mind);
    case Clause::Kind::kNot:
      return !holds(*clause.operands[0], scene, mind);
    case Clause::Kind::kAnd:
      for (const CompiledClausePtr& operand : clause.operands) {
        if (!holds(*operand, scene, mind)) return false;
      }
      return true;
    case Clause::Kind::kOr:
      for (const CompiledClausePtr& operand : clause.operands) {
        if (holds(*operand, scene, mind)) return true;
      }
      return false;
    case Clause::Kind::kAttitude:
      break;
  }
  const ResolvedSpecifier& agent = clause.agent;
  if (agent.kind == ResolvedSpecifier::Kind::kAgent) {
    const Mind* model = step(mind, agent.agent);
    return model != nullptr && attitude_holds_in(clause, scene, mind, *model);
  }
  const bool every = agent.kind == ResolvedSpecifier::Kind::kEvery;
  for (int a = 0; a < static_cast<int>(scene.agents.size()); ++a) {
    if (!agent_is(scene, a, agent.agent_kind)) continue;
    const Mind* model = step(mind, a);
    const bool result = model != nullptr && attitude_holds_in(clause, scene, mind, *model);
    if (every && !result) return false;
    if (!every && result) return true;
  }
  return every;
}

bool asks_own_sight(const CompiledClause& clause, const SceneModel& scene, int owner) {
  if (owner < 0) return false;
  if (clause.kind != Clause::Kind::kAttitude) {
    for (const CompiledClausePtr& operand : clause.operands) {
      if (asks_own_sight(*operand, scene, owner)) return true;
    }
    return false;
  }
  const ResolvedSpecifier& agent = clause.agent;
  const bool names_owner = agent.kind == ResolvedSpecifier::Kind::kAgent
                               ? agent.agent == owner
                               : agent_is(scene, owner, agent.agent_kind);
  if (!names_owner) return false;
  if (clause.attitude == AttitudeKind::kSees || clause.attitude == AttitudeKind::kNotSees) {
    return true;
  }
  // `robot believes ...` is the robot's own mind again: look inside.
  return !clause.operands.empty() && asks_own_sight(*clause.operands[0], scene, owner);
}

int believed_region(const SceneModel& scene, const Mind& mind, EntityRef entity) {
  return region_of(scene, mind.believed(), entity);
}

int region_of(const SceneModel& scene, const WorldState& world, EntityRef entity) {
  const std::optional<Vec3> position = position_in(scene, world, entity);
  if (!position) return -1;
  if (entity.kind == EntityRef::Kind::kObject) return scene.region_at(*position);
  if (entity.kind == EntityRef::Kind::kRegion) return entity.index;
  // An agent stands in the regions its floor position is in, whatever their height.
  return floor_region(scene, position->x(), position->y());
}

bool in_region(const SceneModel& scene, const WorldState& world, EntityRef entity, int region) {
  return region_within(scene, region_of(scene, world, entity), region);
}

bool fact_holds_in(const CompiledClause& clause, const SceneModel& scene, const WorldState& world) {
  switch (clause.relation) {
    case Relation::kIn: {
      // An object in a hand is with its holder, not in the region its hand happens to be over.
      if (clause.args[0].kind == EntityRef::Kind::kObject &&
          world.objects[clause.args[0].index].holder >= 0) {
        return false;
      }
      if (clause.args[1].kind == EntityRef::Kind::kRegion) {
        return in_region(scene, world, clause.args[0], clause.args[1].index);
      }
      // In a container that is an object: inside its shape where it is believed to be.
      const ObjectState& container = world.objects[clause.args[1].index];
      const std::optional<Vec3> point = position_in(scene, world, clause.args[0]);
      return container.present && point &&
             contains(PlacedShape{scene.objects[clause.args[1].index].shape, container.pose, {}},
                      *point);
    }
    case Relation::kCarries: {
      const ObjectState& object = world.objects[clause.args[1].index];
      return object.present && object.holder == clause.args[0].index;
    }
    case Relation::kNear: {
      const std::optional<Vec3> a = position_in(scene, world, clause.args[0]);
      const std::optional<Vec3> b = position_in(scene, world, clause.args[1]);
      return a && b && std::hypot(a->x() - b->x(), a->y() - b->y()) <= kNearDistance;
    }
  }
  return false;
}

const Mind* follow_path(const Mind& mind, const std::vector<int>& agents) {
  const Mind* current = &mind;
  for (int agent : agents) {
    current = step(*current, agent);
    if (current == nullptr) return nullptr;
  }
  return current;
}

}  // namespace selfsim
