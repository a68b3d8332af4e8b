// Perspective-correct perception: what an observer sees of a world, decided by geometry.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"
#include "engine/sight/sight.hpp"
#include "engine/sight/sight_world.hpp"

namespace selfsim {

/// An object the observer sees, with the fraction of its sample points in clear sight.
struct SeenObject {
  int object = -1;
  double visible_fraction = 0;
  Pose pose = Pose::Identity();
};

/// An agent the observer sees, as it is seen (base, joints, where it looks, what it holds).
struct SeenAgent {
  int agent = -1;
  double visible_fraction = 0;
  AgentState state;  ///< gaze_yaw: where it looks (gaze_yaw()); held: only what is seen held
  /// The heading its state records (AgentState::gaze_yaw; for one tracking another agent, as
  /// last written): what a mind that sees it records of its gaze.
  double recorded_gaze_yaw = 0;
};

/// A relation seen: `agent carries object` (the object is seen in the agent's hand).
struct SeenHolding {
  int agent = -1;
  int hand = -1;
  int object = -1;
};

/// What an agent knows of its own body without looking (proprioception): where it is, what
/// its own hands hold, and where what it let go of came to rest (putting down is its own act).
struct Proprioception {
  bool embodied = false;             ///< the world places it (otherwise it perceives nothing)
  AgentState body;                   ///< its own state: base, joints, gaze, hands
  std::vector<SeenHolding> holding;  ///< what its own hands hold (agent: itself), seen or not
  /// Of the objects it believed in its own hands, those now in nobody's, and where they lie.
  std::vector<SeenObject> released;
  const SeenHolding* holding_of(int object) const;
  const SeenObject* released_at(int object) const;
};

/// Everything one observer perceives of one world on one frame: what its eyes see, and its
/// own body. A mind learns from nothing else.
struct Percepts {
  int observer = -1;
  std::int64_t frame = 0;  ///< the frame of the world perceived
  std::vector<SeenObject> objects;
  std::vector<SeenAgent> agents;
  std::vector<SeenHolding> holdings;
  Proprioception self;
  bool sees_object(int object) const;
  bool sees_agent(int agent) const;
  bool sees_holding(int agent, int object) const;
  const SeenObject* object(int object) const;  ///< null when not seen
  const SeenAgent* agent(int agent) const;     ///< null when not seen
  /// The holding seen of `object` (someone carries it, and it is seen), or null.
  const SeenHolding* holding_of(int object) const;
};

/// What `observer` sees of `world` (whose shapes `index` holds): field of view, range and
/// sight lines to sample points on each object and agent; seen when the visible fraction
/// reaches the scene's threshold. The target itself and the observer's own head never block.
/// With it, the observer's own body (`Percepts::self`; no object it believed held).
Percepts perceive(const SceneModel& scene, const WorldState& world, const SightIndex& index,
                  int observer);

/// The same, for `world` prepared as `prepared` (which may have been prepared from another
/// world that looks the same: what its eyes see is shared), written into `out` reusing its
/// storage. `believed_held`: the objects the observer believes in its own hands, of which it
/// feels where those it has let go of came to rest.
void perceive(SightWorld& prepared, const WorldState& world, int observer,
              const std::vector<int>& believed_held, Percepts& out);

/// One observer's eyes on one prepared world, for what is asked after perceiving it: is a
/// place in view? Belief maintenance asks it whether a believed place would be seen empty: the
/// only question a mind puts to the world it is imagined from besides its percepts.
class Eyes {
 public:
  Eyes(SightWorld& world, int observer) : world_(world), observer_(observer) {}
  /// point_in_view of this observer in this world.
  bool see_place(const Vec3& point) const { return world_.place_in_view(observer_, point); }

 private:
  SightWorld& world_;
  int observer_;
};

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

/// Whether a point (a place an object is believed to be) is in the observer's view: within
/// the field of view and range, with a clear line of sight. Belief maintenance asks this.
bool point_in_view(const SceneModel& scene, const WorldState& world, const SightIndex& index,
                   int observer, const Vec3& point);

}  // namespace selfsim
