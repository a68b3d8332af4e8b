// Reading a robot's SRDF (MoveIt's semantic description, through tinyxml2): groups, named group
// states, end effectors and the link pairs whose collisions are disabled.
#pragma once

#include <string>
#include <vector>

#include "engine/model/robot_model.hpp"

namespace selfsim {

/// What an SRDF says about a robot whose URDF is read, every name resolved against it.
struct SrdfDescription {
  /// A named group: its moving joints (joint-vector indices) in the order the SRDF gives them
  /// (chains from base to tip, subgroups where they are named).
  struct Group {
    std::string name;
    std::vector<int> q_indices;
    std::vector<int> chain_tips;  ///< links that end a chain of the group
    int line = 0;
  };
  /// A named state of a group: values of some of its moving joints.
  struct State {
    std::string name;
    int group = 0;
    std::vector<std::pair<int, double>> values;  ///< (q index, value), in the file's order
    int line = 0;
  };
  /// An end effector: the link it hangs from, and the group of the arm that moves it (-1 when
  /// the SRDF names none and no group's chain ends at that link).
  struct EndEffector {
    std::string name;
    int parent_link = 0;
    int arm_group = -1;
    int line = 0;
  };
  std::string path;  ///< "" when the robot has no SRDF
  std::vector<Group> groups;
  std::vector<State> states;
  std::vector<EndEffector> end_effectors;
  std::vector<std::pair<int, int>> disabled_collisions;  ///< link pairs (lower index first)
  int find_end_effector(const std::string& name) const;  ///< -1 if absent
  /// The first group one of whose chains ends at `link` (the arm that moves it); -1 if none.
  int chain_group_ending_at(int link) const;
};

/// Reads the SRDF at `path` for `model` (its URDF read); throws InputError with the line on any
/// problem: malformed XML, an element or attribute selfsim does not read, a name the URDF lacks.
SrdfDescription read_srdf(const RobotModel& model, const std::string& path);

}  // namespace selfsim
