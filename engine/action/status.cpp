// The spelling of each status.
#include "engine/action/status.hpp"

namespace selfsim {

const char* status_name(Status status) {
  switch (status) {
    case Status::kIdle:
      return "idle";
    case Status::kRunning:
      return "running";
    case Status::kSuccess:
      return "success";
    case Status::kFailure:
      return "failure";
    case Status::kHalted:
      return "halted";
  }
  return "?";
}

}  // namespace selfsim
