// The JSON tree format: writing every node kind, reading it back with placed errors.
#include "engine/bt/tree_json.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <set>

#include "dsl/diagnostics.hpp"
#include "dsl/input_file.hpp"
#include "dsl/names.hpp"
#include "engine/bt/tree_blackboard.hpp"
#include "engine/bt/tree_flow.hpp"
#include "engine/model/json_input.hpp"

namespace selfsim::bt {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

ordered_json node_to_json(const Node& node) {
  ordered_json out;
  out["type"] = kind_name(node.kind());
  if (!node.name().empty()) out["name"] = node.name();
  switch (node.kind()) {
    case NodeKind::kParallel: {
      const auto& parallel = static_cast<const Parallel&>(node);
      out["success_threshold"] = parallel.success_threshold();
      out["failure_threshold"] = parallel.failure_threshold();
      break;
    }
    case NodeKind::kRetry: {
      const auto& retry = static_cast<const Retry&>(node);
      if (retry.count_key().empty()) {
        out["attempts"] = retry.attempts();
      } else {
        out["attempts"] = "{" + retry.count_key() + "}";
      }
      break;
    }
    case NodeKind::kRepeat: {
      const auto& repeat = static_cast<const Repeat&>(node);
      if (repeat.count_key().empty()) {
        out["cycles"] = repeat.cycles();
      } else {
        out["cycles"] = "{" + repeat.count_key() + "}";
      }
      break;
    }
    case NodeKind::kScript:
    case NodeKind::kScriptCondition:
    case NodeKind::kSetBlackboard:
    case NodeKind::kPrecondition:
    case NodeKind::kDelay:
    case NodeKind::kTimeout:
      for (const auto& [port, text] : static_cast<const PortNode&>(node).ports()) out[port] = text;
      break;
    case NodeKind::kSubTree: {
      const auto& subtree = static_cast<const SubTreeNode&>(node);
      out["id"] = subtree.id();
      if (subtree.autoremap()) out["autoremap"] = true;
      if (!subtree.remap().empty()) {
        ordered_json remap = ordered_json::object();
        for (const auto& [port, text] : subtree.remap()) remap[port] = text;
        out["remap"] = remap;
      }
      break;
    }
    case NodeKind::kCondition:
      out["clause"] = static_cast<const ConditionNode&>(node).clause();
      break;
    case NodeKind::kAction: {
      const auto& action = static_cast<const ActionNode&>(node);
      out["action"] = action.action();
      ordered_json params = ordered_json::object();
      for (const auto& [key, value] : action.params().values()) params[key] = value;
      out["params"] = params;
      break;
    }
    default:
      break;
  }
  if (node.scripts()) {
    for (const std::string& attribute : node_script_attributes()) {
      if (const Script* script = node.scripts()->find(attribute)) out[attribute] = script->text();
    }
  }
  if (has_one_child(node.kind())) {
    out["child"] = node_to_json(*node.children()[0]);
  } else if (has_children_list(node.kind())) {
    ordered_json children = ordered_json::array();
    for (const std::unique_ptr<Node>& child : node.children()) {
      children.push_back(node_to_json(*child));
    }
    out["children"] = children;
  }
  return out;
}

// Reads nodes, throwing InputError at the JSON pointer of the problem.
class Reader {
 public:
  Reader(const std::string& file, const TreeReadOptions& options)
      : file_(file), options_(options) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    SourcePlace place;
    place.file = file_;
    place.json_pointer = pointer;
    throw InputError(Diagnostic{place, message, ""});
  }

  // `scripts`: a node, which may carry pre/post-condition scripts (`_skipIf`, ...).
  void only_keys(const json& object, const std::string& pointer,
                 const std::vector<std::string>& allowed, const std::string& what,
                 bool scripts = true) const {
    for (const auto& item : object.items()) {
      if (std::find(allowed.begin(), allowed.end(), item.key()) != allowed.end()) continue;
      if (scripts && is_node_script_attribute(item.key())) continue;
      std::string list;
      for (const std::string& key : allowed) list += (list.empty() ? "" : ", ") + key;
      fail(pointer + "/" + item.key(), "unknown key " + quoted(item.key()) + " in " + what +
                                           " (allowed: " + list + ")" +
                                           did_you_mean(item.key(), allowed));
    }
  }

