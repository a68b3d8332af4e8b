// The SceneModel's look-ups: objects, agents and regions by name, the region at a point, names.
#include <algorithm>
#include <cmath>
#include <set>

#include "engine/model/scene.hpp"

namespace selfsim {

double region_volume(const Region& region) {
  const Shape& shape = region.shape;

  switch (shape.kind) {
    case ShapeKind::kBox:
    case ShapeKind::kMesh:  // as its bounding box
      return shape.size.prod();
    case ShapeKind::kSphere:
      return 4.0 / 3.0 * M_PI * std::pow(shape.radius, 3);
    case ShapeKind::kCylinder:
      return M_PI * shape.radius * shape.radius * shape.length;
    case ShapeKind::kCapsule:
      return M_PI * shape.radius * shape.radius * (shape.length + 4.0 / 3.0 * shape.radius);
  }
  return 0;
}

int SceneModel::find_object(const std::string& id) const {
  for (int i = 0; i < static_cast<int>(objects.size()); ++i) {
    if (objects[i].id == id) return i;
  }
  return -1;
}

int SceneModel::find_agent(const std::string& agent_name) const {
  for (int i = 0; i < static_cast<int>(agents.size()); ++i) {
    if (agents[i].name == agent_name) return i;
  }
  return -1;
}

int SceneModel::find_door(const std::string& door_name) const {
  for (int i = 0; i < static_cast<int>(doors.size()); ++i) {
    if (doors[i].name == door_name) return i;
  }
  return -1;
}

int SceneModel::find_region(const std::string& region_name) const {
  for (int i = 0; i < static_cast<int>(regions.size()); ++i) {
    if (regions[i].name == region_name) return i;
  }
  return -1;
}

int SceneModel::region_at(const Vec3& point) const {
  int best = -1;
  double best_volume = INFINITY;
  for (int i = 0; i < static_cast<int>(regions.size()); ++i) {
    const double v = region_volume(regions[i]);
    if (v < best_volume && contains(PlacedShape{regions[i].shape, regions[i].pose, {}}, point)) {
      best = i;
      best_volume = v;
    }
  }
  return best;
}

std::vector<std::string> SceneModel::names() const {
  std::vector<std::string> out;
  std::set<std::string> seen;
  auto add = [&](const std::string& name) {
    if (seen.insert(name).second) out.push_back(name);
  };
  for (const AgentModel& agent : agents) add(agent.name);
  for (const ObjectModel& object : objects) add(object.id);
  for (const Region& region : regions) add(region.name);
  for (const ObjectModel& object : objects) add(object.kind);
  return out;
}

std::vector<std::string> SceneModel::object_names() const {
  return names_of(objects, &ObjectModel::id);
}

std::vector<std::string> SceneModel::agent_names() const {
  return names_of(agents, &AgentModel::name);
}

std::vector<std::string> SceneModel::region_names() const {
  return names_of(regions, &Region::name);
}

const std::vector<std::string>& human_hand_names() {
  static const std::vector<std::string> names = {"left", "right"};
  return names;
}

std::vector<std::string> SceneModel::hand_names(int agent) const {
  if (agent < 0 || agent >= static_cast<int>(agents.size())) return {};
  const AgentModel& model = agents[agent];
  if (model.robot) return model.robot->hand_names();
  const std::vector<std::string>& human = human_hand_names();
  const std::size_t count = std::min<std::size_t>(std::max(model.hands, 0), human.size());
  return std::vector<std::string>(human.begin(), human.begin() + count);
}

std::string SceneModel::hand_name(int agent, int hand) const {
  if (agent < 0 || agent >= static_cast<int>(agents.size()) || hand < 0) return "";
  const AgentModel& model = agents[agent];
  const int count = model.robot ? static_cast<int>(model.robot->hands().size())
                                : static_cast<int>(human_hand_names().size());
  if (hand >= count) return std::to_string(hand);
  return model.robot ? model.robot->hands()[hand].name : human_hand_names()[hand];
}

NameTable name_table(const SceneModel& scene) {
  NameTable table;
  for (const AgentModel& agent : scene.agents) {
    table.agents.push_back({agent.name, agent.kind == AgentModel::Kind::kRobot
                                            ? AgentKind::kRobot
                                            : AgentKind::kHuman});
  }
  std::set<std::string> kinds;
  for (const ObjectModel& object : scene.objects) {
    table.objects.push_back(object.id);
    // An object without a kind names no kind: "" is never a word a goal could use.
    if (!object.kind.empty() && kinds.insert(object.kind).second) {
      table.object_kinds.push_back(object.kind);
    }
  }
  for (const Region& region : scene.regions) table.regions.push_back(region.name);
  return table;
}

}  // namespace selfsim
