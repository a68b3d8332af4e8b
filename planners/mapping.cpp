// Mapping a plan's objects to the real robot's beliefs: identity first, then similarity.
#include "planners/mapping.hpp"

#include <cmath>

#include "engine/sim/simulator.hpp"

namespace selfsim {

namespace {

bool names_object(const PortSpec& port, const std::string& value, const SceneModel& scene) {
  if (port.type == PortType::kObject) return true;
  return port.type == PortType::kTarget && scene.find_object(value) >= 0;
}

double distance(const WorldState& a, int object_a, const WorldState& b, int object_b) {
  return (a.objects[object_a].pose.translation() - b.objects[object_b].pose.translation()).norm();
}

MappedObject map_object(const std::string& key, const std::string& planned_id,
                        const WorldState& planned, const SceneModel& scene, const WorldState& real,
                        const MappingRules& rules) {
  MappedObject out{key, planned_id, "", "none", 0};
  const int object = scene.find_object(planned_id);
  if (object < 0 || !planned.objects[object].present) return out;
  // 1. The same id, where the plan believed it.
  if (real.objects[object].present) {
    const double d = distance(planned, object, real, object);
    if (d <= rules.same_place_m) return MappedObject{key, planned_id, planned_id, "same id", d};
  }
  // 2. The nearest of the same kind and colour where the plan believed it.
  const ObjectModel& model = scene.objects[object];
  int best = -1;
  double best_d = 0;
  for (int other = 0; other < static_cast<int>(scene.objects.size()); ++other) {
    if (other == object || !real.objects[other].present) continue;
    if (scene.objects[other].kind != model.kind || scene.objects[other].colour != model.colour) {
      continue;
    }
    const double d = distance(planned, object, real, other);
    if (d <= rules.same_place_m && (best < 0 || d < best_d)) {
      best = other;
      best_d = d;
    }
  }
  if (best >= 0) return MappedObject{key, planned_id, scene.objects[best].id, "similar", best_d};
  // 3. The same id, wherever it is believed now.
  if (real.objects[object].present) {
    return MappedObject{key, planned_id, planned_id, "same id, moved",
                        distance(planned, object, real, object)};
  }
  return out;
}

}  // namespace

Mapping map_to_beliefs(const std::vector<PlanStep>& steps,
                       const std::vector<WorldState>& planned_worlds, const SceneModel& scene,
                       const ActionRegistry& registry, const WorldState& real,
                       const MappingRules& rules) {
  Mapping mapping;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    MappedStep mapped{steps[i], {}};
    const ActionType* type = registry.find(steps[i].action);
    if (type == nullptr || i >= planned_worlds.size()) {
      mapping.complete = false;
      mapping.steps.push_back(mapped);
      continue;
    }
    for (const PortSpec& port : type->ports) {
      if (!steps[i].params.has(port.key)) continue;
      const std::string& value = steps[i].params.values().at(port.key);
      if (!names_object(port, value, scene)) continue;
      MappedObject object = map_object(port.key, value, planned_worlds[i], scene, real, rules);
      if (object.mapped.empty()) {
        mapping.complete = false;
      } else {
        mapped.step.params.set(port.key, object.mapped);
      }
      mapped.objects.push_back(std::move(object));
    }
    mapping.steps.push_back(std::move(mapped));
  }
  return mapping;
}

void ActionStartWorlds::action_started(const Simulator& simulator, const bt::ActionNode& node) {
  (void)node;
  worlds_.push_back(simulator.world());
}

}  // namespace selfsim