  const json& require(const json& object, const std::string& key, const std::string& pointer,
                      const std::string& what) const {
    const auto found = object.find(key);
    if (found == object.end()) fail(pointer, what + " needs the key " + quoted(key));
    return *found;
  }

  std::string string_at(const json& value, const std::string& pointer) const {
    if (!value.is_string()) fail(pointer, "expected a string, got " + describe(value));
    std::string text = value.get<std::string>();
    const std::string problem = check_tree_text(text);
    if (!problem.empty()) fail(pointer, problem);
    return text;
  }

  int int_at(const json& value, const std::string& pointer) const {
    if (!value.is_number_integer()) fail(pointer, "expected an integer, got " + describe(value));
    // get<int>() would wrap 4294967297 to 1: check the range first.
    const bool fits =
        value.is_number_unsigned()
            ? value.get<std::uint64_t>() <= std::uint64_t{INT_MAX}
            : value.get<std::int64_t>() >= INT_MIN && value.get<std::int64_t>() <= INT_MAX;
    if (!fits) fail(pointer, "the integer " + value.dump() + " is out of range");
    return value.get<int>();
  }

  static std::string describe(const json& value) {
    // Arrays and objects by their size: dump() recurses and a deep value would overflow.
    if ((value.is_array() || value.is_object()) && !value.empty()) {
      return std::string(value.type_name()) + " of " + std::to_string(value.size()) +
             (value.is_array() ? " items" : " keys");
    }
    std::string text = value.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return std::string(value.type_name()) + " " + text;
  }

  std::unique_ptr<Node> node(const json& value, const std::string& pointer) const {
    if (!value.is_object()) fail(pointer, "expected a node object, got " + describe(value));
    if (depth_ >= kMaxTreeDepth) {
      fail(pointer, "the tree is nested deeper than " + std::to_string(kMaxTreeDepth) + " nodes");
    }
    if (++nodes_ > kMaxTreeNodes) {
      fail(pointer, "the tree has more than " + std::to_string(kMaxTreeNodes) + " nodes");
    }
    const DepthGuard guard(depth_);
    const std::string type =
        string_at(require(value, "type", pointer, "a node"), pointer + "/type");
    std::unique_ptr<Node> made = make(type, value, pointer);
    if (value.contains("name")) made->set_name(string_at(value["name"], pointer + "/name"));
    std::map<std::string, std::string> scripts;
    for (const std::string& attribute : node_script_attributes()) {
      if (value.contains(attribute)) {
        scripts[attribute] = string_at(value[attribute], pointer + "/" + attribute);
      }
    }
    try {
      made->set_scripts(read_node_scripts(scripts));
    } catch (const NodeSpecError& error) {
      fail(pointer + "/" + error.attribute, error.what());
    }
    SourcePlace place;
    place.file = file_;
    place.json_pointer = pointer;
    made->set_place(place);
    return made;
  }

  // A count that is an integer, or a blackboard reference `"{key}"` (then `*key` is set).
  int count_at(const json& value, const std::string& pointer, std::string* key) const {
    if (value.is_string()) {
      *key = blackboard_reference(string_at(value, pointer));
      if (key->empty()) fail(pointer, "expected an integer or a \"{key}\", got " + describe(value));
      return 1;
    }
    return int_at(value, pointer);
  }

