// Blackboard nodes and pre/post-condition scripts: what they check when made, and their ticks.
#include "engine/bt/tree_blackboard.hpp"

#include <algorithm>
#include <cmath>

#include "dsl/names.hpp"

namespace selfsim::bt {

const std::vector<std::string>& node_script_attributes() {
  static const std::vector<std::string> kAttributes = {"_failureIf", "_successIf", "_skipIf",
                                                       "_while",     "_onSuccess", "_onFailure",
                                                       "_post",      "_onHalted"};
  return kAttributes;
}

bool is_node_script_attribute(const std::string& attribute) {
  const auto& all = node_script_attributes();
  return std::find(all.begin(), all.end(), attribute) != all.end();
}

const Script* NodeScripts::find(const std::string& attribute) const {
  const auto found = scripts.find(attribute);
  return found == scripts.end() ? nullptr : found->second.get();
}

ScriptPtr parse_script_attribute(const std::string& attribute, const std::string& text) {
  try {
    return std::make_shared<const Script>(Script::parse(text));
  } catch (const ScriptError& error) {
    throw NodeSpecError(attribute, "the script " + quoted(attribute) + ", column " +
                                       std::to_string(error.column()) + ": " + error.what());
  }
}

const std::vector<std::string>& blackboard_node_names() {
  static const std::vector<std::string> kNames = {
      "Script", "ScriptCondition", "SetBlackboard", "Precondition", "Delay", "Timeout", "SubTree"};
  return kNames;
}

std::shared_ptr<const NodeScripts> read_node_scripts(
    const std::map<std::string, std::string>& attributes) {
  auto scripts = std::make_shared<NodeScripts>();
  for (const auto& [attribute, text] : attributes) {
    if (is_node_script_attribute(attribute)) {
      scripts->scripts[attribute] = parse_script_attribute(attribute, text);
    }
  }
  if (scripts->scripts.empty()) return nullptr;
  return scripts;
}

std::unique_ptr<Node> make_port_node(const std::string& name,
                                     std::map<std::string, std::string> ports,
                                     std::vector<std::unique_ptr<Node>> children) {
  static const std::pair<const char*, NodeKind> kKinds[] = {
      {"Script", NodeKind::kScript},
      {"ScriptCondition", NodeKind::kScriptCondition},
      {"SetBlackboard", NodeKind::kSetBlackboard},
      {"Precondition", NodeKind::kPrecondition},
      {"Delay", NodeKind::kDelay},
      {"Timeout", NodeKind::kTimeout}};
  for (auto it = ports.begin(); it != ports.end();) {
    const bool port = it->first != "name" && !is_node_script_attribute(it->first);
    it = port ? std::next(it) : ports.erase(it);
  }
  for (const auto& [kind_text, kind] : kKinds) {
    if (name == kind_text) {
      return std::make_unique<PortNode>(kind, std::move(ports), std::move(children));
    }
  }
  return nullptr;
}

std::int64_t frames_for_milliseconds(double milliseconds, double dt) {
  // The small allowance keeps 1000 ms at 1/30 s at 30 frames despite rounding in dt.
  return static_cast<std::int64_t>(std::ceil(milliseconds / 1000.0 / dt - 1e-9));
}

void blackboard_error(const Node& node, const std::string& message) {
  const std::string label = node.name().empty() ? "" : " " + quoted(node.name());
  throw InputError(
      Diagnostic{node.place(), std::string(kind_name(node.kind())) + label + ": " + message, ""});
}

BlackboardScope& scope_of(const Node& node, TickContext& context) {
  if (context.blackboard == nullptr) {
    blackboard_error(node, "ticked without a blackboard (tick it through its bt::Tree)");
  }
  return *context.blackboard;
}

int blackboard_integer(const Node& node, TickContext& context, const std::string& port,
                       const std::string& key, int min, int max) {
  const BlackboardValue* found = scope_of(node, context).find(key);
  if (found == nullptr) {
    blackboard_error(node, "the port " + quoted(port) + " reads the blackboard key " + quoted(key) +
                               ", which is not set");
  }
  double number = 0;
  const bool numeric = found->type() == BlackboardValue::Type::kNumber
                           ? (number = found->as_number(), true)
                           : found->type() == BlackboardValue::Type::kText &&
                                 text_as_number(found->as_text(), &number);
  if (!numeric || number != std::floor(number) || number < min || number > max) {
    blackboard_error(node, "the port " + quoted(port) + " reads the blackboard key " + quoted(key) +
                               ", which holds " + found->describe() + ", not an integer from " +
                               std::to_string(min) + " to " + std::to_string(max));
  }
  return static_cast<int>(number);
}

namespace {

bool script_holds(const Node& node, const Script& script, const std::string& attribute,
                  TickContext& context) {
  try {
    return script.holds(scope_of(node, context));
  } catch (const ScriptError& error) {
    blackboard_error(node, "the script " + quoted(attribute) + " (" + script.text() + "), column " +
                               std::to_string(error.column()) + ": " + error.what());
  }
}

void script_run(const Node& node, const Script& script, const std::string& attribute,
                TickContext& context) {
  try {
    script.run(scope_of(node, context));
  } catch (const ScriptError& error) {
    blackboard_error(node, "the script " + quoted(attribute) + " (" + script.text() + "), column " +
                               std::to_string(error.column()) + ": " + error.what());
  }
}

std::string require_port(const std::map<std::string, std::string>& ports, const std::string& name,
                         const std::string& node) {
  const auto found = ports.find(name);
  if (found == ports.end()) throw NodeSpecError(name, node + " needs the port " + quoted(name));
  return found->second;
}

// A duration port as written: `{key}`, or a whole number of milliseconds.
void check_milliseconds(const std::map<std::string, std::string>& ports, const std::string& name,
                        const std::string& node) {
  const std::string text = require_port(ports, name, node);
  if (!blackboard_reference(text).empty()) return;
  double number = 0;
  if (!text_as_number(text, &number) || number < 0 || number != std::floor(number) ||
      number > 1e9) {
    throw NodeSpecError(name, "the port " + quoted(name) +
                                  " must be whole milliseconds from 0 to 1000000000 or a "
                                  "{blackboard key}, got " +
                                  quoted(text));
  }
}

}  // namespace

PortNode::PortNode(NodeKind kind, std::map<std::string, std::string> ports,
                   std::vector<std::unique_ptr<Node>> children)
    : Node(std::move(children)), kind_(kind), ports_(std::move(ports)) {
  const std::string node = kind_name(kind);
  std::vector<std::string> allowed;
  std::size_t child_count = 1;
  switch (kind) {
    case NodeKind::kScript:
    case NodeKind::kScriptCondition:
      allowed = {"code"};
      child_count = 0;
      script_ = parse_script_attribute("code", require_port(ports_, "code", node));
      break;
    case NodeKind::kSetBlackboard: {
      allowed = {"value", "output_key"};
      child_count = 0;
      require_port(ports_, "value", node);
      const std::string key = require_port(ports_, "output_key", node);
      if (key.empty() || !blackboard_reference(key).empty()) {
        throw NodeSpecError("output_key",
                            "the port `output_key` is the name of the key to write "
                            "(`output_key=\"target\"`), got " +
                                quoted(key));
      }
      break;
    }
    case NodeKind::kPrecondition: {
      allowed = {"if", "else"};
      script_ = parse_script_attribute("if", require_port(ports_, "if", node));
      const auto otherwise = ports_.find("else");
      if (otherwise != ports_.end() && otherwise->second != "SUCCESS" &&
          otherwise->second != "FAILURE") {
        throw NodeSpecError(
            "else", "the port `else` must be SUCCESS or FAILURE, got " + quoted(otherwise->second));
      }
      break;
    }
    case NodeKind::kDelay:
      allowed = {"delay_msec"};
      check_milliseconds(ports_, "delay_msec", node);
      break;
    case NodeKind::kTimeout:
      allowed = {"msec"};
      check_milliseconds(ports_, "msec", node);
      break;
    default:
      throw std::invalid_argument(std::string("PortNode: not a port node: ") + node);
  }
  for (const auto& [name, value] : ports_) {
    (void)value;
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      throw NodeSpecError(
          name, "unknown port " + quoted(name) + " of " + node + did_you_mean(name, allowed));
    }
  }
  if (children_.size() != child_count) {
    throw NodeSpecError(
        "", node + (child_count == 0 ? " has no children" : " needs exactly one child") + ", has " +
                std::to_string(children_.size()));
  }
}

