// Perception: what an observer's eyes see of a world (by its prepared sight), and its own body.
#include "engine/sight/perception.hpp"

#include <algorithm>
#include <cassert>

#include "engine/model/bodies.hpp"

namespace selfsim {

namespace {

// `world` prepared on its own, by the index its caller built.
SightWorld prepare_alone(const SceneModel& scene, const WorldState& world,
                         const SightIndex& index) {
  Kinematics kinematics;
  compute_kinematics(scene, world, kinematics);
  return SightWorld(scene, world, std::move(kinematics), &index);
}

}  // namespace

bool Percepts::sees_object(int object) const { return this->object(object) != nullptr; }

bool Percepts::sees_agent(int agent) const { return this->agent(agent) != nullptr; }

bool Percepts::sees_holding(int agent, int object) const {
  return std::any_of(holdings.begin(), holdings.end(), [agent, object](const SeenHolding& seen) {
    return seen.agent == agent && seen.object == object;
  });
}

const SeenObject* Percepts::object(int object) const {
  for (const SeenObject& seen : objects) {
    if (seen.object == object) return &seen;
  }
  return nullptr;
}

const SeenAgent* Percepts::agent(int agent) const {
  for (const SeenAgent& seen : agents) {
    if (seen.agent == agent) return &seen;
  }
  return nullptr;
}

const SeenHolding* Percepts::holding_of(int object) const {
  for (const SeenHolding& seen : holdings) {
    if (seen.object == object) return &seen;
  }
  return nullptr;
}

const SeenHolding* Proprioception::holding_of(int object) const {
  for (const SeenHolding& held : holding) {
    if (held.object == object) return &held;
  }
  return nullptr;
}

const SeenObject* Proprioception::released_at(int object) const {
  for (const SeenObject& put : released) {
    if (put.object == object) return &put;
  }
  return nullptr;
}

void append_sample_points(const PlacedShape& shape, int surface_points, std::vector<Vec3>& out) {
  assert(surface_points == kObjectSurfacePoints || surface_points == kBodySurfacePoints);
  for (int k = -1; k < surface_points; ++k) out.push_back(sample_point(shape, k));
}

double object_visible_fraction(const SceneModel& scene, const WorldState& world,
                               const SightIndex& index, int observer, int object) {
  SightWorld prepared = prepare_alone(scene, world, index);
  return prepared.visible_fraction(observer, ShapeOwner{ShapeOwner::Kind::kObject, object, 0});
}

double agent_visible_fraction(const SceneModel& scene, const WorldState& world,
                              const SightIndex& index, int observer, int agent) {
  SightWorld prepared = prepare_alone(scene, world, index);
  return prepared.visible_fraction(observer, ShapeOwner{ShapeOwner::Kind::kAgent, agent, 0});
}

Percepts perceive(const SceneModel& scene, const WorldState& world, const SightIndex& index,
                  int observer) {
  SightWorld prepared = prepare_alone(scene, world, index);
  Percepts percepts;
  perceive(prepared, world, observer, {}, percepts);
  return percepts;
}

void perceive(SightWorld& prepared, const WorldState& world, int observer,
              const std::vector<int>& believed_held, Percepts& out) {
  const SceneModel& scene = prepared.scene();
  out.observer = observer;
  out.frame = world.frame;
  out.objects.clear();
  out.holdings.clear();
  Proprioception& self = out.self;
  self.holding.clear();
  self.released.clear();
  if (!prepared.places(observer)) {
    out.agents.clear();
    self.embodied = false;
    return;
  }
  const Sighting& sighting = prepared.sighting(observer);
  for (const Sighting::Seen& seen : sighting.objects) {
    const ObjectState& state = world.objects[seen.index];
    out.objects.push_back(SeenObject{seen.index, seen.visible_fraction, state.pose});
    if (state.holder >= 0) {
      out.holdings.push_back(SeenHolding{state.holder, state.hand, seen.index});
    }
  }
  // Assigned in place: a frame's percepts reuse the storage of the last frame's.
  out.agents.resize(sighting.agents.size());
  for (std::size_t i = 0; i < sighting.agents.size(); ++i) {
    const int agent = sighting.agents[i].index;
    SeenAgent& seen = out.agents[i];
    seen.agent = agent;
    seen.visible_fraction = sighting.agents[i].visible_fraction;
    seen.state = world.agents[agent];
    seen.recorded_gaze_yaw = seen.state.gaze_yaw;
    // Where it looks: a human's gaze is in the prepared kinematics (the same in every world
    // that looks the same); a robot looks through its eye link, and its state is as recorded.
    seen.state.gaze_yaw = scene.agents[agent].kind == AgentModel::Kind::kHuman
                              ? prepared.kinematics().agents[agent].gaze_yaw
                              : gaze_yaw(scene, world, agent);
    // What an agent holds is part of what is seen of it only where the object itself is seen.
    for (int& held : seen.state.held) {
      if (held >= 0 && !out.sees_holding(agent, held)) held = -1;
    }
  }
  self.embodied = true;
  self.body = world.agents[observer];
  for (int object = 0; object < int(world.objects.size()); ++object) {
    const ObjectState& state = world.objects[object];
    if (state.holder == observer) self.holding.push_back(SeenHolding{observer, state.hand, object});
  }
  for (int object : believed_held) {
    const ObjectState& state = world.objects[object];
    if (state.present && state.holder < 0)
      self.released.push_back(SeenObject{object, 0, state.pose});
  }
}

bool point_in_view(const SceneModel& scene, const WorldState& world, const SightIndex& index,
                   int observer, const Vec3& point) {
  if (observer < 0 || observer >= int(scene.agents.size()) ||
      observer >= int(world.agents.size()) || !world.agents[observer].present) {
    return false;
  }
  const Viewpoint view = make_viewpoint(scene, observer, eye_pose(scene, world, observer));
  if (!view.in_view(point)) return false;
  SightIgnore ignore;
  ignore.add(view.head, false);
  return index.line_clear(view.eye, point, ignore);
}

}  // namespace selfsim
