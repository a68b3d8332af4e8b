// Resolving clause names against a scene, evaluating clauses on minds, and tracking modalities.
#include "engine/goals/goal_eval.hpp"

#include <cmath>

#include "dsl/names.hpp"

namespace selfsim {
namespace {

constexpr double kNearDistance = 0.8;  // metres on the floor: an arm's reach

[[noreturn]] void fail(const SourcePlace& place, const std::string& message) {
  throw InputError({place, message, ""});
}

std::string entity_kind_name(EntityRef::Kind kind) {
  switch (kind) {
    case EntityRef::Kind::kObject:
      return "an object";
    case EntityRef::Kind::kAgent:
      return "an agent";
    case EntityRef::Kind::kRegion:
      return "a region";
  }
  return "a name";
}

bool agent_is(const SceneModel& scene, int agent, AgentKind kind) {
  if (kind == AgentKind::kAgent) return true;
  const bool human = scene.agents[agent].kind == AgentModel::Kind::kHuman;
  return kind == AgentKind::kHuman ? human : !human;
}

/// Resolves a term to entities of the allowed kinds: one for a name, every object of a kind
/// for an object kind (`cylinder`), which then means "some cylinder".
std::vector<EntityRef> resolve_term(const Term& term, const SceneModel& scene, int root_agent,
                                    std::initializer_list<EntityRef::Kind> allowed,
                                    const std::string& role) {
  std::vector<EntityRef> entities;
  if (term.kind == Term::Kind::kMe) {
    if (root_agent < 0) fail(term.place, "'me' names the root robot, but this scene has none");
    entities.push_back({EntityRef::Kind::kAgent, root_agent});
  } else if (int o = scene.find_object(term.name); o >= 0) {
    entities.push_back({EntityRef::Kind::kObject, o});
  } else if (int a = scene.find_agent(term.name); a >= 0) {
    entities.push_back({EntityRef::Kind::kAgent, a});
  } else if (int r = scene.find_region(term.name); r >= 0) {
    entities.push_back({EntityRef::Kind::kRegion, r});
  } else {
    for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
      if (scene.objects[i].kind == term.name) entities.push_back({EntityRef::Kind::kObject, i});
    }
  }
  if (entities.empty()) {
    fail(term.place, unknown_name("name", term.name) + did_you_mean(term.name, scene.names()));
  }
  for (EntityRef::Kind kind : allowed) {
    if (kind == entities.front().kind) return entities;
  }
  fail(term.place,
       "'" + term.text() + "' is " + entity_kind_name(entities.front().kind) + ", but " + role);
}

ResolvedSpecifier resolve_specifier(const Specifier& specifier, const SceneModel& scene,
                                    int root_agent) {
  ResolvedSpecifier resolved;
  switch (specifier.kind) {
    case Specifier::Kind::kMe:
      if (root_agent < 0) {
        fail(specifier.place,
             "'" + specifier.text() + "' names the root robot, but this scene's minds have none");
      }
      resolved.agent = root_agent;
      return resolved;
    case Specifier::Kind::kName: {
      const NameLookup found = look_up_name(specifier.name, scene.agent_names(), "agent");
      if (!found.found()) fail(specifier.place, found.problem);
      resolved.agent = found.index;
      return resolved;
    }
    case Specifier::Kind::kEvery:
    case Specifier::Kind::kSome:
      resolved.kind = specifier.kind == Specifier::Kind::kEvery ? ResolvedSpecifier::Kind::kEvery
                                                                : ResolvedSpecifier::Kind::kSome;
      resolved.agent_kind = specifier.agent_kind;
      return resolved;
  }
  return resolved;
}

struct Compiler {
  const SceneModel& scene;
  int root_agent;