  // Port nodes (Script, ..., Timeout) and SubTrees.
  std::unique_ptr<Node> blackboard_node(const std::string& type, const json& value,
                                        const std::string& pointer) const {
    std::vector<std::unique_ptr<Node>> list;
    if (value.contains("child")) list.push_back(node(value["child"], pointer + "/child"));
    if (type == "SubTree") {
      only_keys(value, pointer, {"type", "name", "id", "autoremap", "remap", "child"}, "a SubTree");
      const std::string id = string_at(require(value, "id", pointer, "a SubTree"), pointer + "/id");
      if (list.empty()) fail(pointer, "a SubTree needs the key `child` (its BehaviorTree's root)");
      bool autoremap = false;
      if (value.contains("autoremap")) {
        if (!value["autoremap"].is_boolean()) {
          fail(pointer + "/autoremap",
               "expected true or false, got " + describe(value["autoremap"]));
        }
        autoremap = value["autoremap"].get<bool>();
      }
      std::map<std::string, std::string> remap;
      if (value.contains("remap")) {
        if (!value["remap"].is_object()) {
          fail(pointer + "/remap",
               "expected an object of port to value, got " + describe(value["remap"]));
        }
        for (const auto& item : value["remap"].items()) {
          remap[item.key()] = string_at(item.value(), pointer + "/remap/" + item.key());
        }
      }
      try {
        return std::make_unique<SubTreeNode>(id, remap, autoremap, std::move(list[0]));
      } catch (const NodeSpecError& error) {
        fail(pointer + "/remap/" + error.attribute, error.what());
      }
    }
    std::map<std::string, std::string> ports;
    for (const auto& item : value.items()) {
      const std::string& key = item.key();
      if (key == "type" || key == "name" || key == "child" || is_node_script_attribute(key)) {
        continue;
      }
      const json& port = item.value();
      if (!port.is_string() && !port.is_number()) {
        fail(pointer + "/" + key, "expected a string or a number, got " + describe(port));
      }
      ports[key] = port.is_string() ? string_at(port, pointer + "/" + key) : port.dump();
    }
    try {
      return make_port_node(type, ports, std::move(list));
    } catch (const NodeSpecError& error) {
      fail(pointer + (error.attribute.empty() ? "" : "/" + error.attribute), error.what());
    }
  }

  std::vector<std::unique_ptr<Node>> children(const json& value, const std::string& pointer,
                                              const std::string& type) const {
    const json& list = require(value, "children", pointer, "a " + type);
    if (!list.is_array()) {
      fail(pointer + "/children", "expected an array of nodes, got " + describe(list));
    }
    std::vector<std::unique_ptr<Node>> out;
    for (std::size_t i = 0; i < list.size(); ++i) {
      out.push_back(node(list[i], pointer + "/children/" + std::to_string(i)));
    }
    return out;
  }

