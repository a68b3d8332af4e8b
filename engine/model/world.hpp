// The world's state: plain copyable values (poses, joints, who holds what, the frame counter).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/model/geometry.hpp"

namespace selfsim {

/// A movable object's state. Held objects follow their holder's hand (an expectation).
struct ObjectState {
  Pose pose = Pose::Identity();  ///< world from object
  int holder = -1;               ///< agent index holding it, or -1
  int hand = -1;                 ///< holder's hand index, or -1
  bool present = true;           ///< false: not in this world (e.g. unknown to a mind)
};

/// An agent's state: base on the floor, joints (robots), gaze (humans), what each hand holds.
struct AgentState {
  Pose2 base;
  Eigen::VectorXd joints;  ///< robot joint vector in RobotModel order; empty for humans
  double gaze_yaw = 0;     ///< humans: world heading of the head; robots: unused (eyes on a link)
  std::vector<int> held;   ///< per hand: object index or -1
  bool present = true;     ///< false: not in this world (e.g. unknown to a mind)
};

/// Everything that changes: one value, copied whole for snapshots and imagined worlds.
struct WorldState {
  std::int64_t frame = 0;
  std::vector<ObjectState> objects;  ///< indexed like SceneModel::objects
  std::vector<AgentState> agents;    ///< indexed like SceneModel::agents
  /// Per door of SceneModel::doors: 1 while its door body is closed. Empty: every door as the
  /// scene starts it (door_closed() in bodies.hpp reads either).
  std::vector<std::uint8_t> doors_closed;
};

}  // namespace selfsim
