// The scene loader's shared state and steps, split between scene_loader.cpp and scene_agents.cpp.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/json_input.hpp"
#include "engine/model/scene.hpp"

namespace selfsim {

/// A name as scenes may give it: letters, digits and '_', not starting with a digit, and not a
/// word of the goal language; fails at `value` otherwise.
std::string read_scene_name(const JsonValue& value);

/// One name space for agents, objects and regions, so a goal's name means one thing.
class SceneNames {
 public:
  /// Records `name` as a `what` given at `value`; fails there if the name is already used.
  void add(const JsonValue& value, const std::string& name, const std::string& what);

 private:
  std::map<std::string, std::string> seen_;  ///< name -> "what at pointer"
};

/// Reads one scene document into its model and initial world, section by section.
struct SceneLoader {
  const JsonDocument& document;
  SceneModel& scene;
  WorldState& world;
  SceneNames names;

  /// An object held from the start; resolved once the agents are read.
  struct PendingHold {
    int object;
    JsonValue agent;
    JsonValue hand;
  };
  std::vector<PendingHold> holds;
  /// How the robots' files are found (packages).
  SceneLoadOptions options;

  /// The "settings" section; a root agent is only named here and resolved after the agents.
  void load_settings(const JsonValue& settings, std::string& root_agent_name,
                     JsonValue& root_agent_value);
  /// The fixed bodies.
  void load_bodies(const JsonValue& list);
  /// The regions, then which region contains which.
  void load_regions(const JsonValue& list);
  /// The doors of region `region` (scene_doors.cpp): each on a side of its box, with its body.
  void load_doors(const JsonValue& list, int region);
  /// A region's parent is the smallest other region whose volume holds its bounding box.
  void compute_region_parents();
  /// The region a string value names, or a failure with "did you mean".
  int find_region_named(const JsonValue& value);
  /// The agent a string value names, or a failure with "did you mean".
  int find_agent_named(const JsonValue& value);
  /// The objects and where each starts: a pose, in a region, or held (pending).
  void load_objects(const JsonValue& list);
  /// A robot agent: its URDF and sidecar, posture and joint values.
  void load_robot(const JsonValue& item, AgentModel& agent, AgentState& state);
  /// A human agent: body, eyes, field of view, hands and gaze (a tracked agent is pending).
  void load_human(const JsonValue& item, AgentModel& agent, AgentState& state,
                  std::vector<std::pair<int, JsonValue>>& tracks);
  /// Every agent, then the agents that gazes track.
  void load_agents(const JsonValue& list);
  /// The objects held from the start, now that the agents and their hands are known.
  void resolve_holds();
};

}  // namespace selfsim
