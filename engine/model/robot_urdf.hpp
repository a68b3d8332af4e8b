// Reading a robot's links, joints and collision shapes from its URDF (through urdfdom).
#pragma once

#include <string>

#include "engine/model/robot_model.hpp"

namespace selfsim {

/// Fills `model`'s links, joints (parents first), shapes and adjacent-link collision pairs from
/// the URDF at `path`, its collision meshes found through `packages`; throws InputError with the
/// line on any problem.
void read_urdf(RobotModel& model, const std::string& path, const PackagePath& packages = {});

}  // namespace selfsim
