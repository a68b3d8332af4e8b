// The behaviour-tree runtime: control nodes, decorators, clause conditions and action nodes.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dsl/ast.hpp"
#include "dsl/diagnostics.hpp"
#include "engine/action/action.hpp"
#include "engine/action/registry.hpp"
#include "engine/bt/blackboard.hpp"
#include "engine/goals/compile.hpp"

namespace selfsim::bt {

/// A node's state: not yet ticked (or reset), still running, or finished (the one vocabulary
/// of engine/action/status.hpp).
using selfsim::Status;
using selfsim::status_name;

/// The kinds of node; their names are those of BehaviorTree.CPP v4 where one exists.
enum class NodeKind {
  kSequence,
  kFallback,
  kReactiveSequence,
  kParallel,
  kInverter,
  kRetry,
  kCondition,
  kAction,
  kAlwaysSuccess,
  kAlwaysFailure,
  kForceSuccess,
  kForceFailure,
  kSequenceWithMemory,
  kReactiveFallback,
  kIfThenElse,
  kWhileDoElse,
  kRepeat,
  kKeepRunningUntilFailure,
  kScript,
  kScriptCondition,
  kSetBlackboard,
  kPrecondition,
  kDelay,
  kTimeout,
  kSubTree
};

/// "Sequence", "Fallback", "ReactiveSequence", "Parallel", "Inverter", "Retry", "Condition",
/// "Action", "AlwaysSuccess", "AlwaysFailure", "ForceSuccess", "ForceFailure": the type names
/// of the JSON format.
const char* kind_name(NodeKind kind);

class Node;
struct NodeScripts;
class ConditionNode;
class ActionNode;
struct TickContext;

/// Answers a Condition node: does its clause hold now on the robot's own mind? (goal_eval
/// provides the real one; tests script their own.)
class ConditionEvaluator {
 public:
  virtual ~ConditionEvaluator() = default;
  /// True when the clause of `condition` holds now.
  virtual bool holds(const ConditionNode& condition, const TickContext& context) = 0;
};

/// Told when an action node starts, ends or is halted (the simulator records its timeline).
class ActionObserver {
 public:
  virtual ~ActionObserver() = default;
  /// The action was started at context.frame() (before it advanced).
  virtual void action_started(const ActionNode& node, const ActionContext& context) {
    (void)node;
    (void)context;
  }
  /// It finished (success or failure, with the reason) at context.frame().
  virtual void action_ended(const ActionNode& node, const ActionResult& result,
                            const ActionContext& context) {
    (void)node;
    (void)result;
    (void)context;
  }
  /// It was halted while running.
  virtual void action_halted(const ActionNode& node, const ActionContext& context) {
    (void)node;
    (void)context;
  }
};

/// The most work one tick of a tree may do, counted in nodes ticked and nodes halted: a Retry
/// over a child that fails at once retries within the tick, and nested Retries multiply, so
/// without a bound one tick could run for hours. A tick that needs more fails the tree
/// (Tree::over_work_limit), whatever the frame limit.
inline constexpr std::int64_t kMaxTickWork = 1000000;

/// What a tick needs: the action context (scene, actor, believed world, clock), the condition
/// evaluator (required when the tree has conditions) and an optional observer.
struct TickContext {
  ActionContext action;
  ConditionEvaluator* conditions = nullptr;
  ActionObserver* observer = nullptr;
  std::int64_t work = 0;                   ///< nodes ticked and halted in this tick so far
  std::int64_t work_limit = kMaxTickWork;  ///< Tree::tick fails the tree beyond it; 0: none
  /// The blackboard scope of the node being ticked (Tree::tick sets the tree's own; a SubTree
  /// its own while its child runs).
  BlackboardScope* blackboard = nullptr;
};

/// Thrown by a node's tick or halt when the tick's work passes TickContext::work_limit;
/// Tree::tick catches it and fails the tree.
struct TickWorkExceeded : std::runtime_error {
  explicit TickWorkExceeded(const Node* at)
      : std::runtime_error("a tick's work limit was reached"), node(at) {}
  const Node* node;  ///< the node about to be ticked or halted
};

/// A node of a tree. Nodes own their children; copying a node copies its whole subtree with
/// its running state, so a tree is a value.
class Node {
 public:
  virtual ~Node() = default;
  virtual NodeKind kind() const = 0;
  /// A deep copy, running state included.
  virtual std::unique_ptr<Node> clone() const = 0;

  /// Ticks once; returns running, success or failure and remembers it.
  Status tick(TickContext& context);
  /// Halts whatever runs below (actions are told) and resets this subtree to idle.
  void halt(TickContext& context);
  Status status() const { return status_; }
  /// True when the last tick skipped the node (`_skipIf`, `_while`): it answered success and
  /// stayed idle, and a Fallback goes on past it.
  bool skipped() const { return skipped_; }
  /// Why the last failure happened ("grab: both hands are full"); empty otherwise.
  const std::string& failure_reason() const { return reason_; }