std::int64_t PortNode::duration_frames(TickContext& context, const std::string& port) const {
  const std::string& text = ports_.at(port);
  const std::string key = blackboard_reference(text);
  const double milliseconds =
      key.empty() ? std::stod(text) : blackboard_integer(*this, context, port, key, 0, 1000000000);
  return frames_for_milliseconds(milliseconds, context.action.dt);
}

Status PortNode::on_tick(TickContext& context) {
  switch (kind_) {
    case NodeKind::kScript:
      script_run(*this, *script_, "code", context);
      return Status::kSuccess;
    case NodeKind::kScriptCondition:
      if (script_holds(*this, *script_, "code", context)) return Status::kSuccess;
      reason_ = "ScriptCondition is false: " + script_->text();
      return Status::kFailure;
    case NodeKind::kSetBlackboard: {
      BlackboardScope& scope = scope_of(*this, context);
      const std::string& value = ports_.at("value");
      const std::string key = blackboard_reference(value);
      if (key.empty()) {
        scope.set(ports_.at("output_key"), BlackboardValue::text(value));
      } else {
        const BlackboardValue* found = scope.find(key);
        if (found == nullptr) {
          blackboard_error(*this, "the port `value` reads the blackboard key " + quoted(key) +
                                      ", which is not set");
        }
        const BlackboardValue copy = *found;
        scope.set(ports_.at("output_key"), copy);
      }
      return Status::kSuccess;
    }
    case NodeKind::kPrecondition: {
      Node& child = *children_[0];
      if (!child_running_) {
        if (!script_holds(*this, *script_, "if", context)) {
          const auto otherwise = ports_.find("else");
          if (otherwise != ports_.end() && otherwise->second == "SUCCESS") return Status::kSuccess;
          reason_ = "Precondition is false: " + script_->text();
          return Status::kFailure;
        }
      }
      const Status status = child.tick(context);
      child_running_ = status == Status::kRunning;
      if (status == Status::kFailure) reason_ = child.failure_reason();
      if (!child_running_) halt_children(context);
      return status;
    }
    case NodeKind::kDelay:
    case NodeKind::kTimeout: {
      const bool delay = kind_ == NodeKind::kDelay;
      if (start_frame_ < 0) {
        start_frame_ = context.action.frame();
        frames_ = duration_frames(context, delay ? "delay_msec" : "msec");
      }
      const std::int64_t elapsed = context.action.frame() - start_frame_;
      if (delay && elapsed < frames_) return Status::kRunning;
      if (!delay && elapsed > 0 && elapsed >= frames_) {
        halt_children(context);
        start_frame_ = -1;
        reason_ = "Timeout: the child did not finish within " + ports_.at("msec") + " ms (" +
                  std::to_string(frames_) + " frames)";
        return Status::kFailure;
      }
      Node& child = *children_[0];
      const Status status = child.tick(context);
      if (status == Status::kRunning) return status;
      if (status == Status::kFailure) reason_ = child.failure_reason();
      halt_children(context);
      start_frame_ = -1;
      return status;
    }
    default:
      break;
  }
  throw std::logic_error("PortNode: unexpected kind");
}

