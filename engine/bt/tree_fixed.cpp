// Nodes with a fixed answer or count: AlwaysSuccess, AlwaysFailure, ForceSuccess, ForceFailure and
// Retry (RetryUntilSuccessful).
#include <string>

#include "engine/bt/tree.hpp"
#include "engine/bt/tree_blackboard.hpp"

namespace selfsim::bt {

bool has_one_child(NodeKind kind) {
  return kind == NodeKind::kInverter || kind == NodeKind::kRetry ||
         kind == NodeKind::kForceSuccess || kind == NodeKind::kForceFailure ||
         kind == NodeKind::kRepeat || kind == NodeKind::kKeepRunningUntilFailure ||
         kind == NodeKind::kPrecondition || kind == NodeKind::kDelay ||
         kind == NodeKind::kTimeout || kind == NodeKind::kSubTree;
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

Retry::Retry(std::unique_ptr<Node> child, int attempts)
    : Node(nodes(std::move(child))), attempts_(attempts) {
  if (attempts < 1) {
    throw std::invalid_argument("Retry: attempts must be at least 1, got " +
                                std::to_string(attempts));
  }
}

Status Retry::on_tick(TickContext& context) {
  Node& child = *children_[0];
  if (!count_key_.empty() && failures_ == 0 && child.status() != Status::kRunning) {
    attempts_ =
        blackboard_integer(*this, context, "num_attempts", count_key_, 1, kMaxRetryAttempts);
  }
  while (true) {
    const Status status = child.tick(context);
    if (status == Status::kRunning) return Status::kRunning;
    if (status == Status::kSuccess) {
      halt_children(context);
      failures_ = 0;
      return Status::kSuccess;
    }
    ++failures_;
    if (failures_ >= attempts_) {
      reason_ = child.failure_reason() + " (after " + std::to_string(attempts_) + " attempts)";
      halt_children(context);
      failures_ = 0;
      return Status::kFailure;
    }
    child.halt(context);
  }
}

}  // namespace selfsim::bt
