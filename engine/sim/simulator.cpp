// The hypothetical robot's frame loop, its action timeline, and snapshots as values.
#include "engine/sim/simulator.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/goals/evaluate.hpp"
#include "engine/model/bodies.hpp"
#include "engine/model/seeds.hpp"

namespace selfsim {

namespace {

// Condition nodes answered on the hypothetical robot's own mind, by the clause each node keeps
// compiled (set_tree compiles those made without a scene).
class MindConditions : public bt::ConditionEvaluator {
 public:
  MindConditions(const SceneModel& scene, const Mind& mind) : scene_(scene), mind_(mind) {}

  bool holds(const bt::ConditionNode& condition, const bt::TickContext& context) override {
    (void)context;
    return selfsim::holds(*condition.compiled(), scene_, mind_);
  }

 private:
  const SceneModel& scene_;
  const Mind& mind_;
};

// Tells the simulator's listeners what the tree's action nodes do.
class ListenerRelay : public bt::ActionObserver {
 public:
  ListenerRelay(const Simulator& simulator, const std::vector<SimulationListener*>& listeners)
      : simulator_(simulator), listeners_(listeners) {}

  void action_started(const bt::ActionNode& node, const ActionContext& context) override {
    (void)context;
    for (SimulationListener* listener : listeners_) listener->action_started(simulator_, node);
  }
  void action_ended(const bt::ActionNode& node, const ActionResult& result,
                    const ActionContext& context) override {
    (void)context;
    for (SimulationListener* listener : listeners_) {
      listener->action_ended(simulator_, node, result);
    }
  }
  void action_halted(const bt::ActionNode& node, const ActionContext& context) override {
    (void)context;
    for (SimulationListener* listener : listeners_) listener->action_halted(simulator_, node);
  }

