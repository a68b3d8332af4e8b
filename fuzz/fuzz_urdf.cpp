// libFuzzer target: any bytes given to the URDF reader (through urdfdom) as a robot's URDF give
// a robot model or an InputError (with its place), never a crash or a hang. A URDF that reads
// is then posed: forward kinematics at the zero joint vector and at the joints' limits, and
// the sidecar of the shipped robot is applied to it (its names checked against the links and
// joints read), as a scene's robot would be loaded. The input's work is fuzz/urdf_input.hpp,
// which bench_urdf_inputs runs over the seed corpus.
#include <cstdint>

#include "fuzz/urdf_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  selfsim::read_and_pose_urdf(data, size, "fuzz.urdf");
  return 0;
}