  /// An optional label (BehaviorTree.CPP's `name` attribute).
  const std::string& name() const { return name_; }
  void set_name(std::string name) { name_ = std::move(name); }
  const std::vector<std::unique_ptr<Node>>& children() const { return children_; }

  /// The pre- and post-condition scripts (`_skipIf`, `_onSuccess`, ...; engine/bt/node_scripts),
  /// or null; constant once set, shared by copies.
  const std::shared_ptr<const NodeScripts>& scripts() const { return scripts_; }
  void set_scripts(std::shared_ptr<const NodeScripts> scripts) { scripts_ = std::move(scripts); }
  /// Where the node was read (file and line, or JSON pointer), for errors found at tick.
  const SourcePlace& place() const { return place_; }
  void set_place(SourcePlace place) { place_ = std::move(place); }

 protected:
  Node() = default;
  explicit Node(std::vector<std::unique_ptr<Node>> children);
  Node(const Node& other);
  Node& operator=(const Node&) = delete;

  virtual Status on_tick(TickContext& context) = 0;
  /// Called by halt() when this node is running; the default halts every child.
  virtual void on_halt(TickContext& context);
  /// Called by halt() after on_halt: forget progress (current child, attempts).
  virtual void on_reset() {}
  /// Halts every child (running ones are told; all are reset).
  void halt_children(TickContext& context, std::size_t from = 0);

  std::vector<std::unique_ptr<Node>> children_;
  std::string reason_;

 private:
  Status status_ = Status::kIdle;
  std::string name_;
  std::shared_ptr<const NodeScripts> scripts_;
  SourcePlace place_;
  bool skipped_ = false;
};

/// Ticks children in order; fails at the first failure, runs while one runs (resuming there on
/// the next tick), succeeds when all succeed. Empty: success.
class Sequence : public Node {
 public:
  explicit Sequence(std::vector<std::unique_ptr<Node>> children) : Node(std::move(children)) {}
  NodeKind kind() const override { return NodeKind::kSequence; }
  std::unique_ptr<Node> clone() const override { return std::make_unique<Sequence>(*this); }

 protected:
  Status on_tick(TickContext& context) override;
  void on_reset() override { current_ = 0; }

 private:
  std::size_t current_ = 0;
};

/// Tries children in order until one succeeds (resuming at a running one). Empty: failure.
class Fallback : public Node {
 public:
  explicit Fallback(std::vector<std::unique_ptr<Node>> children) : Node(std::move(children)) {}
  NodeKind kind() const override { return NodeKind::kFallback; }
  std::unique_ptr<Node> clone() const override { return std::make_unique<Fallback>(*this); }

 protected:
  Status on_tick(TickContext& context) override;
  void on_reset() override { current_ = 0; }

 private:
  std::size_t current_ = 0;
};

/// A sequence that re-ticks its children from the first on every tick, so an earlier condition
/// that stops holding halts the running child behind it.
class ReactiveSequence : public Node {
 public:
  explicit ReactiveSequence(std::vector<std::unique_ptr<Node>> children)
      : Node(std::move(children)) {}
  NodeKind kind() const override { return NodeKind::kReactiveSequence; }
  std::unique_ptr<Node> clone() const override { return std::make_unique<ReactiveSequence>(*this); }

 protected:
  Status on_tick(TickContext& context) override;
};

/// Ticks every unfinished child each tick; succeeds once `success_threshold` children have
/// succeeded, fails once `failure_threshold` have failed (halting the rest). A threshold of -1
/// means all children (BehaviorTree.CPP's convention); defaults: -1 and 1.
class Parallel : public Node {
 public:
  Parallel(std::vector<std::unique_ptr<Node>> children, int success_threshold = -1,
           int failure_threshold = 1);
  NodeKind kind() const override { return NodeKind::kParallel; }
  std::unique_ptr<Node> clone() const override { return std::make_unique<Parallel>(*this); }
  int success_threshold() const { return success_threshold_; }
  int failure_threshold() const { return failure_threshold_; }

 protected:
  Status on_tick(TickContext& context) override;

 private:
  int resolved(int threshold) const;
  int success_threshold_;
  int failure_threshold_;
};

/// Swaps success and failure of its child; running stays running.
class Inverter : public Node {
 public:
  explicit Inverter(std::unique_ptr<Node> child);
  NodeKind kind() const override { return NodeKind::kInverter; }
  std::unique_ptr<Node> clone() const override { return std::make_unique<Inverter>(*this); }

