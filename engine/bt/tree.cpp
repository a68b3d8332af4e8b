// Tick semantics of every behaviour-tree node, and trees as copyable values.
#include "engine/bt/tree.hpp"

#include <stdexcept>

#include "dsl/diagnostics.hpp"
#include "dsl/names.hpp"
#include "dsl/parser.hpp"
#include "engine/bt/tree_blackboard.hpp"

namespace selfsim::bt {

const char* kind_name(NodeKind kind) {
  switch (kind) {
    case NodeKind::kSequence:
      return "Sequence";
    case NodeKind::kFallback:
      return "Fallback";
    case NodeKind::kReactiveSequence:
      return "ReactiveSequence";
    case NodeKind::kParallel:
      return "Parallel";
    case NodeKind::kInverter:
      return "Inverter";
    case NodeKind::kRetry:
      return "Retry";
    case NodeKind::kCondition:
      return "Condition";
    case NodeKind::kAction:
      return "Action";
    case NodeKind::kAlwaysSuccess:
      return "AlwaysSuccess";
    case NodeKind::kAlwaysFailure:
      return "AlwaysFailure";
    case NodeKind::kForceSuccess:
      return "ForceSuccess";
    case NodeKind::kForceFailure:
      return "ForceFailure";
    case NodeKind::kSequenceWithMemory:
      return "SequenceWithMemory";
    case NodeKind::kReactiveFallback:
      return "ReactiveFallback";
    case NodeKind::kIfThenElse:
      return "IfThenElse";
    case NodeKind::kWhileDoElse:
      return "WhileDoElse";
    case NodeKind::kRepeat:
      return "Repeat";
    case NodeKind::kKeepRunningUntilFailure:
      return "KeepRunningUntilFailure";
    case NodeKind::kScript:
      return "Script";
    case NodeKind::kScriptCondition:
      return "ScriptCondition";
    case NodeKind::kSetBlackboard:
      return "SetBlackboard";
    case NodeKind::kPrecondition:
      return "Precondition";
    case NodeKind::kDelay:
      return "Delay";
    case NodeKind::kTimeout:
      return "Timeout";
    case NodeKind::kSubTree:
      return "SubTree";
  }
  return "?";
}

Node::Node(std::vector<std::unique_ptr<Node>> children) : children_(std::move(children)) {
  for (const std::unique_ptr<Node>& child : children_) {
    if (!child) throw std::invalid_argument("behaviour tree: a child node is null");
  }
}

Node::Node(const Node& other)
    : reason_(other.reason_),
      status_(other.status_),
      name_(other.name_),
      scripts_(other.scripts_),
      place_(other.place_) {
  children_.reserve(other.children_.size());
  for (const std::unique_ptr<Node>& child : other.children_) children_.push_back(child->clone());
}

Status Node::tick(TickContext& context) {
  if (context.work_limit > 0 && ++context.work > context.work_limit) throw TickWorkExceeded(this);
  reason_.clear();
  skipped_ = false;
  if (scripts_) {
    Status answer = Status::kIdle;
    bool skipped = false;
    std::string reason;
    if (check_preconditions(*this, context, &answer, &skipped, &reason)) {
      // Skipped: the node stays idle and its parent goes on as after a success.
      if (skipped) {
        skipped_ = true;
        return Status::kSuccess;
      }
      status_ = answer;
      reason_ = reason;
      run_postconditions(*this, status_, context);
      return status_;
    }
  }
  status_ = on_tick(context);
  if (status_ == Status::kIdle) throw std::logic_error("a node's tick returned idle");
  if (scripts_ && finished(status_)) run_postconditions(*this, status_, context);
  return status_;
}

void Node::halt(TickContext& context) {
  if (context.work_limit > 0 && ++context.work > context.work_limit) throw TickWorkExceeded(this);
  if (status_ == Status::kRunning) {
    on_halt(context);
    if (scripts_) run_halted_script(*this, context);
  }
  halt_children(context);
  on_reset();
  status_ = Status::kIdle;
}

void Node::on_halt(TickContext& context) { (void)context; }

void Node::halt_children(TickContext& context, std::size_t from) {
  for (std::size_t i = from; i < children_.size(); ++i) children_[i]->halt(context);
}

Status Sequence::on_tick(TickContext& context) {
  while (current_ < children_.size()) {
    Node& child = *children_[current_];
    const Status status = child.tick(context);
    if (status == Status::kRunning) return Status::kRunning;
    if (status == Status::kFailure) {
      reason_ = child.failure_reason();
      halt_children(context);
      current_ = 0;
      return Status::kFailure;
    }
    ++current_;
  }
  halt_children(context);
  current_ = 0;
  return Status::kSuccess;
}

Status Fallback::on_tick(TickContext& context) {
  std::string last_reason;
  while (current_ < children_.size()) {
    Node& child = *children_[current_];
    const Status status = child.tick(context);
    if (status == Status::kRunning) return Status::kRunning;
    if (status == Status::kSuccess && !child.skipped()) {
      halt_children(context);
      current_ = 0;
      return Status::kSuccess;
    }
    if (!child.skipped()) last_reason = child.failure_reason();
    ++current_;
  }
  reason_ = children_.empty() ? "a Fallback without children fails" : last_reason;
  halt_children(context);
  current_ = 0;
  return Status::kFailure;
}

Status ReactiveSequence::on_tick(TickContext& context) {
  for (std::size_t i = 0; i < children_.size(); ++i) {
    Node& child = *children_[i];
    const Status status = child.tick(context);
    if (status == Status::kRunning) {
      // Whatever ran behind this child is no longer reached: halt it.
      halt_children(context, i + 1);
      return Status::kRunning;
    }
    if (status == Status::kFailure) {
      reason_ = child.failure_reason();
      halt_children(context);
      return Status::kFailure;
    }
  }
  halt_children(context);
  return Status::kSuccess;
}

Parallel::Parallel(std::vector<std::unique_ptr<Node>> children, int success_threshold,
                   int failure_threshold)
    : Node(std::move(children)),
      success_threshold_(success_threshold),
      failure_threshold_(failure_threshold) {
  const int count = static_cast<int>(children_.size());
  for (int threshold : {success_threshold, failure_threshold}) {
    const int value = resolved(threshold);
    if (count > 0 && (value < 1 || value > count)) {
      throw std::invalid_argument("Parallel: threshold " + std::to_string(threshold) +
                                  " does not fit " + std::to_string(count) + " children");
    }
  }
}

int Parallel::resolved(int threshold) const {
  const int count = static_cast<int>(children_.size());
  return threshold < 0 ? count + threshold + 1 : threshold;
}

Status Parallel::on_tick(TickContext& context) {
  const int count = static_cast<int>(children_.size());
  if (count == 0) return Status::kSuccess;
  const int needed_successes = resolved(success_threshold_);
  const int allowed_failures = resolved(failure_threshold_);
  int successes = 0;
  int failures = 0;
  std::string reason;
  for (const std::unique_ptr<Node>& child : children_) {
    Status status = child->status();
    // Children that finished earlier in this run keep their result and are not ticked again.
    if (status != Status::kSuccess && status != Status::kFailure) status = child->tick(context);
    if (status == Status::kSuccess) ++successes;
    if (status == Status::kFailure) {
      ++failures;
      if (reason.empty()) reason = child->failure_reason();
    }
    if (successes >= needed_successes) {
      halt_children(context);
      return Status::kSuccess;
    }
    if (failures >= allowed_failures || failures > count - needed_successes) {
      reason_ = reason;
      halt_children(context);
      return Status::kFailure;
    }
  }
  return Status::kRunning;
}

Inverter::Inverter(std::unique_ptr<Node> child) : Node(nodes(std::move(child))) {}

Status Inverter::on_tick(TickContext& context) {
  const Status status = children_[0]->tick(context);
  if (status == Status::kRunning) return Status::kRunning;
  halt_children(context);
  if (status == Status::kSuccess) {
    reason_ = "Inverter: its child succeeded";
    return Status::kFailure;
  }
  return Status::kSuccess;
}

ConditionNode::ConditionNode(std::string clause)
    : clause_(std::move(clause)), parsed_(parse_clause(clause_, SourcePlace{})) {}

ConditionNode::ConditionNode(std::string clause, ClausePtr parsed, CompiledClausePtr compiled)
    : clause_(std::move(clause)), parsed_(std::move(parsed)), compiled_(std::move(compiled)) {
  if (!parsed_) throw std::invalid_argument("ConditionNode: no parsed clause for " + clause_);
}

void Tree::compile_conditions(const SceneModel& scene, int agent) {
  if (root_) bt::compile_conditions(*root_, scene, agent);
}

void compile_conditions(Node& node, const SceneModel& scene, int agent) {
  if (node.kind() == NodeKind::kCondition) {
    auto& condition = static_cast<ConditionNode&>(node);
    if (!condition.compiled_)
      condition.compiled_ = compile_clause(*condition.parsed_, scene, agent);
  }
  for (const std::unique_ptr<Node>& child : node.children()) {
    compile_conditions(*child, scene, agent);
  }
}

Status ConditionNode::on_tick(TickContext& context) {
  if (context.conditions == nullptr) {
    throw std::logic_error("a Condition node was ticked without a ConditionEvaluator: " + clause_);
  }
  if (context.conditions->holds(*this, context)) return Status::kSuccess;
  reason_ = "condition does not hold: " + clause_;
  return Status::kFailure;
}

ActionNode::ActionNode(const ActionRegistry& registry, std::string action, ActionParams params)
    : action_(std::move(action)), params_(std::move(params)) {
  const ActionType& type = registry.at(action_);
  const std::string problem = check_params(type.ports, params_, nullptr, -1);
  if (!problem.empty()) {
    throw InputError(Diagnostic{SourcePlace{}, "action " + quoted(action_) + ": " + problem, ""});
  }
  instance_ = registry.create(action_);
  ports_ = std::make_shared<const PortList>(type.ports);
  resolved_ = params_;
}

ActionNode::ActionNode(std::string action, ActionParams params, std::unique_ptr<Action> instance)
    : action_(std::move(action)),
      params_(std::move(params)),
      resolved_(params_),
      instance_(std::move(instance)) {
  if (!instance_) throw std::invalid_argument("ActionNode: no action instance for " + action_);
}

ActionNode::ActionNode(const ActionNode& other)
    : Node(other),
      action_(other.action_),
      params_(other.params_),
      resolved_(other.resolved_),
      ports_(other.ports_),
      instance_(other.instance_->clone()),
      started_(other.started_) {}

Status ActionNode::on_tick(TickContext& context) {
  ActionContext& action_context = context.action;
  if (!started_) {
    resolved_ = resolve(context);
    started_ = true;
    if (context.observer != nullptr) context.observer->action_started(*this, action_context);
    const Applicability applicability = instance_->applicable(action_context.query());
    if (!applicability.applicable) {
      return finish(ActionResult::failure("cannot apply: " + applicability.reason), context);
    }
    const ActionResult result = instance_->start(action_context, resolved_);
    if (result.status == Status::kRunning) return Status::kRunning;
    return finish(result, context);
  }
  const ActionResult result = instance_->tick(action_context);
  if (result.status == Status::kRunning) return Status::kRunning;
  return finish(result, context);
}

Status ActionNode::finish(const ActionResult& result, TickContext& context) {
  started_ = false;
  ActionContext& action_context = context.action;
  if (result.status == Status::kSuccess) {
    for (const Expectation& expectation :
         instance_->expectations(action_context.query(), resolved_)) {
      apply_expectation(expectation, *action_context.world);
    }
  } else {
    reason_ = action_ + ": " + result.reason;
  }
  if (context.observer != nullptr) context.observer->action_ended(*this, result, action_context);
  return result.status == Status::kSuccess ? Status::kSuccess : Status::kFailure;
}

void ActionNode::on_halt(TickContext& context) {
  if (!started_) return;
  started_ = false;
  instance_->halt(context.action);
  if (context.observer != nullptr) context.observer->action_halted(*this, context.action);
}

Tree::Tree(std::string id, std::unique_ptr<Node> root)
    : id_(std::move(id)), root_(std::move(root)) {}

Tree::Tree(const Tree& other)
    : id_(other.id_),
      root_(other.root_ ? other.root_->clone() : nullptr),
      blackboard_(other.blackboard_),
      work_limit_node_(other.work_limit_node_),
      work_limit_reason_(other.work_limit_reason_) {}

Tree& Tree::operator=(const Tree& other) {
  if (this != &other) {
    id_ = other.id_;
    root_ = other.root_ ? other.root_->clone() : nullptr;
    blackboard_ = other.blackboard_;
    work_limit_node_ = other.work_limit_node_;
    work_limit_reason_ = other.work_limit_reason_;
  }
  return *this;
}

namespace {

// The JSON pointer of `target` below `node` (at `pointer`), or "" when it is not there.
std::string pointer_to(const Node& node, const Node* target, const std::string& pointer) {
  if (&node == target) return pointer;
  const bool one_child = has_one_child(node.kind());
  for (std::size_t i = 0; i < node.children().size(); ++i) {
    const std::string found =
        pointer_to(*node.children()[i], target,
                   pointer + (one_child ? "/child" : "/children/" + std::to_string(i)));
    if (!found.empty()) return found;
  }
  return "";
}

}  // namespace

Status Tree::status() const {
  if (over_work_limit()) return Status::kFailure;
  return root_ ? root_->status() : Status::kIdle;
}

Status Tree::tick(TickContext& context) {
  if (!root_) return Status::kSuccess;
  if (over_work_limit()) return Status::kFailure;
  context.work = 0;
  BlackboardScope scope(blackboard_, nullptr);
  BlackboardScope* const saved = context.blackboard;
  context.blackboard = &scope;
  struct Restore {
    TickContext& context;
    BlackboardScope* saved;
    ~Restore() { context.blackboard = saved; }
  } restore{context, saved};
  try {
    return root_->tick(context);
  } catch (const TickWorkExceeded& exceeded) {
    work_limit_node_ = pointer_to(*root_, exceeded.node, "/root");
    if (work_limit_node_.empty()) work_limit_node_ = "/root";
    work_limit_reason_ = "one tick did more than " + std::to_string(context.work_limit) +
                         " node ticks and halts (the limit of a tick's work), cut at the " +
                         kind_name(exceeded.node->kind()) + " node " + work_limit_node_ +
                         ": a Retry whose child fails at once retries within the tick, and "
                         "nested Retries multiply their attempts";
    // Halting visits each node once: bounded by the tree, so it needs no limit.
    const std::int64_t limit = context.work_limit;
    context.work_limit = 0;
    root_->halt(context);
    context.work_limit = limit;
    return Status::kFailure;
  }
}

void Tree::halt(TickContext& context) {
  work_limit_node_.clear();
  work_limit_reason_.clear();
  if (!root_) return;
  BlackboardScope scope(blackboard_, nullptr);
  BlackboardScope* const saved = context.blackboard;
  context.blackboard = &scope;
  // Halting visits each node once: bounded by the tree, so it needs no limit.
  const std::int64_t limit = context.work_limit;
  context.work_limit = 0;
  root_->halt(context);
  context.work_limit = limit;
  context.blackboard = saved;
}

namespace {
void collect_running(const Node& node, std::vector<const ActionNode*>& out) {
  if (node.kind() == NodeKind::kAction && node.status() == Status::kRunning) {
    out.push_back(static_cast<const ActionNode*>(&node));
  }
  for (const std::unique_ptr<Node>& child : node.children()) collect_running(*child, out);
}
}  // namespace

std::vector<const ActionNode*> Tree::running_actions() const {
  std::vector<const ActionNode*> running;
  if (root_) collect_running(*root_, running);
  return running;
}

std::string Tree::failure_reason() const {
  if (over_work_limit()) return work_limit_reason_;
  return root_ ? root_->failure_reason() : "";
}

std::unique_ptr<Node> parallel(std::vector<std::unique_ptr<Node>> children, int success_threshold,
                               int failure_threshold) {
  return std::make_unique<Parallel>(std::move(children), success_threshold, failure_threshold);
}

std::unique_ptr<Node> inverter(std::unique_ptr<Node> child) {
  return std::make_unique<Inverter>(std::move(child));
}

std::unique_ptr<Node> retry(std::unique_ptr<Node> child, int attempts) {
  return std::make_unique<Retry>(std::move(child), attempts);
}

std::unique_ptr<Node> condition(std::string clause) {
  return std::make_unique<ConditionNode>(std::move(clause));
}

std::unique_ptr<Node> action(const ActionRegistry& registry, std::string name,
                             ActionParams params) {
  return std::make_unique<ActionNode>(registry, std::move(name), std::move(params));
}

}  // namespace selfsim::bt
