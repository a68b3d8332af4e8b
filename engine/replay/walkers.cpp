// Walkers who meet in the observer mode: a planned walk avoids people where they stood when it
// was planned, and gives way to those who have moved since (docs/events.md, "Walkers who meet").
#include <algorithm>
#include <cmath>

#include "engine/model/bodies.hpp"
#include "engine/replay/replay.hpp"

namespace selfsim {
namespace {

// Kept between two people's bodies when one walks toward the other: more than the walk
// planner's clearance (5 cm), so that a walker who stopped short can plan again from there.
constexpr double kKeptApart = 0.1;

// The radius of an agent's body on the floor round its base: a human's torso, a robot's extent.
double floor_radius(const SceneModel& scene, const WorldState& world, int agent) {
  const AgentModel& model = scene.agents[agent];
  if (model.kind == AgentModel::Kind::kHuman) return model.body.torso_radius;
  std::vector<PlacedShape> shapes;
  append_agent_shapes(scene, world, agent, shapes);
  const Eigen::Vector2d base(world.agents[agent].base.x, world.agents[agent].base.y);
  double radius = 0.1;
  for (const PlacedShape& shape : shapes) {
    const Aabb box = bounding_box(shape);
    for (const double x : {box.min.x(), box.max.x()})
      for (const double y : {box.min.y(), box.max.y()})
        radius = std::max(radius, (Eigen::Vector2d(x, y) - base).norm());
  }
  return radius;
}

}  // namespace

bool Observer::step_blocked(const Task& task, const Eigen::Vector2d& to, int& blocker) const {
  const SceneModel& scene = *scene_;
  const AgentState& me = world_.agents[task.agent];
  const Eigen::Vector2d here(me.base.x, me.base.y);
  double mine = -1;  // computed only when someone is near
  for (int other = 0; other < static_cast<int>(world_.agents.size()); ++other) {
    const AgentState& them = world_.agents[other];
    if (other == task.agent || !them.present) continue;
    const Eigen::Vector2d at(them.base.x, them.base.y);
    // Where it stood when the walk was planned, the plan itself keeps clear of it.
    if (other < static_cast<int>(task.planned_around.size()) &&
        (task.planned_around[other] - at).norm() < 1e-9)
      continue;
    const double after = (to - at).norm();
    if (after >= (here - at).norm()) continue;  // stepping away (or past) is always allowed
    if (mine < 0) mine = floor_radius(scene, world_, task.agent);
    if (after < mine + floor_radius(scene, world_, other) + kKeptApart) {
      blocker = other;
      return true;
    }
  }
  return false;
}

bool Observer::walking_before(const Task& task, int agent) const {
  for (const Task& other : tasks_) {
    if (&other == &task) return false;
    if (other.agent == agent && other.next < other.steps.size() &&
        other.steps[other.next].kind == Step::Kind::kWalk)
      return true;
  }
  return false;
}

}  // namespace selfsim
