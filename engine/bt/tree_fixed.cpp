// Nodes with a fixed answer: AlwaysSuccess, AlwaysFailure, ForceSuccess and ForceFailure.
#include "engine/bt/tree.hpp"

namespace selfsim::bt {

bool has_one_child(NodeKind kind) {
  return kind == NodeKind::kInverter || kind == NodeKind::kRetry ||
         kind == NodeKind::kForceSuccess || kind == NodeKind::kForceFailure ||
         kind == NodeKind::kRepeat || kind == NodeKind::kKeepRunningUntilFailure;
}

bool has_children_list(NodeKind kind) {
  switch (kind) {
    case NodeKind::kSequence:
    case NodeKind::kFallback:
    case NodeKind::kReactiveSequence:
    case NodeKind::kParallel:
    case NodeKind::kSequenceWithMemory:
    case NodeKind::kReactiveFallback:
    case NodeKind::kIfThenElse:
    case NodeKind::kWhileDoElse:
      return true;
    default:
      return false;
  }
}

Status Constant::on_tick(TickContext& context) {
  (void)context;
  if (success_) return Status::kSuccess;
  reason_ = "AlwaysFailure";
  return Status::kFailure;
}

Force::Force(std::unique_ptr<Node> child, bool success)
    : Node(nodes(std::move(child))), success_(success) {}

Status Force::on_tick(TickContext& context) {
  Node& child = *children_[0];
  const Status status = child.tick(context);
  if (status == Status::kRunning) return Status::kRunning;
  halt_children(context);
  if (success_) return Status::kSuccess;
  reason_ =
      status == Status::kFailure ? child.failure_reason() : "ForceFailure: its child succeeded";
  return Status::kFailure;
}

}  // namespace selfsim::bt