 protected:
  Status on_tick(TickContext& context) override;
};

/// A leaf that answers at once, always the same: BehaviorTree.CPP's AlwaysSuccess and
/// AlwaysFailure (`success` true or false).
class Constant : public Node {
 public:
  explicit Constant(bool success) : success_(success) {}
  NodeKind kind() const override {
    return success_ ? NodeKind::kAlwaysSuccess : NodeKind::kAlwaysFailure;
  }
  std::unique_ptr<Node> clone() const override { return std::make_unique<Constant>(*this); }

 protected:
  Status on_tick(TickContext& context) override;

 private:
  bool success_;
};

/// Runs its child and, once it finishes, answers success (ForceSuccess) or failure
/// (ForceFailure) whatever the child answered; running passes through.
class Force : public Node {
 public:
  Force(std::unique_ptr<Node> child, bool success);
  NodeKind kind() const override {
    return success_ ? NodeKind::kForceSuccess : NodeKind::kForceFailure;
  }
  std::unique_ptr<Node> clone() const override { return std::make_unique<Force>(*this); }

 protected:
  Status on_tick(TickContext& context) override;

 private:
  bool success_;
};

/// True for the node kinds that have exactly one child (Inverter, Retry, ForceSuccess,
/// ForceFailure, Repeat, KeepRunningUntilFailure): their child is `child` in the JSON form.
bool has_one_child(NodeKind kind);
/// True for the control nodes, whose children are a list (`children` in the JSON form).
bool has_children_list(NodeKind kind);

/// The deepest nesting of nodes a tree file may have (SubTrees inlined); deeper is an input error
/// rather than a risk to the reader's stack.
inline constexpr int kMaxTreeDepth = 200;

/// The most nodes a tree file may hold (SubTrees inlined), in JSON and XML alike: reading
/// stops with an error at the first node past it.
inline constexpr int kMaxTreeNodes = 100000;

/// The most attempts a Retry read from a file may make: a child that fails at once is retried
/// within one tick, so the count bounds the work of a tick.
inline constexpr int kMaxRetryAttempts = 1000;

/// Re-runs a failing child up to `attempts` times in all (BehaviorTree.CPP's
/// RetryUntilSuccessful); a child that fails at once is retried within the same tick.
class Retry : public Node {
 public:
  Retry(std::unique_ptr<Node> child, int attempts);
  NodeKind kind() const override { return NodeKind::kRetry; }
  std::unique_ptr<Node> clone() const override { return std::make_unique<Retry>(*this); }
  int attempts() const { return attempts_; }
  /// The blackboard key the count is read from when a run starts (`num_attempts="{n}"`), or "".
  const std::string& count_key() const { return count_key_; }
  void set_count_key(std::string key) { count_key_ = std::move(key); }

 protected:
  Status on_tick(TickContext& context) override;
  void on_reset() override { failures_ = 0; }

 private:
  std::string count_key_;
  int attempts_;
  int failures_ = 0;
};

/// A clause of the goal language, checked on the robot's own mind by the tick's evaluator;
/// success when it holds, failure otherwise, never running.
class ConditionNode : public Node {
 public:
  /// Parses `clause` (throws InputError, placed within the clause text, when it is not one).
  explicit ConditionNode(std::string clause);
  /// Takes a clause parsed elsewhere; `clause` is its text. `compiled` (optional) is the clause
  /// resolved against the scene the tree runs in (tree readers given a scene compile it).
  ConditionNode(std::string clause, ClausePtr parsed, CompiledClausePtr compiled = nullptr);
  NodeKind kind() const override { return NodeKind::kCondition; }
  std::unique_ptr<Node> clone() const override { return std::make_unique<ConditionNode>(*this); }
  /// The clause as written ("human sees robot carries football").
  const std::string& clause() const { return clause_; }
  /// The parsed clause, for evaluators.
  const Clause& parsed() const { return *parsed_; }
  const ClausePtr& parsed_ptr() const { return parsed_; }
  /// The clause resolved against the scene, or null when the tree was made without one
  /// (constant once set, and shared by copies: a copy of the tree never recompiles).
  const CompiledClausePtr& compiled() const { return compiled_; }

 protected:
  Status on_tick(TickContext& context) override;

