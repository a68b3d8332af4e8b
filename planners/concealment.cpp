// The objects the goals forbid to be seen, and who must not see them.
#include "planners/concealment.hpp"

#include <algorithm>
#include <optional>

#include "engine/goals/compile.hpp"
#include "engine/model/bodies.hpp"
#include "engine/sight/perception.hpp"
#include "engine/sight/sight.hpp"
#include "planners/search_estimate.hpp"

namespace selfsim {

namespace {

std::vector<int> watchers_of(const SceneModel& scene, const ResolvedSpecifier& specifier) {
  if (specifier.kind == ResolvedSpecifier::Kind::kAgent) {
    return specifier.agent >= 0 ? std::vector<int>{specifier.agent} : std::vector<int>{};
  }
  std::vector<int> agents;
  for (int agent = 0; agent < static_cast<int>(scene.agents.size()); ++agent) {
    if (agent_is(scene, agent, specifier.agent_kind)) agents.push_back(agent);
  }
  return agents;
}

void add_once(int value, std::vector<int>& values) {
  if (std::find(values.begin(), values.end(), value) == values.end()) values.push_back(value);
}

// The regions `R` of the facts `object in R` anywhere in `clause`.
void destinations_of(const CompiledClause& clause, int object, std::vector<int>& regions) {
  if (clause.kind == Clause::Kind::kFact && clause.relation == Relation::kIn &&
      clause.args[0].kind == EntityRef::Kind::kObject && clause.args[0].index == object &&
      clause.args[1].kind == EntityRef::Kind::kRegion && clause.args[1].index >= 0) {
    add_once(clause.args[1].index, regions);
  }
  for (const CompiledClausePtr& operand : clause.operands) {
    destinations_of(*operand, object, regions);
  }
}

}  // namespace

Concealment concealment_of(const SceneModel& scene, const GoalTracker& goals) {
  Concealment concealment;
  for (const GoalProgress& goal : goals.goals()) {
    const std::vector<int> objects = search_detail::hidden_objects(goal);
    if (objects.empty()) continue;
    const std::vector<int> watchers = watchers_of(scene, goal.clause->agent);
    for (int object : objects) {
      auto secret =
          std::find_if(concealment.secrets.begin(), concealment.secrets.end(),
                       [object](const Concealment::Secret& s) { return s.object == object; });
      if (secret == concealment.secrets.end()) {
        concealment.secrets.push_back(Concealment::Secret{object, {}, {}});
        secret = concealment.secrets.end() - 1;
      }
      for (int watcher : watchers) add_once(watcher, secret->watchers);
    }
  }
  for (Concealment::Secret& secret : concealment.secrets) {
    for (const GoalProgress& goal : goals.goals()) {
      if (goal.clause &&
          (goal.modality == Modality::kFinally || goal.modality == Modality::kEventually)) {
        destinations_of(*goal.clause, secret.object, secret.destinations);
      }
    }
  }
  return concealment;
}

bool offers_concealment(const Concealment& concealment, ConcealingHeadings when,
                        const SceneModel& scene, const WorldState& start) {
  if (when == ConcealingHeadings::kOff) return false;
  for (const Concealment::Secret& secret : concealment.secrets) {
    if (when == ConcealingHeadings::kOn || secret.watchers.size() >= 2) return true;
  }
  std::optional<SightIndex> index;  // built only when some secret is present
  for (const Concealment::Secret& secret : concealment.secrets) {
    const ObjectState& object = start.objects[secret.object];
    if (!object.present) continue;
    for (int watcher : secret.watchers) {
      if (!index) index.emplace(world_shapes(scene, start));
      if (object_visible_fraction(scene, start, *index, watcher, secret.object) >=
          scene.visibility_threshold)
        return true;
    }
  }
  return false;
}

}  // namespace selfsim
