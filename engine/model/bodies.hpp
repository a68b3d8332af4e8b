// Where every agent's body, eyes and hands are in a world state, and all shapes of a world.
#pragma once

#include <cstring>
#include <deque>
#include <vector>

#include "engine/model/geometry.hpp"
#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"

namespace selfsim {

/// Bit-for-bit equality of state values: the exact test that answers shared between worlds are
/// keyed by (equal bits give equal answers; 0.0 and -0.0 differ, a NaN equals itself).
inline bool same_bits(const double* a, const double* b, std::size_t count) {
  return count == 0 || std::memcmp(a, b, count * sizeof(double)) == 0;
}
inline bool same_bits(const Pose2& a, const Pose2& b) {
  const double left[3] = {a.x, a.y, a.yaw};
  const double right[3] = {b.x, b.y, b.yaw};
  return same_bits(left, right, 3);
}
inline bool same_bits(const Pose& a, const Pose& b) {
  return same_bits(a.matrix().data(), b.matrix().data(), 16);
}
inline bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && same_bits(a.data(), b.data(), std::size_t(a.size()));
}
/// The same placed shape, bit for bit (owner, kind, mesh, sizes, pose): whatever is computed of
/// one is then the same for the other.
inline bool same_bits(const PlacedShape& a, const PlacedShape& b) {
  return a.owner == b.owner && a.shape.kind == b.shape.kind && a.shape.mesh == b.shape.mesh &&
         same_bits(a.shape.size.data(), b.shape.size.data(), 3) &&
         same_bits(&a.shape.radius, &b.shape.radius, 1) &&
         same_bits(&a.shape.length, &b.shape.length, 1) && same_bits(a.pose, b.pose);
}

/// Where one agent's body is in one world state: the frames its eyes, hands and shapes are
/// placed by. Computed once per world and frame, then read by sight, perception, expectations
/// and shapes, instead of each running forward kinematics again (Pinocchio's `Data`).
struct BodyFrames {
  std::vector<Pose> links;      ///< robots: the world frame of every link; humans: none
  Pose eye = Pose::Identity();  ///< the eye frame (looks along +x, z up)
  double gaze_yaw = 0;          ///< humans: where it looks (gaze_yaw()); robots: 0
  std::vector<Pose> hands;      ///< the world grasp frame of every hand
};

/// The kinematics of one world state: the body frames of every agent it places.
struct Kinematics {
  std::vector<BodyFrames> agents;  ///< indexed like the world's agents; an absent agent's is empty
};

/// Computes `agent`'s body frames in `world` into `out`, reusing its storage. Robots: one
/// forward-kinematics pass; humans: from the base and the gaze.
void compute_body_frames(const SceneModel& scene, const WorldState& world, int agent,
                         BodyFrames& out);

/// Computes the body frames of every present agent of `world` into `out`, reusing its storage.
void compute_kinematics(const SceneModel& scene, const WorldState& world, Kinematics& out);

/// Body frames computed once per distinct body state during one update of many worlds (minds
/// that believe an agent where it is share its kinematics). A robot's frames follow from its
/// base and joints; a human's from its base and what sets its gaze (the tracked agent's base,
/// or the heading it records), all compared bit for bit. A service for one update, kept
/// outside every value.
class BodyFramesCache {
 public:
  /// With `remember` false every call computes afresh (to compare against the shared answers).
  explicit BodyFramesCache(bool remember = true) : remember_(remember) {}
  /// The frames of `agent` as `world` places it; valid while the cache lives.
  const BodyFrames& frames(const SceneModel& scene, const WorldState& world, int agent);

 private:
  struct Entry {
    int agent = -1;
    Pose2 base;
    Eigen::VectorXd joints;          ///< robots
    double gaze_key[3] = {0, 0, 0};  ///< humans: the tracked base, or the recorded heading
    BodyFrames frames;
  };
  bool remember_;
  std::deque<Entry> entries_;  ///< a deque: references to frames stay valid as it grows
};

/// A human's gaze heading in `world`: toward its tracked agent's base (kTrack), else
/// AgentState::gaze_yaw. Robots look through their eye link instead.
double gaze_yaw(const SceneModel& scene, const WorldState& world, int agent);

/// Writes every human's gaze_yaw from gaze_yaw() (tracking humans turn to their target).
void update_gazes(const SceneModel& scene, WorldState& world);

/// The eye frame of an agent (looks along +x, z up) in `world`. Computes the agent's frames:
/// when several are needed, compute them once (compute_body_frames) and read them.
Pose eye_pose(const SceneModel& scene, const WorldState& world, int agent);

/// The world grasp frame of an agent's hand (robots: FK; humans: in front of the torso).
Pose hand_pose(const SceneModel& scene, const WorldState& world, int agent, int hand);

/// Appends the placed shapes of one agent's body (every robot link; a human's torso and head).
void append_agent_shapes(const SceneModel& scene, const WorldState& world, int agent,
                         std::vector<PlacedShape>& out);

/// The same, placed by body frames already computed for `agent` in `world`.
void append_agent_shapes(const SceneModel& scene, const WorldState& world, int agent,
                         const BodyFrames& frames, std::vector<PlacedShape>& out);

/// The placed shape of one movable object (owner kObject) at its pose in `world`.
PlacedShape object_shape(const SceneModel& scene, const WorldState& world, int object);

/// Whether door `door` is closed in `world` (as the scene starts it when the world records no
/// doors).
bool door_closed(const SceneModel& scene, const WorldState& world, int door);

/// Whether static body `body` is in `world`: always, but for an open door's body.
bool body_present(const SceneModel& scene, const WorldState& world, int body);

/// Every shape in the world: static bodies (an open door's body left out), present objects, every
/// present agent's body.
std::vector<PlacedShape> world_shapes(const SceneModel& scene, const WorldState& world);

/// The same, in the same order, placed by `world`'s kinematics (into `out`, cleared first).
void world_shapes(const SceneModel& scene, const WorldState& world, const Kinematics& kinematics,
                  std::vector<PlacedShape>& out);

/// Expectation: every held object (ObjectState::holder and ::hand set) is moved to its
/// holder's grasp frame.
void apply_holding(const SceneModel& scene, WorldState& world);

/// The same, by `world`'s kinematics (objects moving does not change them).
void apply_holding(const SceneModel& scene, WorldState& world, const Kinematics& kinematics);

}  // namespace selfsim
