// Resolving a clause's names against a scene: the compiled clause that evaluation reads.
#include "engine/goals/compile.hpp"

#include "dsl/diagnostics.hpp"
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

/// Resolves a term to entities of the allowed kinds: one for a name, every object of a kind
/// for an object kind (`cylinder`), which then means "some cylinder".
std::vector<EntityRef> resolve_term(const Term& term, const SceneModel& scene, int root_agent,
                                    std::initializer_list<EntityRef::Kind> allowed,
                                    const std::string& role) {
  std::vector<EntityRef> entities;
  if (term.kind == Term::Kind::kMe) {
    if (root_agent < 0) fail(term.place, "`me` names the root robot, but this scene has none");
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
       quoted(term.text()) + " is " + entity_kind_name(entities.front().kind) + ", but " + role);
}

ResolvedSpecifier resolve_specifier(const Specifier& specifier, const SceneModel& scene,
                                    int root_agent) {
  ResolvedSpecifier resolved;
  switch (specifier.kind) {
    case Specifier::Kind::kMe:
      if (root_agent < 0) {
        fail(specifier.place,
             quoted(specifier.text()) + " names the root robot, but this scene's minds have none");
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
    compiled->kind = clause.kind();
    switch (clause.kind()) {
      case Clause::Kind::kFact:
        compile_fact(clause, *compiled);
        break;
      case Clause::Kind::kNot:
        compiled->operands.push_back(
            compile(*clause.inner(), levels, enclosing_agent, inside_sees));
        break;
      case Clause::Kind::kAnd:
      case Clause::Kind::kOr:
        for (const Clause& operand : clause.operands()) {
          compiled->operands.push_back(compile(operand, levels, enclosing_agent, inside_sees));
        }
        break;
      case Clause::Kind::kAttitude: {
        if (inside_sees) {
          fail(clause.place(), "`sees` takes an object or a fact, not another attitude");
        }
        compiled->attitude = clause.attitude();
        const Specifier agent = clause.agent();
        compiled->agent = resolve_specifier(agent, scene, root_agent);
        // Naming the mind's own owner stays in that mind (introspection): no level is used.
        const bool same_mind = compiled->agent.kind == ResolvedSpecifier::Kind::kAgent &&
                               compiled->agent.agent == enclosing_agent;
        const int needed = same_mind ? levels : levels + 1;
        if (needed > scene.mind_depth) {
          fail(agent.place, "this goes " + std::to_string(needed) +
                                " minds deep, but the scene's minds go " +
                                std::to_string(scene.mind_depth) + " deep (mind_depth)");
        }
        const int next_agent =
            compiled->agent.kind == ResolvedSpecifier::Kind::kAgent ? compiled->agent.agent : -2;
        const bool sees =
            clause.attitude() == AttitudeKind::kSees || clause.attitude() == AttitudeKind::kNotSees;
        if (const std::optional<Term> object = clause.object()) {
          const std::vector<EntityRef> seen = resolve_term(
              *object, scene, root_agent, {EntityRef::Kind::kObject, EntityRef::Kind::kAgent},
              "only objects and agents can be seen");
          compiled->object = seen.front();
          if (seen.size() > 1) return some_of(*compiled, seen, clause.attitude());
        } else {
          compiled->operands.push_back(compile(*clause.inner(), needed, next_agent, sees));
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
    compiled.relation = clause.relation();
    const Term args[2] = {clause.arg(0), clause.arg(1)};
    using K = EntityRef::Kind;
    std::vector<EntityRef> choices[2];
    switch (clause.relation()) {
      case Relation::kIn:
        choices[0] = resolve_term(args[0], scene, root_agent, {K::kObject, K::kAgent},
                                  "only objects and agents are in regions");
        choices[1] = resolve_term(args[1], scene, root_agent, {K::kRegion, K::kObject},
                                  "`in` needs a region or a container after it");
        break;
      case Relation::kCarries:
        choices[0] =
            resolve_term(args[0], scene, root_agent, {K::kAgent}, "only agents carry things");
        choices[1] =
            resolve_term(args[1], scene, root_agent, {K::kObject}, "only objects are carried");
        break;
      case Relation::kNear:
        for (int i = 0; i < 2; ++i) {
          choices[i] =
              resolve_term(args[i], scene, root_agent, {K::kObject, K::kAgent, K::kRegion}, "");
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

}  // namespace

bool agent_is(const SceneModel& scene, int agent, AgentKind kind) {
  if (kind == AgentKind::kAgent) return true;
  const bool human = scene.agents[agent].kind == AgentModel::Kind::kHuman;
  return kind == AgentKind::kHuman ? human : !human;
}

CompiledClausePtr compile_clause(const Clause& clause, const SceneModel& scene, int root_agent) {
  Compiler compiler{scene, root_agent};
  return compiler.compile(clause, 0, root_agent, false);
}

}  // namespace selfsim
