// Ticks of SequenceWithMemory, ReactiveFallback, IfThenElse/WhileDoElse, Repeat and
// KeepRunningUntilFailure, as BehaviorTree.CPP 4.10 runs them.
#include "engine/bt/tree_flow.hpp"

#include <stdexcept>
#include <string>

#include "engine/bt/tree_blackboard.hpp"

namespace selfsim::bt {

Status SequenceWithMemory::on_tick(TickContext& context) {
  while (current_ < children_.size()) {
    Node& child = *children_[current_];
    const Status status = child.tick(context);
    if (status == Status::kRunning) return Status::kRunning;
    if (status == Status::kFailure) {
      // The failed child and those behind it are reset; the index stays for the next tick.
      reason_ = child.failure_reason();
      halt_children(context, current_);
      return Status::kFailure;
    }
    ++current_;
  }
  halt_children(context);
  current_ = 0;
  return Status::kSuccess;
}

Status ReactiveFallback::on_tick(TickContext& context) {
  std::string last_reason;
  for (std::size_t i = 0; i < children_.size(); ++i) {
    Node& child = *children_[i];
    const Status status = child.tick(context);
    if (status == Status::kRunning) {
      halt_children(context, i + 1);
      return Status::kRunning;
    }
    if (status == Status::kSuccess && !child.skipped()) {
      halt_children(context);
      return Status::kSuccess;
    }
    if (!child.skipped()) last_reason = child.failure_reason();
  }
  reason_ = children_.empty() ? "a ReactiveFallback without children fails" : last_reason;
  halt_children(context);
  return Status::kFailure;
}

IfThenElse::IfThenElse(std::vector<std::unique_ptr<Node>> children, bool reactive)
    : Node(std::move(children)), reactive_(reactive) {
  if (children_.size() != 2 && children_.size() != 3) {
    throw std::invalid_argument(std::string(reactive ? "WhileDoElse" : "IfThenElse") +
                                ": needs 2 or 3 children, has " + std::to_string(children_.size()));
  }
}

Status IfThenElse::on_tick(TickContext& context) {
  if (branch_ == 0 || reactive_) {
    Node& condition = *children_[0];
    const Status status = condition.tick(context);
    if (status == Status::kRunning) return Status::kRunning;
    const std::size_t chosen = status == Status::kSuccess ? 1 : 2;
    if (chosen == 2 && children_.size() == 2) {
      reason_ = condition.failure_reason();
      halt_children(context);
      branch_ = 0;
      return Status::kFailure;
    }
    // A WhileDoElse whose condition changed halts the branch no longer taken.
    if (branch_ != 0 && branch_ != chosen) children_[branch_]->halt(context);
    branch_ = chosen;
  }
  Node& branch = *children_[branch_];
  const Status status = branch.tick(context);
  if (status == Status::kRunning) return Status::kRunning;
  if (status == Status::kFailure) reason_ = branch.failure_reason();
  halt_children(context);
  branch_ = 0;
  return status;
}

Repeat::Repeat(std::unique_ptr<Node> child, int cycles)
    : Node(nodes(std::move(child))), cycles_(cycles) {
  if (cycles < -1) {
    throw std::invalid_argument("Repeat: cycles must be -1 (for ever) or more, got " +
                                std::to_string(cycles));
  }
}

Status Repeat::on_tick(TickContext& context) {
  Node& child = *children_[0];
  if (!count_key_.empty() && done_ == 0 && child.status() != Status::kRunning) {
    cycles_ = blackboard_integer(*this, context, "num_cycles", count_key_, -1, kMaxRepeatCycles);
  }
  while (cycles_ < 0 || done_ < cycles_) {
    const Status status = child.tick(context);
    if (status == Status::kRunning) return Status::kRunning;
    if (status == Status::kFailure) {
      reason_ = child.failure_reason() + " (in cycle " + std::to_string(done_ + 1) + ")";
      halt_children(context);
      done_ = 0;
      return Status::kFailure;
    }
    ++done_;
    child.halt(context);
  }
  done_ = 0;
  return Status::kSuccess;
}

Status KeepRunningUntilFailure::on_tick(TickContext& context) {
  Node& child = *children_[0];
  const Status status = child.tick(context);
  if (status == Status::kFailure) {
    reason_ = child.failure_reason();
    halt_children(context);
    return Status::kFailure;
  }
  if (status == Status::kSuccess) child.halt(context);
  return Status::kRunning;
}

}  // namespace selfsim::bt
