// Scripted fake actions, a tiny scene and a recording observer for the action and tree tests.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dsl/diagnostics.hpp"
#include "engine/action/action.hpp"
#include "engine/bt/tree.hpp"
#include "engine/bt/tree_io.hpp"
#include "tests/engine/test_actions.hpp"

namespace selfsim::testing {

/// A scene with one human ("human", two hands) and two objects ("cylinder", "football").
inline std::shared_ptr<const SceneModel> toy_scene() {
  auto scene = std::make_shared<SceneModel>();
  scene->name = "toy";
  ObjectModel cylinder;
  cylinder.id = "cylinder";
  cylinder.shape = Shape::cylinder(0.04, 0.2);
  ObjectModel football = cylinder;
  football.id = "football";
  scene->objects = {cylinder, football};
  AgentModel human;
  human.name = "human";
  scene->agents = {human};
  Region goal;
  goal.name = "robot_goal";
  scene->regions = {goal};
  return scene;
}

/// The toy scene's world: nothing held.
inline WorldState toy_world() {
  WorldState world;
  world.objects.resize(2);
  AgentState agent;
  agent.held = {-1, -1};
  world.agents = {agent};
  return world;
}

/// A registry with the scripted actions, each added by one line.
inline ActionRegistry toy_registry() {
  ActionRegistry registry;
  registry.add<ScriptedAction>("scripted");
  registry.add<ToyGrab>("grab");
  return registry;
}

/// The toy registry, made once for a test program.
inline const ActionRegistry& toy_actions() {
  static const ActionRegistry instance = toy_registry();
  return instance;
}

/// Tree read options that resolve actions in the toy registry.
inline bt::TreeReadOptions toy_read_options() {
  bt::TreeReadOptions read;
  read.registry = &toy_actions();
  return read;
}

/// Records what happened to action nodes, as "start a", "end a success", "halt a".
class RecordingObserver : public bt::ActionObserver {
 public:
  void action_started(const bt::ActionNode& node, const ActionContext&) override {
    log.push_back("start " + label(node));
  }
  void action_ended(const bt::ActionNode& node, const ActionResult& result,
                    const ActionContext&) override {
    log.push_back("end " + label(node) + " " + status_name(result.status));
  }
  void action_halted(const bt::ActionNode& node, const ActionContext&) override {
    log.push_back("halt " + label(node));
  }
  std::vector<std::string> log;

 private:
  static std::string label(const bt::ActionNode& node) {
    return node.params().has("label") ? node.params().text("label").value() : node.action();
  }
};

/// Conditions answered from a table of clause text to truth (unknown clauses are false).
class TableConditions : public bt::ConditionEvaluator {
 public:
  bool holds(const bt::ConditionNode& condition, const bt::TickContext&) override {
    ++evaluations;
    const auto found = truth.find(condition.clause());
    return found != truth.end() && found->second;
  }
  std::map<std::string, bool> truth;
  int evaluations = 0;
};

/// Everything a tree test needs to tick: scene, world, evaluator, observer, context.
struct TreeBench {
  std::shared_ptr<const SceneModel> scene = toy_scene();
  WorldState world = toy_world();
  TableConditions conditions;
  RecordingObserver observer;
  bt::TickContext context;

  TreeBench() {
    context.action.scene = scene;
    context.action.agent = 0;
    context.action.world = &world;
    context.conditions = &conditions;
    context.observer = &observer;
  }
  TreeBench(const TreeBench&) = delete;

  /// Ticks once and advances the frame, as the simulator does.
  bt::Status tick(bt::Tree& tree) {
    const bt::Status status = tree.tick(context);
    ++world.frame;
    return status;
  }
};

/// A BehaviorTree.CPP 4 file whose main tree `t` is `body`, with `rest` (more trees, a model)
/// after it: line 3 is the body's first line.
inline std::string v4_file(const std::string& body, const std::string& rest = "") {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"t\">\n<BehaviorTree ID=\"t\">\n" + body +
         "\n</BehaviorTree>\n" + rest + "</root>";
}

/// The first line of the InputError that `read` throws (FILE:LINE:COL: error: ..., without the
/// source line and caret under it), or "(no error)".
template <typename Read>
std::string error_line(Read&& read) {
  try {
    read();
  } catch (const InputError& error) {
    const std::string text = error.what();
    return text.substr(0, text.find('\n'));
  }
  return "(no error)";
}

}  // namespace selfsim::testing
