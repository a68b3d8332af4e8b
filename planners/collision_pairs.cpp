// The self-collision pairs of a robot's shapes (allowed and adjacent links left out), and the
// names of the parts of a contact.
#include "planners/collision_pairs.hpp"

#include <algorithm>
#include <set>

#include "dsl/names.hpp"

namespace selfsim {

std::vector<std::pair<int, int>> self_collision_pairs(const RobotModel& robot,
                                                      const std::vector<SelfShape>& shapes) {
  std::set<std::pair<int, int>> allowed;
  auto allow = [&](int a, int b) { allowed.insert({std::min(a, b), std::max(a, b)}); };
  for (const auto& [a, b] : robot.allowed_collisions()) allow(a, b);
  for (const RobotJoint& j : robot.joints()) allow(j.parent_link, j.child_link);
  std::vector<std::vector<int>> adjacent(robot.links().size());
  for (const RobotJoint& j : robot.joints()) {
    adjacent[j.parent_link].push_back(j.child_link);
    adjacent[j.child_link].push_back(j.parent_link);
  }
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    for (std::size_t k = i + 1; k < shapes.size(); ++k) {
      const SelfShape& a = shapes[i];
      const SelfShape& b = shapes[k];
      const bool a_held = a.held_by_link >= 0;
      const bool b_held = b.held_by_link >= 0;
      if (!a_held && !b_held) {
        if (a.link == b.link || allowed.count({std::min(a.link, b.link), std::max(a.link, b.link)}))
          continue;
      } else if (a_held != b_held) {
        // A held object may touch its own hand link and the links next to it.
        const int hand_link = a_held ? a.held_by_link : b.held_by_link;
        const int other_link = a_held ? b.link : a.link;
        const auto& next = adjacent[hand_link];
        if (other_link == hand_link ||
            std::find(next.begin(), next.end(), other_link) != next.end())
          continue;
      }
      pairs.emplace_back(static_cast<int>(i), static_cast<int>(k));
    }
  }
  return pairs;
}

std::string describe_owner(const SceneModel& scene, int agent, const ShapeOwner& owner) {
  switch (owner.kind) {
    case ShapeOwner::Kind::kStatic:
      return "static body " + quoted(scene.bodies[owner.index].name);
    case ShapeOwner::Kind::kObject:
      return "object " + quoted(scene.objects[owner.index].id);
    case ShapeOwner::Kind::kAgent: {
      const AgentModel& model = scene.agents[owner.index];
      if (owner.index == agent && model.robot)
        return "link " + quoted(model.robot->links()[owner.part].name);
      if (model.robot)
        return "agent " + quoted(model.name) + " link " +
               quoted(model.robot->links()[owner.part].name);
      return "agent " + quoted(model.name) + (owner.part == 1 ? " head" : " torso");
    }
  }
  return "?";
}

}  // namespace selfsim
