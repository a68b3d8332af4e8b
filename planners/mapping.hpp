// Mapping back (the paper's section 4.2.2): a plan's parameters name the hypothetical robot's
// objects as it believed them; before the real robot acts, each is mapped to an object of the
// real robot's beliefs by identity and by similarity of key properties (docs/planning.md).
#pragma once

#include <string>
#include <vector>

#include "engine/action/registry.hpp"
#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"
#include "engine/sim/listener.hpp"
#include "planners/search.hpp"

namespace selfsim {

/// How one object parameter was mapped.
struct MappedObject {
  std::string key;        ///< the port ("object", "target")
  std::string planned;    ///< the id the plan names
  std::string mapped;     ///< the real belief's id; "" when nothing matches
  std::string rule;       ///< "same id", "same id, moved", "similar", "none"
  double distance_m = 0;  ///< from where the plan believed it to where the real belief has it
};

/// One step with its parameters mapped.
struct MappedStep {
  PlanStep step;  ///< the action with the mapped parameters
  std::vector<MappedObject> objects;
};

/// The whole plan mapped; `complete` is false when some object matched nothing.
struct Mapping {
  std::vector<MappedStep> steps;
  bool complete = true;
};

/// Settings of the similarity rules.
struct MappingRules {
  double same_place_m = 0.25;  ///< an object within this of where the plan believed it is there
};

/// Maps each step's object parameters (ports of type object, and targets naming an object) from
/// the hypothetical world the step started in (`planned_worlds[i]`, one per step) to `real`, the
/// real robot's believed world, by these rules in order:
///   1. the object of the same id, believed within `same_place_m` of where the plan had it:
///      "same id";
///   2. else the nearest present object of the same kind and colour within `same_place_m`:
///      "similar" (what the plan meant is where it believed it);
///   3. else the object of the same id, wherever it is believed: "same id, moved";
///   4. else nothing: "none", and the mapping is not complete.
/// Objects held by the robot are compared where they are held, so an object the plan carries
/// maps to what the real robot holds in that hand. Other parameters are kept as they are.
Mapping map_to_beliefs(const std::vector<PlanStep>& steps,
                       const std::vector<WorldState>& planned_worlds, const SceneModel& scene,
                       const ActionRegistry& registry, const WorldState& real,
                       const MappingRules& rules = {});

/// Records the believed world at the start of each action of a simulation (attach it to the
/// plan's re-simulation to get `planned_worlds`).
class ActionStartWorlds : public SimulationListener {
 public:
  void action_started(const Simulator& simulator, const bt::ActionNode& node) override;
  const std::vector<WorldState>& worlds() const { return worlds_; }

 private:
  std::vector<WorldState> worlds_;
};

}  // namespace selfsim