 private:
  const Simulator& simulator_;
  const std::vector<SimulationListener*>& listeners_;
};

// A well-spread seed for each frame from the simulation's seed.
std::uint64_t mix(std::uint64_t seed, std::int64_t frame) {
  return splitmix64(seed + kSplitMix64Increment * static_cast<std::uint64_t>(frame));
}

}  // namespace

const char* run_status_name(RunStatus status) {
  switch (status) {
    case RunStatus::kSucceeded:
      return "succeeded";
    case RunStatus::kFailed:
      return "failed";
    case RunStatus::kFrameLimit:
      return "frame_limit";
    case RunStatus::kStoppedByHook:
      return "stopped_by_hook";
    case RunStatus::kNoTree:
      return "no_tree";
    case RunStatus::kWorkLimit:
      return "work_limit";
  }
  return "?";
}

Simulator::Simulator(std::shared_ptr<const SceneModel> scene, Mind root, SimulatorOptions options)
    : scene_(std::move(scene)), options_(options) {
  if (!scene_) throw std::invalid_argument("Simulator: no scene");
  if (!(scene_->frame_rate > 0)) {
    throw std::invalid_argument("Simulator: frame rate must be positive, got " +
                                std::to_string(scene_->frame_rate));
  }
  dt_ = 1.0 / scene_->frame_rate;
  agent_ = options_.agent >= 0 ? options_.agent : root.owner();
  if (agent_ < 0 || agent_ >= static_cast<int>(scene_->agents.size())) {
    throw std::invalid_argument("Simulator: the acting agent " + std::to_string(agent_) +
                                " is not an agent of the scene");
  }
  state_.mind = std::move(root);
  // A mind handed over from the observer (or the real robot) saw its last frame; the
  // hypothetical robot sees nothing of its imagined future, exactly as a fresh mind.
  state_.mind.stop_perceiving();
}

Simulator Simulator::from_scene(const Scene& scene, SimulatorOptions options) {
  const SceneModel& model = *scene.model;
  int agent = options.agent >= 0 ? options.agent : model.root_agent;
  for (int i = 0; agent < 0 && i < static_cast<int>(model.agents.size()); ++i) {
    if (model.agents[i].kind == AgentModel::Kind::kRobot) agent = i;
  }
  if (agent < 0) throw std::invalid_argument("Simulator: the scene has no robot");
  options.agent = agent;
  return Simulator(scene.model, Mind(model, agent, scene.initial, model.mind_depth), options);
}

bt::TickContext Simulator::tick_context(WorldState& world, std::uint64_t seed) {
  bt::TickContext context;
  context.action.scene = scene_;
  context.action.agent = agent_;
  context.action.world = &world;
  context.action.dt = dt_;
  context.action.seed = seed;
  context.action.services = &services_;
  return context;
}

void Simulator::set_tree(bt::Tree tree) {
  tree.compile_conditions(*scene_, agent_);
  if (!state_.tree.empty() && state_.tree.status() == bt::Status::kRunning) {
    bt::TickContext context = tick_context(state_.mind.believed_for_writing(), 0);
    ListenerRelay relay(*this, listeners_);
    context.observer = &relay;
    state_.tree.halt(context);
  }
  state_.tree = std::move(tree);
  refresh_own_sight();
}

void Simulator::start_action(const ActionRegistry& registry, const std::string& action,
                             const ActionParams& params) {
  set_tree(bt::Tree(action, bt::action(registry, action, params)));
}

void Simulator::set_goals(GoalTracker goals) {
  state_.goals = std::move(goals);
  state_.goals_finished = false;
  refresh_own_sight();
}

namespace {

bool conditions_ask_own_sight(const bt::Node& node, const SceneModel& scene, int agent) {
  if (node.kind() == bt::NodeKind::kCondition) {
    const auto& condition = static_cast<const bt::ConditionNode&>(node);
    if (condition.compiled() && asks_own_sight(*condition.compiled(), scene, agent)) return true;
  }
  for (const std::unique_ptr<bt::Node>& child : node.children()) {
    if (conditions_ask_own_sight(*child, scene, agent)) return true;
  }
  return false;
}

}  // namespace

void Simulator::refresh_own_sight() {
  bool asks = !state_.tree.empty() && conditions_ask_own_sight(state_.tree.root(), *scene_, agent_);
  for (const GoalProgress& goal : state_.goals.goals()) {
    asks = asks || asks_own_sight(*goal.clause, *scene_, agent_);
  }
  state_.mind.imagine_own_sight(asks);
}

void Simulator::finish_goals() {
  if (state_.goals_finished) return;
  state_.goals.finish(frame());
  state_.goals_finished = true;
}

bt::Status Simulator::step() {
  const bt::Status status = advance();
  settle();
  return status;
}

bt::Status Simulator::advance() {
  ++state_.mind.believed_for_writing().frame;
  return tick_in_frame();
}

bt::Status Simulator::tick_in_frame() {
  // 1. The tree: the running action samples its motion for this frame.
  bt::Status status = state_.tree.status();
  if (!state_.tree.empty() && !finished(status)) {
    WorldState& world = state_.mind.believed_for_writing();
    bt::TickContext context = tick_context(world, mix(options_.seed, world.frame));
    MindConditions conditions(*scene_, state_.mind);
    ListenerRelay relay(*this, listeners_);
    context.conditions = &conditions;
    context.observer = &relay;
    status = state_.tree.tick(context);
  }
  return status;
}

void Simulator::settle() {
  WorldState& world = state_.mind.believed_for_writing();
  // 2. Bodies: link poses follow from the joints on demand; gazes turn to their targets.
  update_gazes(*scene_, world);
  // 3. Expectations: held objects follow their hands.
  apply_holding(*scene_, world);
  // 4. Minds, top down, re-imagined from this mind's world (no sensors).
  state_.mind.update_models(*scene_);
  // 5. Goals on this frame.
  if (!state_.goals_finished) state_.goals.observe(*scene_, state_.mind, world.frame);
  for (SimulationListener* listener : listeners_) {
    if (!listener->frame_done(*this)) stop_requested_ = true;
  }
  for (const FrameHook& hook : hooks_) {
    if (!hook(*this)) stop_requested_ = true;
  }
}

RunStatus Simulator::run_until_idle(std::int64_t max_frames) {
  if (state_.tree.empty()) return RunStatus::kNoTree;
  const std::int64_t limit = max_frames >= 0 ? max_frames : options_.max_frames;
  stop_requested_ = false;
  for (std::int64_t i = 0; i < limit && !idle(); ++i) {
    step();
    if (stop_requested_) {
      stop_requested_ = false;
      if (!idle()) return RunStatus::kStoppedByHook;
    }
  }
  if (!idle()) return RunStatus::kFrameLimit;
  if (state_.tree.over_work_limit()) return RunStatus::kWorkLimit;
  return state_.tree.status() == bt::Status::kSuccess ? RunStatus::kSucceeded : RunStatus::kFailed;
}

bool Simulator::idle() const { return state_.tree.empty() || finished(state_.tree.status()); }

Simulator::Snapshot Simulator::snapshot() const { return state_; }

void Simulator::restore(const Snapshot& snapshot) { state_ = snapshot; }

void Simulator::add_frame_hook(FrameHook hook) { hooks_.push_back(std::move(hook)); }

void Simulator::add_listener(SimulationListener* listener) {
  if (listener == nullptr) throw std::invalid_argument("Simulator::add_listener: null listener");
  listeners_.push_back(listener);
}

void Simulator::remove_listener(SimulationListener* listener) {
  listeners_.erase(std::remove(listeners_.begin(), listeners_.end(), listener), listeners_.end());
}

}  // namespace selfsim