SubTreeNode::SubTreeNode(std::string id, std::map<std::string, std::string> remap, bool autoremap,
                         std::unique_ptr<Node> body)
    : Node(nodes(std::move(body))), id_(std::move(id)), remap_(std::move(remap)) {
  blackboard_.autoremap = autoremap;
  for (const auto& [port, value] : remap_) {
    if (port.empty() || port[0] == '_') {
      throw NodeSpecError(port, "the SubTree port " + quoted(port) +
                                    " is not a port name (`_autoremap` is the only attribute "
                                    "with `_`)");
    }
    const std::string key = blackboard_reference(value, port);
    if (key.empty()) {
      blackboard_.entries[port] = BlackboardValue::text(value);
    } else {
      blackboard_.remapped[port] = key;
    }
  }
}

namespace {
// Puts a SubTree's scope in the context while its child runs, and takes it away after.
struct ScopeGuard {
  ScopeGuard(TickContext& context, Blackboard& local)
      : context_(context), saved_(context.blackboard), scope_(local, context.blackboard) {
    context_.blackboard = &scope_;
  }
  ~ScopeGuard() { context_.blackboard = saved_; }
  TickContext& context_;
  BlackboardScope* saved_;
  BlackboardScope scope_;
};
}  // namespace

Status SubTreeNode::on_tick(TickContext& context) {
  const ScopeGuard guard(context, blackboard_);
  Node& child = *children_[0];
  const Status status = child.tick(context);
  if (status == Status::kRunning) return status;
  if (status == Status::kFailure) reason_ = child.failure_reason();
  halt_children(context);
  return status;
}

