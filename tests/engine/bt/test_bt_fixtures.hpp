// Scripted fake actions, a tiny scene and a recording observer for the action and tree tests.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/action/action.hpp"
#include "engine/bt/tree.hpp"

namespace selfsim::testing {

/// Runs for `frames` ticks (0: done at start), then ends with `outcome` (success / failure).
class ScriptedAction : public ClonableAction<ScriptedAction> {
 public:
  static PortList ports() {
    return {optional_port("frames", PortType::kNumber, "ticks before it ends"),
            optional_port("outcome", PortType::kText, "success or failure"),
            optional_port("label", PortType::kText, "a name for the log")};
  }
  Applicability applicable(const ActionQuery&) const override { return Applicability::yes(); }
  void valid_parameters(const ActionQuery&, const ParameterVisitor& visit) const override {
    visit(ActionParams{{"frames", "1"}});
  }
  ActionResult start(ActionContext&, const ActionParams& params) override {
    frames_left_ = params.has("frames") ? static_cast<int>(params.number("frames").value()) : 1;
    succeed_ = !params.has("outcome") || params.text("outcome").value() == "success";
    ticks_ = 0;
    return frames_left_ == 0 ? end() : ActionResult::running();
  }
  ActionResult tick(ActionContext&) override {
    ++ticks_;
    return --frames_left_ <= 0 ? end() : ActionResult::running();
  }
  int ticks() const { return ticks_; }

 private:
  ActionResult end() const {
    return succeed_ ? ActionResult::success() : ActionResult::failure("scripted failure");
  }
  int frames_left_ = 0;
  int ticks_ = 0;
  bool succeed_ = true;
};

/// A toy grab: takes `object` into `hand` after 3 frames; refuses with both hands full.
class ToyGrab : public ClonableAction<ToyGrab> {
 public:
  static PortList ports() {
    return {port("object", PortType::kObject, "the object to take"),
            port("hand", PortType::kHand, "the hand to take it with")};
  }
  Applicability applicable(const ActionQuery& query) const override {
    for (int held : query.believed().agents[query.agent].held) {
      if (held < 0) return Applicability::yes();
    }
    return Applicability::no("both hands are full");
  }
  void valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const override {
    const SceneModel& scene = query.scene_model();
    const WorldState& world = query.believed();
    const std::vector<int>& held = world.agents[query.agent].held;
    const char* hands[] = {"left", "right"};
    for (std::size_t object = 0; object < scene.objects.size(); ++object) {
      if (world.objects[object].holder >= 0) continue;
      for (std::size_t hand = 0; hand < held.size(); ++hand) {
        if (held[hand] >= 0) continue;
        if (!visit(ActionParams{{"object", scene.objects[object].id}, {"hand", hands[hand]}})) {
          return;
        }
      }
    }
  }
  ActionResult start(ActionContext& context, const ActionParams& params) override {
    const Expected<int> object = params.object("object", context.scene_model());
    if (!object.ok()) return ActionResult::failure(object.error());
    frames_left_ = 3;
    return ActionResult::running();
  }
  ActionResult tick(ActionContext&) override {
    return --frames_left_ <= 0 ? ActionResult::success() : ActionResult::running();
  }
  std::vector<Expectation> expectations(const ActionQuery& query,
                                        const ActionParams& params) const override {
    const SceneModel& scene = query.scene_model();
    return {Expectation::held(params.object("object", scene).value(), query.agent,
                              params.hand("hand", scene, query.agent).value())};
  }

 private:
  int frames_left_ = 0;
};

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

}  // namespace selfsim::testing