  CompiledClausePtr compile(const Clause& clause, int levels, int enclosing_agent,
                            bool inside_sees) {
    auto compiled = std::make_shared<CompiledClause>();
    compiled->kind = clause.kind;
    switch (clause.kind) {
      case Clause::Kind::kFact:
        compile_fact(clause, *compiled);
        break;
      case Clause::Kind::kNot:
        compiled->operands.push_back(compile(*clause.inner, levels, enclosing_agent, inside_sees));
        break;
      case Clause::Kind::kAnd:
      case Clause::Kind::kOr:
        for (const ClausePtr& operand : clause.operands) {
          compiled->operands.push_back(compile(*operand, levels, enclosing_agent, inside_sees));
        }
        break;
      case Clause::Kind::kAttitude: {
        if (inside_sees) {
          fail(clause.place, "'sees' takes an object or a fact, not another attitude");
        }
        compiled->attitude = clause.attitude;
        compiled->agent = resolve_specifier(clause.agent, scene, root_agent);
        // Naming the mind's own owner stays in that mind (introspection): no level is used.
        const bool same_mind = compiled->agent.kind == ResolvedSpecifier::Kind::kAgent &&
                               compiled->agent.agent == enclosing_agent;
        const int needed = same_mind ? levels : levels + 1;
        if (needed > scene.mind_depth) {
          fail(clause.agent.place, "this goes " + std::to_string(needed) +
                                       " minds deep, but the scene's minds go " +
                                       std::to_string(scene.mind_depth) + " deep (mind_depth)");
        }
        const int next_agent =
            compiled->agent.kind == ResolvedSpecifier::Kind::kAgent ? compiled->agent.agent : -2;
        const bool sees =
            clause.attitude == AttitudeKind::kSees || clause.attitude == AttitudeKind::kNotSees;
        if (clause.object) {
          const std::vector<EntityRef> seen =
              resolve_term(*clause.object, scene, root_agent,
                           {EntityRef::Kind::kObject, EntityRef::Kind::kAgent},
                           "only objects and agents can be seen");
          compiled->object = seen.front();
          if (seen.size() > 1) return some_of(*compiled, seen, clause.attitude);
        } else {
          compiled->operands.push_back(compile(*clause.inner, needed, next_agent, sees));
        }
        break;
      }
    }
    return compiled;
  }

  /// `S sees cylinder` with several cylinders: S sees one of them (not-sees: none of them).
  static CompiledClausePtr some_of(const CompiledClause& single, const std::vector<EntityRef>& all,
                                   AttitudeKind attitude) {
    auto any = std::make_shared<CompiledClause>();
    any->kind = Clause::Kind::kOr;
    for (const EntityRef& entity : all) {
      auto one = std::make_shared<CompiledClause>(single);
      one->attitude = AttitudeKind::kSees;
      one->object = entity;
      any->operands.push_back(one);
    }
    if (attitude == AttitudeKind::kSees) return any;
    auto none = std::make_shared<CompiledClause>();
    none->kind = Clause::Kind::kNot;
    none->operands.push_back(any);
    return none;
  }

