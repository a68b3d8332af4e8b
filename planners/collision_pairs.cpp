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
  // The links joined to `link`, directly or through links without shapes, and `link` itself.
  const auto joined = [&](int link) {
    std::vector<int> reached = {link};
    for (std::size_t next = 0; next < reached.size(); ++next) {
      if (next > 0 && !robot.links()[reached[next]].shapes.empty()) continue;
      for (int other : adjacent[reached[next]]) {
        if (std::find(reached.begin(), reached.end(), other) == reached.end())
          reached.push_back(other);
      }
    }
    return reached;
  };
  // What a held object may touch: the links that carry it (its hand link and, for a hand on a
  // frame without shapes such as `tool0`, the links with shapes it is fixed to through such
  // frames) and the links joined to those, as a hand link's own neighbours are (found once per
  // hand link).
  std::vector<std::vector<int>> touchable(robot.links().size());
  const auto touchable_from = [&](int hand_link) -> const std::vector<int>& {
    std::vector<int>& may_touch = touchable[hand_link];
    if (!may_touch.empty()) return may_touch;
    const bool bare = robot.links()[hand_link].shapes.empty();
    for (int carrier : joined(hand_link)) {
      if (carrier != hand_link && (!bare || robot.links()[carrier].shapes.empty())) continue;
      for (int link : joined(carrier)) {
        if (std::find(may_touch.begin(), may_touch.end(), link) == may_touch.end())
          may_touch.push_back(link);
      }
    }
    return may_touch;
  };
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
        const int hand_link = a_held ? a.held_by_link : b.held_by_link;
        const int other_link = a_held ? b.link : a.link;
        const std::vector<int>& may_touch = touchable_from(hand_link);
        if (std::find(may_touch.begin(), may_touch.end(), other_link) != may_touch.end()) continue;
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

bool owner_listed(const std::vector<ShapeOwner>& owners, const ShapeOwner& owner) {
  for (const ShapeOwner& o : owners)
    if (o.kind == owner.kind && o.index == owner.index) return true;
  return false;
}

}  // namespace selfsim
