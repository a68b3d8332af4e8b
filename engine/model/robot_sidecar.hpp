// Reading a robot's sidecar JSON: hands, eyes, home joint values, postures, allowed collisions.
#pragma once

#include <string>

#include "engine/model/robot_model.hpp"

namespace selfsim {

/// Fills `model`'s hands, eyes, home, postures and allowed collisions from the sidecar at `path`
/// (the URDF must be read first); throws InputError with the JSON pointer on any problem.
void read_sidecar(RobotModel& model, const std::string& path);

}  // namespace selfsim
