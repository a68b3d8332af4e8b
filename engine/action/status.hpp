// One status vocabulary for behaviour-tree nodes, actions and the action log.
#pragma once

namespace selfsim {

/// Where a node, an action or a logged action stands. Nodes are idle until ticked and never
/// halted (halting resets them to idle); actions answer running, success or failure; the action
/// log adds halted for an action stopped while it ran.
enum class Status { kIdle, kRunning, kSuccess, kFailure, kHalted };

/// "idle", "running", "success", "failure", "halted".
const char* status_name(Status status);

/// True for success and failure: nothing more will happen.
inline bool finished(Status status) {
  return status == Status::kSuccess || status == Status::kFailure;
}

}  // namespace selfsim