  std::unique_ptr<Node> make(const std::string& type, const json& value,
                             const std::string& pointer) const {
    if (type == "Sequence" || type == "Fallback" || type == "ReactiveSequence") {
      only_keys(value, pointer, {"type", "name", "children"}, "a " + type);
      auto list = children(value, pointer, type);
      if (type == "Sequence") return std::make_unique<Sequence>(std::move(list));
      if (type == "Fallback") return std::make_unique<Fallback>(std::move(list));
      return std::make_unique<ReactiveSequence>(std::move(list));
    }
    if (type == "Parallel") {
      only_keys(value, pointer,
                {"type", "name", "children", "success_threshold", "failure_threshold"},
                "a Parallel");
      auto list = children(value, pointer, type);
      const int count = static_cast<int>(list.size());
      int thresholds[2] = {-1, 1};
      const char* keys[2] = {"success_threshold", "failure_threshold"};
      for (int i = 0; i < 2; ++i) {
        if (!value.contains(keys[i])) continue;
        const std::string at = pointer + "/" + keys[i];
        thresholds[i] = int_at(value[keys[i]], at);
        const int resolved = thresholds[i] < 0 ? count + thresholds[i] + 1 : thresholds[i];
        if (count > 0 && (resolved < 1 || resolved > count)) {
          fail(at, "threshold " + std::to_string(thresholds[i]) + " does not fit " +
                       std::to_string(count) + " children (use 1.." + std::to_string(count) +
                       ", or -1 for all)");
        }
      }
      return std::make_unique<Parallel>(std::move(list), thresholds[0], thresholds[1]);
    }
    if (type == "Inverter" || type == "Retry") {
      if (type == "Inverter") {
        only_keys(value, pointer, {"type", "name", "child"}, "an Inverter");
      } else {
        only_keys(value, pointer, {"type", "name", "child", "attempts"}, "a Retry");
      }
      std::unique_ptr<Node> child =
          node(require(value, "child", pointer, "a " + type), pointer + "/child");
      if (type == "Inverter") return std::make_unique<Inverter>(std::move(child));
      std::string key;
      const int attempts =
          count_at(require(value, "attempts", pointer, "a Retry"), pointer + "/attempts", &key);
      if (attempts < 1 || attempts > kMaxRetryAttempts) {
        fail(pointer + "/attempts", "attempts must be from 1 to " +
                                        std::to_string(kMaxRetryAttempts) + ", got " +
                                        std::to_string(attempts));
      }
      auto made = std::make_unique<Retry>(std::move(child), attempts);
      made->set_count_key(key);
      return made;
    }
    if (type == "SequenceWithMemory" || type == "ReactiveFallback" || type == "IfThenElse" ||
        type == "WhileDoElse") {
      only_keys(value, pointer, {"type", "name", "children"}, "a " + type);
      auto list = children(value, pointer, type);
      if (type == "SequenceWithMemory")
        return std::make_unique<SequenceWithMemory>(std::move(list));
      if (type == "ReactiveFallback") return std::make_unique<ReactiveFallback>(std::move(list));
      if (list.size() != 2 && list.size() != 3) {
        fail(pointer + "/children", "a " + type +
                                        " needs 2 or 3 children (condition, then, else), has " +
                                        std::to_string(list.size()));
      }
      return std::make_unique<IfThenElse>(std::move(list), type == "WhileDoElse");
    }
    if (type == "Repeat" || type == "KeepRunningUntilFailure") {
      if (type == "Repeat") {
        only_keys(value, pointer, {"type", "name", "child", "cycles"}, "a Repeat");
      } else {
        only_keys(value, pointer, {"type", "name", "child"}, "a KeepRunningUntilFailure");
      }
      std::unique_ptr<Node> child =
          node(require(value, "child", pointer, "a " + type), pointer + "/child");
      if (type == "KeepRunningUntilFailure") {
        return std::make_unique<KeepRunningUntilFailure>(std::move(child));
      }
      std::string key;
      const int cycles =
          count_at(require(value, "cycles", pointer, "a Repeat"), pointer + "/cycles", &key);
      if (cycles < -1 || cycles > kMaxRepeatCycles) {
        fail(pointer + "/cycles", "cycles must be -1 (for ever) or from 0 to " +
                                      std::to_string(kMaxRepeatCycles) + ", got " +
                                      std::to_string(cycles));
      }
      auto made = std::make_unique<Repeat>(std::move(child), cycles);
      made->set_count_key(key);
      return made;
    }
    if (type == "AlwaysSuccess" || type == "AlwaysFailure") {
      only_keys(value, pointer, {"type", "name"}, "an " + type);
      return std::make_unique<Constant>(type == "AlwaysSuccess");
    }
    if (type == "ForceSuccess" || type == "ForceFailure") {
      only_keys(value, pointer, {"type", "name", "child"}, "a " + type);
      std::unique_ptr<Node> child =
          node(require(value, "child", pointer, "a " + type), pointer + "/child");
      return std::make_unique<Force>(std::move(child), type == "ForceSuccess");
    }
    if (type == "Condition") {
      only_keys(value, pointer, {"type", "name", "clause"}, "a Condition");
      const std::string clause =
          string_at(require(value, "clause", pointer, "a Condition"), pointer + "/clause");
      std::string problem;
      std::unique_ptr<ConditionNode> made = make_condition_node(options_, clause, &problem);
      if (!made) fail(pointer + "/clause", problem);
      return made;
    }
    if (type == "Action") {
      only_keys(value, pointer, {"type", "name", "action", "params"}, "an Action");
      const std::string name =
          string_at(require(value, "action", pointer, "an Action"), pointer + "/action");
      ActionParams params;
      if (value.contains("params")) {
        const json& object = value["params"];
        if (!object.is_object()) {
          fail(pointer + "/params", "expected an object of parameters, got " + describe(object));
        }
        for (const auto& item : object.items()) {
          const json& param = item.value();
          if (param.is_string()) {
            params.set(item.key(), string_at(param, pointer + "/params/" + item.key()));
          } else if (param.is_number()) {
            params.set(item.key(), param.dump());
          } else {
            fail(pointer + "/params/" + item.key(),
                 "expected a string or a number, got " + describe(param));
          }
        }
      }
      std::string bad_key;
      const std::string problem = check_action_node(options_, name, params, &bad_key);
      if (!problem.empty()) {
        if (options_.registry->find(name) == nullptr) fail(pointer + "/action", problem);
        fail(pointer + "/params" + (bad_key.empty() ? "" : "/" + bad_key), problem);
      }
      return std::make_unique<ActionNode>(*options_.registry, name, params);
    }
    const auto& blackboard_nodes = blackboard_node_names();
    if (std::find(blackboard_nodes.begin(), blackboard_nodes.end(), type) !=
        blackboard_nodes.end()) {
      return blackboard_node(type, value, pointer);
    }
    std::vector<std::string> types = {
        "Sequence",           "Fallback",         "ReactiveSequence",
        "Parallel",           "Inverter",         "Retry",
        "Condition",          "Action",           "AlwaysSuccess",
        "AlwaysFailure",      "ForceSuccess",     "ForceFailure",
        "SequenceWithMemory", "ReactiveFallback", "IfThenElse",
        "WhileDoElse",        "Repeat",           "KeepRunningUntilFailure"};
    types.insert(types.end(), blackboard_nodes.begin(), blackboard_nodes.end());
    fail(pointer + "/type", unknown_name("node type", type) +
                                " (node types: Sequence, Fallback, ReactiveSequence, Parallel, "
                                "Inverter, Retry, Condition, Action, AlwaysSuccess, "
                                "AlwaysFailure, ForceSuccess, ForceFailure, SequenceWithMemory, "
                                "ReactiveFallback, IfThenElse, WhileDoElse, Repeat, "
                                "KeepRunningUntilFailure, Script, ScriptCondition, SetBlackboard, "
                                "Precondition, Delay, Timeout, SubTree)" +
                                did_you_mean(type, types));
  }

