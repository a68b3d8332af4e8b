// libFuzzer target: any bytes given to the URDF reader (through urdfdom) as a robot's URDF give
// a robot model or an InputError (with its place), never a crash or a hang. A URDF that reads
// is then posed: forward kinematics at the zero joint vector and at the joints' limits, and
// the sidecar of the shipped robot is applied to it (its names checked against the links and
// joints read), as a scene's robot would be loaded.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "dsl/diagnostics.hpp"
#include "engine/model/robot_model.hpp"
#include "engine/model/robot_sidecar.hpp"
#include "engine/model/robot_urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "fuzz.urdf";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  selfsim::RobotModel model;
  try {
    selfsim::read_urdf(model, path);
  } catch (const selfsim::InputError&) {
    return 0;  // bad input is expected; only crashes and hangs are findings
  }
  // Every moving joint at zero, then at its lower and upper limits.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.q_to_joint_.size()));
  std::vector<selfsim::Pose> links;
  selfsim::forward_kinematics(model, selfsim::Pose2{}, q, links);
  for (const bool upper : {false, true}) {
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const selfsim::RobotJoint& joint = model.joint_for_q(static_cast<int>(i));
      const double limit = upper ? joint.upper : joint.lower;
      q[i] = std::isfinite(limit) ? limit : 0;
    }
    selfsim::forward_kinematics(model, selfsim::Pose2{}, q, links);
  }
  try {
    // The URDF read is `path` (no SRDF stands beside it), with the shipped robot's sidecar.
    selfsim::read_sidecar(model, SELFSIM_SOURCE_DIR "/robots/mobile_manipulator/robot.sidecar.json",
                          path);
  } catch (const selfsim::InputError&) {
    // a URDF unlike the shipped robot's does not fit its sidecar
  }
  return 0;
}
