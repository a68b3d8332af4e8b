// The nodes that use the blackboard (Script, ScriptCondition, SetBlackboard, Precondition,
// Delay, Timeout, SubTree) and the pre/post-condition scripts every node may carry.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/bt/script.hpp"
#include "engine/bt/tree.hpp"

namespace selfsim::bt {

/// The attributes of the pre- and post-condition scripts, in the order BehaviorTree.CPP 4
/// checks them: `_failureIf`, `_successIf`, `_skipIf`, `_while` before the tick;
/// `_onSuccess` / `_onFailure`, then `_post`, after it finishes; `_onHalted` when halted.
const std::vector<std::string>& node_script_attributes();
/// True for one of node_script_attributes().
bool is_node_script_attribute(const std::string& attribute);

/// A node's pre- and post-condition scripts, by attribute (see node_script_attributes()).
struct NodeScripts {
  std::map<std::string, ScriptPtr> scripts;
  /// The script of `attribute`, or null.
  const Script* find(const std::string& attribute) const;
};

/// Thrown by the node makers below for a bad attribute: the attribute and what is wrong
/// (with the column within a script, if it is one). Readers place it.
struct NodeSpecError : std::runtime_error {
  NodeSpecError(std::string attribute_name, const std::string& message)
      : std::runtime_error(message), attribute(std::move(attribute_name)) {}
  std::string attribute;
};

/// A script attribute parsed: throws NodeSpecError naming `attribute` and the column.
ScriptPtr parse_script_attribute(const std::string& attribute, const std::string& text);

/// The node types of this file by name ("Script", ..., "SubTree"), as the formats write them.
const std::vector<std::string>& blackboard_node_names();

/// The scripts among a node's `attributes` (those of node_script_attributes()), parsed; null
/// when it has none. Throws NodeSpecError.
std::shared_ptr<const NodeScripts> read_node_scripts(
    const std::map<std::string, std::string>& attributes);

/// A PortNode for the type `name` (Script, ScriptCondition, SetBlackboard, Precondition,
/// Delay, Timeout), or null when `name` is none of them; `ports` are the node's attributes
/// (`name` and the scripts are left out). Throws NodeSpecError.
std::unique_ptr<Node> make_port_node(const std::string& name,
                                     std::map<std::string, std::string> ports,
                                     std::vector<std::unique_ptr<Node>> children);

/// The frames a duration in milliseconds lasts on a clock of `dt` seconds per frame: rounded
/// up, so a Delay never ends early (500 ms at 1/30 s: 15 frames; 10 ms: 1 frame).
std::int64_t frames_for_milliseconds(double milliseconds, double dt);

/// A node whose parameters are BehaviorTree.CPP ports given as text (literals or `{key}`):
/// Script (`code`), ScriptCondition (`code`), SetBlackboard (`value`, `output_key`),
/// Precondition (`if`, `else`; one child), Delay (`delay_msec`; one child), Timeout (`msec`;
/// one child).
class PortNode : public Node {
 public:
  /// Checks the ports for `kind` and parses its scripts; throws NodeSpecError.
  PortNode(NodeKind kind, std::map<std::string, std::string> ports,
           std::vector<std::unique_ptr<Node>> children);
  NodeKind kind() const override { return kind_; }
  std::unique_ptr<Node> clone() const override { return std::make_unique<PortNode>(*this); }
  /// The ports as written ("code" -> "x := 1").
  const std::map<std::string, std::string>& ports() const { return ports_; }

 protected:
  Status on_tick(TickContext& context) override;
  void on_reset() override {
    start_frame_ = -1;
    child_running_ = false;
  }

 private:
  std::int64_t duration_frames(TickContext& context, const std::string& port) const;
  NodeKind kind_;
  std::map<std::string, std::string> ports_;
  ScriptPtr script_;
  std::int64_t start_frame_ = -1;  // Delay and Timeout: the frame of the first tick of a run
  std::int64_t frames_ = 0;
  bool child_running_ = false;  // Precondition: the child runs, the condition is not re-checked
};

/// A SubTree: its child runs on a blackboard of its own, whose ports are remapped to the
/// parent's keys (`object="{target}"`, `{=}` for the same name), set to literals
/// (`object="cup"`), or, with `autoremap`, every key not starting with `_` is the parent's.
class SubTreeNode : public Node {
 public:
  /// `remap` is port: value as written; throws NodeSpecError for a port name that is not one.
  SubTreeNode(std::string id, std::map<std::string, std::string> remap, bool autoremap,
              std::unique_ptr<Node> body);
  NodeKind kind() const override { return NodeKind::kSubTree; }
  std::unique_ptr<Node> clone() const override { return std::make_unique<SubTreeNode>(*this); }
  /// The BehaviorTree ID of its body.
  const std::string& id() const { return id_; }
  const std::map<std::string, std::string>& remap() const { return remap_; }
  bool autoremap() const { return blackboard_.autoremap; }
  /// Its own blackboard (the literal ports, and what its body wrote there).
  const Blackboard& blackboard() const { return blackboard_; }

 protected:
  Status on_tick(TickContext& context) override;
  void on_halt(TickContext& context) override;

 private:
  std::string id_;
  std::map<std::string, std::string> remap_;
  Blackboard blackboard_;
};

/// Throws InputError at `node`'s place: a tree that reads a key nobody set, or a value of the
/// wrong type, is an error of its input, found when it runs.
[[noreturn]] void blackboard_error(const Node& node, const std::string& message);

/// The scope of a tick, or a blackboard error at `node` when there is none.
BlackboardScope& scope_of(const Node& node, TickContext& context);

/// An integer port of `node` read from the blackboard key `key`, within [min, max].
int blackboard_integer(const Node& node, TickContext& context, const std::string& port,
                       const std::string& key, int min, int max);

/// Before `node` ticks: its pre-conditions, as BehaviorTree.CPP checks them. Returns true when
/// they decide and the node is not ticked: `*skipped` (answered to the parent as success), or
/// `*answer` success or failure (with `*reason`).
bool check_preconditions(Node& node, TickContext& context, Status* answer, bool* skipped,
                         std::string* reason);
/// After `node` finished with `status`: `_onSuccess` or `_onFailure`, then `_post`.
void run_postconditions(const Node& node, Status status, TickContext& context);
/// When `node` is halted while running: `_onHalted`.
void run_halted_script(const Node& node, TickContext& context);

}  // namespace selfsim::bt
