// Perception: field of view, range and sight lines to fixed sample points on each target.
#include "engine/sight/perception.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "engine/model/bodies.hpp"

namespace selfsim {

namespace {

// Surface samples sit this fraction of the way out from the centre, just inside the surface,
// so that an object resting on a table is not decided by a line ending exactly on the table.
constexpr double kSurfaceInset = 0.95;

// Directions from a shape's centre to its surface samples: the six local axes, then the eight
// diagonals of a cube.
const Vec3& sample_direction(int k) {
  static const double d = 1 / std::sqrt(3.0);
  static const Vec3 directions[14] = {
      Vec3(1, 0, 0),  Vec3(-1, 0, 0),  Vec3(0, 1, 0),   Vec3(0, -1, 0),  Vec3(0, 0, 1),
      Vec3(0, 0, -1), Vec3(d, d, d),   Vec3(-d, d, d),  Vec3(d, -d, d),  Vec3(-d, -d, d),
      Vec3(d, d, -d), Vec3(-d, d, -d), Vec3(d, -d, -d), Vec3(-d, -d, -d)};
  return directions[k];
}

// How far from the centre the surface is along the unit local direction `u`.
double surface_distance(const Shape& shape, const Vec3& u) {
  constexpr double kHuge = 1e300;
  const double across = std::sqrt(u.x() * u.x() + u.y() * u.y());
  const double half_length = shape.length / 2;
  switch (shape.kind) {
    case ShapeKind::kBox: {
      double distance = kHuge;
      for (int axis = 0; axis < 3; ++axis) {
        if (u[axis] != 0) distance = std::min(distance, shape.size[axis] / 2 / std::abs(u[axis]));
      }
      return distance;
    }
    case ShapeKind::kSphere:
      return shape.radius;
    case ShapeKind::kCylinder:
      return std::min(across > 0 ? shape.radius / across : kHuge,
                      u.z() != 0 ? half_length / std::abs(u.z()) : kHuge);
    case ShapeKind::kCapsule: {
      if (across > 0 && std::abs(u.z()) * shape.radius / across <= half_length) {
        return shape.radius / across;
      }
      // On a cap: |s u - (0, 0, +-h)| = r, the far root.
      const double along = half_length * std::abs(u.z());
      return along +
             std::sqrt(along * along - half_length * half_length + shape.radius * shape.radius);
    }
  }
  return 0;
}

// Where an observer looks from, and what it can see: built once per query.
struct Viewpoint {
  Vec3 eye;
  Pose eye_from_world;
  double half_horizontal = 0;  // radians
  double half_vertical = 0;
  double tan_half_horizontal = 0;
  double tan_half_vertical = 0;
  double range = 0;
  ShapeOwner head;  // the observer's own head, which never blocks its view