  /// A fact; an object kind among its arguments makes it "for some object of that kind".
  void compile_fact(const Clause& clause, CompiledClause& compiled) {
    compiled.relation = clause.relation;
    using K = EntityRef::Kind;
    std::vector<EntityRef> choices[2];
    switch (clause.relation) {
      case Relation::kIn:
        choices[0] = resolve_term(clause.args[0], scene, root_agent, {K::kObject, K::kAgent},
                                  "only objects and agents are in regions");
        choices[1] = resolve_term(clause.args[1], scene, root_agent, {K::kRegion, K::kObject},
                                  "'in' needs a region or a container after it");
        break;
      case Relation::kCarries:
        choices[0] = resolve_term(clause.args[0], scene, root_agent, {K::kAgent},
                                  "only agents carry things");
        choices[1] = resolve_term(clause.args[1], scene, root_agent, {K::kObject},
                                  "only objects are carried");
        break;
      case Relation::kNear:
        for (int i = 0; i < 2; ++i) {
          choices[i] = resolve_term(clause.args[i], scene, root_agent,
                                    {K::kObject, K::kAgent, K::kRegion}, "");
        }
        break;
    }
    compiled.args[0] = choices[0].front();
    compiled.args[1] = choices[1].front();
    if (choices[0].size() == 1 && choices[1].size() == 1) return;
    CompiledClause single = compiled;
    compiled.kind = Clause::Kind::kOr;
    for (const EntityRef& first : choices[0]) {
      for (const EntityRef& second : choices[1]) {
        auto one = std::make_shared<CompiledClause>(single);
        one->args[0] = first;
        one->args[1] = second;
        compiled.operands.push_back(one);
      }
    }
  }
};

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

bool region_contains(const Region& region, const Vec3& point) {
  return contains(PlacedShape{region.shape, region.pose, {}}, point);
}

int region_level(const SceneModel& scene, int region) {
  int level = 0;
  for (int r = region; r >= 0 && level < 1000; r = scene.regions[r].parent) ++level;
  return level;
}

bool sees_entity(const Mind& model, EntityRef entity) {
  if (entity.kind == EntityRef::Kind::kObject) return model.percepts().sees_object(entity.index);
  if (entity.kind == EntityRef::Kind::kAgent) return model.percepts().sees_agent(entity.index);
  return false;
}

bool fact_holds(const CompiledClause& clause, const SceneModel& scene, const Mind& mind) {
  switch (clause.relation) {
    case Relation::kIn: {
      if (clause.args[1].kind == EntityRef::Kind::kRegion) {
        return believed_in(scene, mind, clause.args[0], clause.args[1].index);
      }
      // In a container that is an object: inside its shape where it is believed to be.
      const ObjectState& container = mind.believed().objects[clause.args[1].index];
      const std::optional<Vec3> point = position_in(scene, mind.believed(), clause.args[0]);
      return container.present && point &&
             contains(PlacedShape{scene.objects[clause.args[1].index].shape, container.pose, {}},
                      *point);
    }
    case Relation::kCarries: {
      const ObjectState& object = mind.believed().objects[clause.args[1].index];
      return object.present && object.holder == clause.args[0].index;
    }
    case Relation::kNear: {
      const std::optional<Vec3> a = position_in(scene, mind.believed(), clause.args[0]);
      const std::optional<Vec3> b = position_in(scene, mind.believed(), clause.args[1]);
      return a && b && std::hypot(a->x() - b->x(), a->y() - b->y()) <= kNearDistance;
    }
  }
  return false;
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

CompiledClausePtr compile_clause(const Clause& clause, const SceneModel& scene, int root_agent) {
  Compiler compiler{scene, root_agent};
  return compiler.compile(clause, 0, root_agent, false);
}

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

int believed_region(const SceneModel& scene, const Mind& mind, EntityRef entity) {
  return region_of(scene, mind.believed(), entity);
}

int region_of(const SceneModel& scene, const WorldState& world, EntityRef entity) {
  const std::optional<Vec3> position = position_in(scene, world, entity);
  if (!position) return -1;
  if (entity.kind == EntityRef::Kind::kObject) return scene.region_at(*position);
  if (entity.kind == EntityRef::Kind::kRegion) return entity.index;
  // An agent stands in the regions its floor position is in, whatever their height.
  int best = -1;
  for (int r = 0; r < static_cast<int>(scene.regions.size()); ++r) {
    const Region& region = scene.regions[r];
    const Vec3 point(position->x(), position->y(), region.pose.translation().z());
    if (!region_contains(region, point)) continue;
    if (best < 0 || region_level(scene, r) > region_level(scene, best)) best = r;
  }
  return best;
}

bool believed_in(const SceneModel& scene, const Mind& mind, EntityRef entity, int region) {
  int r = believed_region(scene, mind, entity);
  for (int guard = 0; r >= 0 && guard < 1000; ++guard, r = scene.regions[r].parent) {
    if (r == region) return true;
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
    progress.text = goal.text;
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
