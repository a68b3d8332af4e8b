// The checks of a scene's start shared by `check`, `plan` and `simulate`.
#include "cli/start_warnings.hpp"

#include <optional>
#include <ostream>

#include "actions/motion_action.hpp"
#include "dsl/names.hpp"
#include "planners/collision.hpp"
#include "planners/placement.hpp"

namespace selfsim::cli {

// Each robot's start checked by FCL as a motion planner will check it (scene bodies, objects,
// other agents, its own links, what it holds): a robot that starts touching something can load
// and be observed, but no motion from there can be planned.
std::vector<StartFinding> start_findings(const Scene& scene) {
  std::vector<StartFinding> findings;
  for (std::size_t i = 0; i < scene.model->agents.size(); ++i) {
    const AgentModel& agent = scene.model->agents[i];
    const std::string at = "at /agents/" + std::to_string(i) + ": ";
    if (agent.kind != AgentModel::Kind::kRobot) {
      // A human inside a wall sees from inside it: the scene is valid, but surely not meant.
      const std::optional<std::string> contact =
          human_body_contact(*scene.model, scene.initial, static_cast<int>(i));
      if (contact) {
        findings.push_back(
            {agent.name + " at its start: inside a static body: " + *contact,
             at + "human " + quoted(agent.name) + " stands inside a static body: " + *contact});
      }
      continue;
    }
    if (!scene.initial.agents[i].present) continue;
    const AgentState& state = scene.initial.agents[i];
    const CollisionWorld world(scene.model, scene.initial, static_cast<int>(i));
    const std::optional<Contact> contact = world.first_contact(state.base, state.joints);
    // An arm on an object at rest is lifted off it before a motion (actions/motion_action.hpp).
    const bool arm_on_object =
        contact && actions::arm_on_resting_object(*scene.model, scene.initial, static_cast<int>(i),
                                                  *contact) >= 0;
    if (contact) {
      findings.push_back({agent.name + " at its start: in collision: " + contact->description,
                          at + "robot " + quoted(agent.name) +
                              " starts in collision: " + contact->description +
                              (arm_on_object ? " (a motion first lifts that hand off it, if it can)"
                                             : " (no motion can be planned from there)")});
    } else {
      findings.push_back({agent.name + " at its start: free of collision", ""});
    }
  }
  for (std::size_t i = 0; i < scene.model->objects.size(); ++i) {
    // An object inside a body is hidden there, and no hand reaches it without touching the body.
    const std::optional<std::string> inside =
        object_body_contact(*scene.model, scene.initial, static_cast<int>(i));
    if (!inside) continue;
    const std::string& id = scene.model->objects[i].id;
    findings.push_back({id + " at its start: inside " + *inside,
                        "at /objects/" + std::to_string(i) + ": object " + quoted(id) +
                            " starts inside " + *inside +
                            " (hidden in it, and no hand can reach it without touching it)"});
  }
  return findings;
}

void print_start_warnings(const std::vector<StartFinding>& findings, const std::string& file,
                          std::ostream& out) {
  for (const StartFinding& finding : findings) {
    if (!finding.warning.empty()) out << file << ": warning: " << finding.warning << "\n";
  }
}

}  // namespace selfsim::cli
