// Further control nodes and decorators of BehaviorTree.CPP 4: SequenceWithMemory,
// ReactiveFallback, IfThenElse, WhileDoElse, Repeat and KeepRunningUntilFailure.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/bt/tree.hpp"

namespace selfsim::bt {

/// A Sequence that remembers where it failed: the next tick starts again at the failed child,
/// not at the first (children that succeeded are not run again).
class SequenceWithMemory : public Node {
 public:
  explicit SequenceWithMemory(std::vector<std::unique_ptr<Node>> children)
      : Node(std::move(children)) {}
  NodeKind kind() const override { return NodeKind::kSequenceWithMemory; }
  std::unique_ptr<Node> clone() const override {
    return std::make_unique<SequenceWithMemory>(*this);
  }

 protected:
  Status on_tick(TickContext& context) override;
  void on_reset() override { current_ = 0; }

 private:
  std::size_t current_ = 0;
};

/// A Fallback that re-ticks its children from the first on every tick: an earlier child that
/// now succeeds halts the running one behind it.
class ReactiveFallback : public Node {
 public:
  explicit ReactiveFallback(std::vector<std::unique_ptr<Node>> children)
      : Node(std::move(children)) {}
  NodeKind kind() const override { return NodeKind::kReactiveFallback; }
  std::unique_ptr<Node> clone() const override { return std::make_unique<ReactiveFallback>(*this); }

 protected:
  Status on_tick(TickContext& context) override;
};

/// Two or three children: if the first succeeds, runs the second; if it fails, the third (or
/// fails without one). The first is not ticked again while a branch runs. With `reactive`
/// (WhileDoElse), the first is ticked on every tick and a change halts the other branch.
class IfThenElse : public Node {
 public:
  IfThenElse(std::vector<std::unique_ptr<Node>> children, bool reactive);
  NodeKind kind() const override {
    return reactive_ ? NodeKind::kWhileDoElse : NodeKind::kIfThenElse;
  }
  std::unique_ptr<Node> clone() const override { return std::make_unique<IfThenElse>(*this); }

 protected:
  Status on_tick(TickContext& context) override;
  void on_reset() override { branch_ = 0; }

 private:
  bool reactive_;
  std::size_t branch_ = 0;  // 0: not chosen yet
};

/// Runs its child `cycles` times in a row (-1: for ever) while it succeeds; fails at its first
/// failure. A child that succeeds at once is run again within the same tick (the tick's work
/// bound applies).
class Repeat : public Node {
 public:
  Repeat(std::unique_ptr<Node> child, int cycles);
  NodeKind kind() const override { return NodeKind::kRepeat; }
  std::unique_ptr<Node> clone() const override { return std::make_unique<Repeat>(*this); }
  int cycles() const { return cycles_; }
  /// The blackboard key the count is read from when a run starts (`num_cycles="{n}"`), or "".
  const std::string& count_key() const { return count_key_; }
  void set_count_key(std::string key) { count_key_ = std::move(key); }

 protected:
  Status on_tick(TickContext& context) override;
  void on_reset() override { done_ = 0; }

 private:
  std::string count_key_;
  int cycles_;
  int done_ = 0;
};

/// Runs its child again after each success (answering running) until it fails, then fails.
class KeepRunningUntilFailure : public Node {
 public:
  explicit KeepRunningUntilFailure(std::unique_ptr<Node> child) : Node(nodes(std::move(child))) {}
  NodeKind kind() const override { return NodeKind::kKeepRunningUntilFailure; }
  std::unique_ptr<Node> clone() const override {
    return std::make_unique<KeepRunningUntilFailure>(*this);
  }

 protected:
  Status on_tick(TickContext& context) override;
};

/// The most cycles a Repeat read from a file may make (-1, for ever, is allowed too: each cycle
/// of a child that takes frames is a frame, and one that does not is cut by the work bound).
inline constexpr int kMaxRepeatCycles = 1000;

}  // namespace selfsim::bt