void SubTreeNode::on_halt(TickContext& context) {
  const ScopeGuard guard(context, blackboard_);
  halt_children(context);
}

bool check_preconditions(Node& node, TickContext& context, Status* answer, bool* skipped,
                         std::string* reason) {
  const NodeScripts* scripts = node.scripts().get();
  if (scripts == nullptr) return false;
  const bool running = node.status() == Status::kRunning;
  for (const char* attribute : {"_failureIf", "_successIf", "_skipIf", "_while"}) {
    const Script* script = scripts->find(attribute);
    if (script == nullptr) continue;
    const bool is_while = std::string(attribute) == "_while";
    if (running) {
      // Only `_while` is checked again while the node runs: false halts it.
      if (is_while && !script_holds(node, *script, attribute, context)) {
        node.halt(context);
        *skipped = true;
        return true;
      }
      continue;
    }
    const bool holds = script_holds(node, *script, attribute, context);
    if (holds && std::string(attribute) == "_failureIf") {
      *answer = Status::kFailure;
      *reason = "_failureIf holds: " + script->text();
      return true;
    }
    if (holds && std::string(attribute) == "_successIf") {
      *answer = Status::kSuccess;
      return true;
    }
    if ((holds && std::string(attribute) == "_skipIf") || (!holds && is_while)) {
      *skipped = true;
      return true;
    }
  }
  return false;
}

void run_postconditions(const Node& node, Status status, TickContext& context) {
  const NodeScripts* scripts = node.scripts().get();
  if (scripts == nullptr) return;
  const char* first = status == Status::kSuccess ? "_onSuccess" : "_onFailure";
  for (const char* attribute : {first, "_post"}) {
    if (const Script* script = scripts->find(attribute)) {
      script_run(node, *script, attribute, context);
    }
  }
}

void run_halted_script(const Node& node, TickContext& context) {
  const NodeScripts* scripts = node.scripts().get();
  if (scripts == nullptr) return;
  if (const Script* script = scripts->find("_onHalted")) {
    script_run(node, *script, "_onHalted", context);
  }
}

// Replaces each `{key}` parameter by the value it reads, checked against the port's type.
ActionParams ActionNode::resolve(TickContext& context) const {
  ActionParams out;
  for (const auto& [key, value] : params_.values()) {
    const std::string reference = blackboard_reference(value, key);
    if (reference.empty()) {
      out.set(key, value);
      continue;
    }
    const std::string port = "action " + quoted(action_) + ": the port " + quoted(key);
    const BlackboardValue* found = scope_of(*this, context).find(reference);
    if (found == nullptr) {
      blackboard_error(
          *this, port + " reads the blackboard key " + quoted(reference) + ", which is not set");
    }
    const std::string text = found->to_text();
    const PortSpec* spec = nullptr;
    if (ports_) {
      for (const PortSpec& candidate : *ports_) {
        if (candidate.key == key) spec = &candidate;
      }
    }
    if (spec != nullptr) {
      const bool numeric = spec->type == PortType::kSeconds || spec->type == PortType::kAngle ||
                           spec->type == PortType::kNumber || spec->type == PortType::kSeed;
      const BlackboardValue::Type type = found->type();
      if (spec->type != PortType::kText && (type == BlackboardValue::Type::kBool ||
                                            (type == BlackboardValue::Type::kNumber && !numeric))) {
        blackboard_error(*this, port + " (" + port_type_name(spec->type) +
                                    ") reads the blackboard key " + quoted(reference) +
                                    ", which holds " + found->describe() + ", not " +
                                    (numeric ? "a number" : "a name"));
      }
      const std::string problem =
          check_port_value(*spec, text, context.action.scene.get(), context.action.agent);
      if (!problem.empty()) {
        blackboard_error(*this, port + " reads the blackboard key " + quoted(reference) + " (" +
                                    found->describe() + "): " + problem);
      }
    }
    out.set(key, text);
  }
  return out;
}

}  // namespace selfsim::bt
