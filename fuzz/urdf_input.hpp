// One input of the URDF fuzzer, shared by fuzz/fuzz_urdf.cpp and bench/bench_urdf_inputs.cpp
// so that the benchmark measures exactly what the fuzzer runs.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "dsl/diagnostics.hpp"
#include "engine/model/robot_model.hpp"
#include "engine/model/robot_sidecar.hpp"
#include "engine/model/robot_urdf.hpp"

namespace selfsim {

/// Reads `data` as a robot's URDF, as if read from the file `path` (its name in messages; the
/// text is not written there: `read_urdf_text` is what `read_urdf` runs once it has the file's
/// bytes): a robot model or an InputError. A robot that reads is posed at the zero joint vector
/// and at its joints' limits, and the shipped robot's sidecar is applied to it. True when it
/// read.
inline bool read_and_pose_urdf(const std::uint8_t* data, std::size_t size,
                               const std::string& path) {
  RobotModel model;
  try {
    read_urdf_text(model, std::string(reinterpret_cast<const char*>(data), size), path);
  } catch (const InputError&) {
    return false;  // bad input is expected; only crashes and hangs are findings
  }
  // Every moving joint at zero, then at its lower and upper limits.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.q_to_joint_.size()));
  std::vector<Pose> links;
  forward_kinematics(model, Pose2{}, q, links);
  for (const bool upper : {false, true}) {
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const RobotJoint& joint = model.joint_for_q(static_cast<int>(i));
      const double limit = upper ? joint.upper : joint.lower;
      q[i] = std::isfinite(limit) ? limit : 0;
    }
    forward_kinematics(model, Pose2{}, q, links);
  }
  try {
    // The URDF read is `path` (no SRDF stands beside it), with the shipped robot's sidecar.
    read_sidecar(model, SELFSIM_SOURCE_DIR "/robots/mobile_manipulator/robot.sidecar.json", path);
  } catch (const InputError&) {
    // a URDF unlike the shipped robot's does not fit its sidecar
  }
  return true;
}

}  // namespace selfsim
