// The objects the goals forbid to be seen, and who must not see them.
#include "planners/concealment.hpp"

#include <algorithm>

#include "engine/goals/compile.hpp"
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
        concealment.secrets.push_back(Concealment::Secret{object, {}});
        secret = concealment.secrets.end() - 1;
      }
      for (int watcher : watchers) {
        if (std::find(secret->watchers.begin(), secret->watchers.end(), watcher) ==
            secret->watchers.end()) {
          secret->watchers.push_back(watcher);
        }
      }
    }
  }
  return concealment;
}

}  // namespace selfsim
