// Reading a robot's links, joints and collision shapes from its URDF (through urdfdom).
#pragma once

#include <string>

#include "engine/model/robot_model.hpp"

namespace selfsim {

/// Fills `model`'s links, joints (parents first), shapes and adjacent-link collision pairs from
/// the URDF at `path`, its collision meshes found through `packages`; throws InputError with the
/// line on any problem.
void read_urdf(RobotModel& model, const std::string& path, const PackagePath& packages = {});

/// The same from the URDF's `text`, as if read from `path` (which names it in messages and
/// against which relative mesh files are found); `read_urdf` reads the file and calls this.
void read_urdf_text(RobotModel& model, const std::string& text, const std::string& path,
                    const PackagePath& packages = {});

}  // namespace selfsim
