// Reading a robot's sidecar JSON (hands, eyes, home joint values, postures, allowed collisions)
// together with its SRDF, which says the postures, arms and allowed pairs MoveIt users have.
#pragma once

#include <string>

#include "engine/model/robot_model.hpp"

namespace selfsim {

/// Fills `model`'s hands, eyes, home, postures and allowed collisions from the sidecar at `path`
/// and the robot's SRDF (options.srdf, else the sidecar's "srdf", else the .srdf beside the URDF
/// at `urdf_path` if there is one); the URDF must be read first. Throws InputError with the JSON
/// pointer or the SRDF's line on any problem, and where the two disagree (docs/scene.md).
void read_sidecar(RobotModel& model, const std::string& path, const std::string& urdf_path,
                  const RobotLoadOptions& options = {});

}  // namespace selfsim