 private:
  struct DepthGuard {
    explicit DepthGuard(int& depth) : depth_(depth) { ++depth_; }
    ~DepthGuard() { --depth_; }
    int& depth_;
  };
  const std::string& file_;
  const TreeReadOptions& options_;
  mutable int depth_ = 0;
  mutable int nodes_ = 0;
};

}  // namespace

ordered_json tree_to_json(const Tree& tree) {
  ordered_json out;
  out["id"] = tree.id();
  out["root"] = tree.empty() ? ordered_json(nullptr) : node_to_json(tree.root());
  return out;
}

std::string save_tree_json(const Tree& tree) { return tree_to_json(tree).dump(2) + "\n"; }

Tree load_tree_json(const std::string& text, const std::string& file,
                    const TreeReadOptions& options) {
  require_utf8(text, file);
  const json document = parse_json_text(text, file);
  const Reader reader(file, options);
  if (!document.is_object()) reader.fail("", "expected a tree object {\"id\": ..., \"root\": ...}");
  reader.only_keys(document, "", {"id", "root"}, "a tree", false);
  std::string id = "main";
  if (document.contains("id")) id = reader.string_at(document["id"], "/id");
  // A BehaviorTree.CPP XML file names its trees by ID and needs one: the tree must save there.
  if (id.empty()) reader.fail("/id", "a tree id must not be empty");
  const json& root = reader.require(document, "root", "", "a tree");
  if (root.is_null()) return Tree(id, nullptr);
  return Tree(id, reader.node(root, "/root"));
}

}  // namespace selfsim::bt