  bool in_view(const Vec3& point) const {
    const Vec3 q = eye_from_world * point;
    if (q.squaredNorm() > range * range) return false;
    // The tangent forms avoid atan2 on the common case of half-angles under 90 degrees.
    if (half_horizontal < M_PI / 2) {
      if (!(q.x() > 0 && std::abs(q.y()) <= tan_half_horizontal * q.x())) return false;
    } else if (half_horizontal < M_PI && std::abs(std::atan2(q.y(), q.x())) > half_horizontal) {
      return false;
    }
    if (half_vertical < M_PI / 2) {
      return q.z() * q.z() <=
             tan_half_vertical * tan_half_vertical * (q.x() * q.x() + q.y() * q.y());
    }
    return true;
  }
};

Viewpoint make_viewpoint(const SceneModel& scene, const WorldState& world, int observer) {
  const AgentModel& model = scene.agents[observer];
  Viewpoint view;
  const Pose eye = eye_pose(scene, world, observer);
  view.eye = eye.translation();
  view.eye_from_world = eye.inverse();
  view.half_horizontal = model.fov_horizontal_deg * M_PI / 360;
  view.half_vertical = model.fov_vertical_deg * M_PI / 360;
  view.tan_half_horizontal = std::tan(std::min(view.half_horizontal, M_PI / 2 - 1e-9));
  view.tan_half_vertical = std::tan(std::min(view.half_vertical, M_PI / 2 - 1e-9));
  view.range = model.range;
  const int head_part =
      model.kind == AgentModel::Kind::kRobot && model.robot ? model.robot->eyes().link : 1;
  view.head = ShapeOwner{ShapeOwner::Kind::kAgent, observer, head_part};
  return view;
}

bool observer_valid(const SceneModel& scene, const WorldState& world, int observer) {
  return observer >= 0 && observer < int(scene.agents.size()) &&
         observer < int(world.agents.size()) && world.agents[observer].present;
}

// Fraction of the sample points on every shape of `target` that the observer sees; the
// target's shapes and the observer's head do not block.
double visible_fraction(const Viewpoint& view, const SightIndex& index, const ShapeOwner& target,
                        int surface_points) {
  SightIgnore ignore;
  ignore.add(target, true);
  ignore.add(view.head, false);
  // One bundle per thread, reused: after the first calls perception allocates nothing.
  thread_local SightBundle bundle;
  int total = 0;
  int visible = 0;
  for (const PlacedShape& shape : index.shapes()) {
    if (shape.owner.kind != target.kind || shape.owner.index != target.index) continue;
    total += 1 + surface_points;
    const Vec3& centre = shape.pose.translation();
    const double radius = bounding_radius(shape.shape);
    // Wholly out of range: none of its points can be seen.
    if ((centre - view.eye).norm() - radius > view.range) continue;
    index.gather(view.eye, centre, radius, ignore, bundle);
    for (int k = -1; k < surface_points; ++k) {
      Vec3 point = centre;
      if (k >= 0) {
        const Vec3& u = sample_direction(k);
        point = shape.pose * (u * (kSurfaceInset * surface_distance(shape.shape, u)));
      }
      if (view.in_view(point) && index.line_clear(bundle, point)) ++visible;
    }
  }
  return total > 0 ? double(visible) / total : 0.0;
}

ShapeOwner object_owner(int object) { return ShapeOwner{ShapeOwner::Kind::kObject, object, 0}; }
ShapeOwner agent_owner(int agent) { return ShapeOwner{ShapeOwner::Kind::kAgent, agent, 0}; }

}  // namespace

bool Percepts::sees_object(int object) const {
  return std::any_of(objects.begin(), objects.end(),
                     [object](const SeenObject& seen) { return seen.object == object; });
}

bool Percepts::sees_agent(int agent) const {
  return std::any_of(agents.begin(), agents.end(),
                     [agent](const SeenAgent& seen) { return seen.agent == agent; });
}

bool Percepts::sees_holding(int agent, int object) const {
  return std::any_of(holdings.begin(), holdings.end(), [agent, object](const SeenHolding& seen) {
    return seen.agent == agent && seen.object == object;
  });
}

void append_sample_points(const PlacedShape& shape, int surface_points, std::vector<Vec3>& out) {
  assert(surface_points == kObjectSurfacePoints || surface_points == kBodySurfacePoints);
  out.push_back(shape.pose.translation());
  for (int k = 0; k < surface_points; ++k) {
    const Vec3& u = sample_direction(k);
    out.push_back(shape.pose * (u * (kSurfaceInset * surface_distance(shape.shape, u))));
  }
}

double object_visible_fraction(const SceneModel& scene, const WorldState& world,
                               const SightIndex& index, int observer, int object) {
  if (!observer_valid(scene, world, observer) || !world.objects[object].present) return 0;
  return visible_fraction(make_viewpoint(scene, world, observer), index, object_owner(object),
                          kObjectSurfacePoints);
}

double agent_visible_fraction(const SceneModel& scene, const WorldState& world,
                              const SightIndex& index, int observer, int agent) {
  if (!observer_valid(scene, world, observer) || agent == observer ||
      !world.agents[agent].present) {
    return 0;
  }
  return visible_fraction(make_viewpoint(scene, world, observer), index, agent_owner(agent),
                          kBodySurfacePoints);
}

Percepts perceive(const SceneModel& scene, const WorldState& world, const SightIndex& index,
                  int observer) {
  Percepts percepts;
  percepts.observer = observer;
  if (!observer_valid(scene, world, observer)) return percepts;
  const Viewpoint view = make_viewpoint(scene, world, observer);
  const double threshold = scene.visibility_threshold;
  for (int object = 0; object < int(world.objects.size()); ++object) {
    const ObjectState& state = world.objects[object];
    if (!state.present) continue;
    const double fraction =
        visible_fraction(view, index, object_owner(object), kObjectSurfacePoints);
    if (fraction < threshold) continue;
    percepts.objects.push_back(SeenObject{object, fraction, state.pose});
    if (state.holder >= 0) {
      percepts.holdings.push_back(SeenHolding{state.holder, state.hand, object});
    }
  }
  for (int agent = 0; agent < int(world.agents.size()); ++agent) {
    if (agent == observer || !world.agents[agent].present) continue;
    const double fraction = visible_fraction(view, index, agent_owner(agent), kBodySurfacePoints);
    if (fraction < threshold) continue;
    SeenAgent seen;
    seen.agent = agent;
    seen.visible_fraction = fraction;
    seen.state = world.agents[agent];
    seen.state.gaze_yaw = gaze_yaw(scene, world, agent);
    // What an agent holds is part of what is seen of it only where the object itself is seen.
    for (int& held : seen.state.held) {
      if (held >= 0 && !percepts.sees_holding(agent, held)) held = -1;
    }
    percepts.agents.push_back(std::move(seen));
  }
  return percepts;
}

bool point_in_view(const SceneModel& scene, const WorldState& world, const SightIndex& index,
                   int observer, const Vec3& point) {
  if (!observer_valid(scene, world, observer)) return false;
  const Viewpoint view = make_viewpoint(scene, world, observer);
  if (!view.in_view(point)) return false;
  SightIgnore ignore;
  ignore.add(view.head, false);
  return index.line_clear(view.eye, point, ignore);
}

}  // namespace selfsim
