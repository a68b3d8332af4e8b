// Perspective-correct perception: what an observer sees of a world, decided by geometry.
#pragma once

#include <vector>

#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"
#include "engine/sight/sight.hpp"

namespace selfsim {

/// An object the observer sees, with the fraction of its sample points in clear sight.
struct SeenObject {
  int object = -1;
  double visible_fraction = 0;
  Pose pose = Pose::Identity();
};

/// An agent the observer sees, as it is seen (base, joints, what it holds).
struct SeenAgent {
  int agent = -1;
  double visible_fraction = 0;
  AgentState state;
};

/// A relation seen: `agent carries object` (the object is seen in the agent's hand).
struct SeenHolding {
  int agent = -1;
  int hand = -1;
  int object = -1;
};

/// Everything one observer perceives of one world on one frame.
struct Percepts {
  int observer = -1;
  std::vector<SeenObject> objects;
  std::vector<SeenAgent> agents;
  std::vector<SeenHolding> holdings;
  bool sees_object(int object) const;
  bool sees_agent(int agent) const;
  bool sees_holding(int agent, int object) const;
};

/// What `observer` sees of `world` (whose shapes `index` holds): field of view, range and
/// sight lines to sample points on each object and agent; seen when the visible fraction
/// reaches the scene's threshold. The target itself and the observer's own head never block.
Percepts perceive(const SceneModel& scene, const WorldState& world, const SightIndex& index,
                  int observer);

/// The fraction of an object's sample points the observer sees (in view, in range, clear line);
/// 0 when the object or the observer is not present. `perceive` decides "seen" by it.
double object_visible_fraction(const SceneModel& scene, const WorldState& world,
                               const SightIndex& index, int observer, int object);

/// The same for another agent's body (a human's torso and head, every robot link).
double agent_visible_fraction(const SceneModel& scene, const WorldState& world,
                              const SightIndex& index, int observer, int agent);

/// Appends the fixed sample points of a placed shape, in world coordinates: its centre and
/// `surface_points` (6 or 14) points just inside its surface, in directions from the centre
/// along the local axes and (for 14) the diagonals of a cube.
void append_sample_points(const PlacedShape& shape, int surface_points, std::vector<Vec3>& out);

/// Surface points sampled on each object, and on each shape of an agent's body.
constexpr int kObjectSurfacePoints = 14;
constexpr int kBodySurfacePoints = 6;

/// Whether a point (a place an object is believed to be) is in the observer's view: within
/// the field of view and range, with a clear line of sight. Belief maintenance asks this.
bool point_in_view(const SceneModel& scene, const WorldState& world, const SightIndex& index,
                   int observer, const Vec3& point);

}  // namespace selfsim