 private:
  friend void compile_conditions(Node& node, const SceneModel& scene, int agent);
  std::string clause_;
  ClausePtr parsed_;
  CompiledClausePtr compiled_;
};

/// Compiles, against `scene` with `agent` as `me`, every Condition below `node` that was made
/// without a scene (trees built in code); compiled ones are kept. Throws InputError as
/// compile_clause does.
void compile_conditions(Node& node, const SceneModel& scene, int agent);

/// A registered action type with its parameters; starts the action on its first tick, advances
/// it one frame per tick after that, and applies its expectations when it succeeds.
class ActionNode : public Node {
 public:
  /// Makes the action through the registry; throws InputError for an unknown name.
  ActionNode(const ActionRegistry& registry, std::string action, ActionParams params);
  /// Wraps an instance made elsewhere (tests, the search).
  ActionNode(std::string action, ActionParams params, std::unique_ptr<Action> instance);
  ActionNode(const ActionNode& other);
  NodeKind kind() const override { return NodeKind::kAction; }
  std::unique_ptr<Node> clone() const override { return std::make_unique<ActionNode>(*this); }

  /// The registered type name ("grab").
  const std::string& action() const { return action_; }
  const ActionParams& params() const { return params_; }
  /// The parameters of the last start, blackboard references (`{target}`) replaced by the
  /// values they read (equal to params() when the node has none).
  const ActionParams& resolved_params() const { return resolved_; }
  /// The running instance (its state is part of the tree's value).
  const Action& instance() const { return *instance_; }

 protected:
  Status on_tick(TickContext& context) override;
  void on_halt(TickContext& context) override;

 private:
  Status finish(const ActionResult& result, TickContext& context);
  ActionParams resolve(TickContext& context) const;
  std::string action_;
  ActionParams params_;
  ActionParams resolved_;
  std::shared_ptr<const PortList> ports_;  // the type's ports, when made through the registry
  std::unique_ptr<Action> instance_;
  bool started_ = false;
};

/// A whole tree: an id and a root. Copying copies every node with its running state.
class Tree {
 public:
  Tree() = default;
  Tree(std::string id, std::unique_ptr<Node> root);
  Tree(const Tree& other);
  Tree& operator=(const Tree& other);
  Tree(Tree&&) = default;
  Tree& operator=(Tree&&) = default;

  /// Ticks the root once (an empty tree succeeds). A tick whose work passes
  /// context.work_limit is cut there: everything is halted and the tree fails, with the node
  /// where it was cut in failure_reason() and work_limit_node().
  Status tick(TickContext& context);
  /// Halts everything running and resets to idle.
  void halt(TickContext& context);
  /// compile_conditions on the whole tree.
  void compile_conditions(const SceneModel& scene, int agent);
  Status status() const;
  /// True when the last tick was cut at the work limit (the tree then failed).
  bool over_work_limit() const { return !work_limit_node_.empty(); }
  /// Where the cut tick stopped, as a JSON pointer into the tree's JSON form
  /// ("/root/child/child"); empty unless over_work_limit().
  const std::string& work_limit_node() const { return work_limit_node_; }
  bool empty() const { return !root_; }
  const Node& root() const { return *root_; }
  /// The BehaviorTree ID ("main" by default).
  const std::string& id() const { return id_; }
  /// The action nodes running now, in tree order.
  std::vector<const ActionNode*> running_actions() const;
  /// The deepest failure reason under the root, after a failure.
  std::string failure_reason() const;
  /// The tree's own blackboard (part of its running state: copied with the tree).
  const Blackboard& blackboard() const { return blackboard_; }
  Blackboard& blackboard() { return blackboard_; }

 private:
  std::string id_ = "main";
  std::unique_ptr<Node> root_;
  Blackboard blackboard_;
  std::string work_limit_node_;
  std::string work_limit_reason_;
};

/// Children lists for the builders below.
template <class... Children>
std::vector<std::unique_ptr<Node>> nodes(Children&&... children) {
  std::vector<std::unique_ptr<Node>> list;
  (list.push_back(std::forward<Children>(children)), ...);
  return list;
}

/// Builders for trees written in code: `sequence(condition("..."), action(r, "grab", {...}))`.
template <class... Children>
std::unique_ptr<Node> sequence(Children&&... children) {
  return std::make_unique<Sequence>(nodes(std::forward<Children>(children)...));
}
template <class... Children>
std::unique_ptr<Node> fallback(Children&&... children) {
  return std::make_unique<Fallback>(nodes(std::forward<Children>(children)...));
}
template <class... Children>
std::unique_ptr<Node> reactive_sequence(Children&&... children) {
  return std::make_unique<ReactiveSequence>(nodes(std::forward<Children>(children)...));
}
std::unique_ptr<Node> parallel(std::vector<std::unique_ptr<Node>> children,
                               int success_threshold = -1, int failure_threshold = 1);
std::unique_ptr<Node> inverter(std::unique_ptr<Node> child);
std::unique_ptr<Node> retry(std::unique_ptr<Node> child, int attempts);
std::unique_ptr<Node> condition(std::string clause);
std::unique_ptr<Node> action(const ActionRegistry& registry, std::string name,
                             ActionParams params = {});

}  // namespace selfsim::bt
