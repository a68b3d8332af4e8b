// The hypothetical robot's frame loop, its action timeline, and snapshots as values.
#include "engine/sim/simulator.hpp"

#include <stdexcept>

#include "engine/model/bodies.hpp"
#include "engine/model/seeds.hpp"

namespace selfsim {

namespace {

// Condition nodes answered on the hypothetical robot's own mind, clauses compiled once.
class MindConditions : public bt::ConditionEvaluator {
 public:
  MindConditions(const SceneModel& scene, const Mind& mind, int agent,
                 std::map<std::string, CompiledClausePtr>& compiled)
      : scene_(scene), mind_(mind), agent_(agent), compiled_(compiled) {}

  bool holds(const bt::ConditionNode& condition, const bt::TickContext& context) override {
    (void)context;
    auto found = compiled_.find(condition.clause());
    if (found == compiled_.end()) {
      found =
          compiled_.emplace(condition.clause(), compile_clause(condition.parsed(), scene_, agent_))
              .first;
    }
    return selfsim::holds(*found->second, scene_, mind_);
  }

 private:
  const SceneModel& scene_;
  const Mind& mind_;
  int agent_;
  std::map<std::string, CompiledClausePtr>& compiled_;
};

// Writes each action's start and end into the simulator's timeline.
class Timeline : public bt::ActionObserver {
 public:
  explicit Timeline(std::vector<ActionRecord>& records) : records_(records) {}

  void action_started(const bt::ActionNode& node, const ActionContext& context) override {
    ActionRecord record;
    record.action = node.action();
    record.params = node.params();
    record.start_frame = context.frame();
    record.start_s = context.time();
    records_.push_back(std::move(record));
  }
  void action_ended(const bt::ActionNode& node, const ActionResult& result,
                    const ActionContext& context) override {
    close(node, context,
          result.status == ActionStatus::kSuccess ? ActionRecord::Outcome::kSuccess
                                                  : ActionRecord::Outcome::kFailure,
          result.reason);
  }
  void action_halted(const bt::ActionNode& node, const ActionContext& context) override {
    close(node, context, ActionRecord::Outcome::kHalted, "halted");
  }

 private:
  void close(const bt::ActionNode& node, const ActionContext& context,
             ActionRecord::Outcome outcome, const std::string& reason) {
    for (auto record = records_.rbegin(); record != records_.rend(); ++record) {
      if (record->end_frame >= 0 || record->action != node.action() ||
          record->params != node.params()) {
        continue;
      }
      record->end_frame = context.frame();
      record->end_s = context.time();
      record->outcome = outcome;
      record->reason = reason;
      return;
    }
  }
  std::vector<ActionRecord>& records_;
};

// A well-spread seed for each frame from the simulation's seed.
std::uint64_t mix(std::uint64_t seed, std::int64_t frame) {
  return splitmix64(seed + kSplitMix64Increment * static_cast<std::uint64_t>(frame));
}

bool finished(bt::Status status) {
  return status == bt::Status::kSuccess || status == bt::Status::kFailure;
}

}  // namespace

const char* outcome_name(ActionRecord::Outcome outcome) {
  switch (outcome) {
    case ActionRecord::Outcome::kRunning:
      return "running";
    case ActionRecord::Outcome::kSuccess:
      return "success";
    case ActionRecord::Outcome::kFailure:
      return "failure";
    case ActionRecord::Outcome::kHalted:
      return "halted";
  }
  return "?";
}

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
  }
  return "?";
}

Simulator::Simulator(std::shared_ptr<const SceneModel> scene, Mind root, SimulatorOptions options)
    : scene_(std::move(scene)),
      options_(options),
      compiled_(std::make_shared<std::map<std::string, CompiledClausePtr>>()) {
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

void Simulator::set_tree(bt::Tree tree) {
  if (!state_.tree.empty() && state_.tree.status() == bt::Status::kRunning) {
    WorldState& world = state_.mind.believed_for_writing();
    bt::TickContext context;
    context.action.scene = scene_;
    context.action.agent = agent_;
    context.action.world = &world;
    context.action.dt = dt_;
    Timeline timeline(state_.actions);
    context.observer = &timeline;
    state_.tree.halt(context);
  }
  state_.tree = std::move(tree);
}

void Simulator::start_action(const ActionRegistry& registry, const std::string& action,
                             const ActionParams& params) {
  set_tree(bt::Tree(action, bt::action(registry, action, params)));
}

void Simulator::set_goals(GoalTracker goals) {
  state_.goals = std::move(goals);
  state_.goals_finished = false;
}

void Simulator::finish_goals() {
  if (state_.goals_finished) return;
  state_.goals.finish(frame());
  state_.goals_finished = true;
}

bt::Status Simulator::step() {
  WorldState& world = state_.mind.believed_for_writing();
  ++world.frame;
  // 1. The tree: the running action samples its motion for this frame.
  bt::Status status = state_.tree.status();
  if (!state_.tree.empty() && !finished(status)) {
    bt::TickContext context;
    context.action.scene = scene_;
    context.action.agent = agent_;
    context.action.world = &world;
    context.action.dt = dt_;
    context.action.seed = mix(options_.seed, world.frame);
    MindConditions conditions(*scene_, state_.mind, agent_, *compiled_);
    Timeline timeline(state_.actions);
    context.conditions = &conditions;
    context.observer = &timeline;
    status = state_.tree.tick(context);
  }
  // 2. Bodies: link poses follow from the joints on demand; gazes turn to their targets.
  update_gazes(*scene_, world);
  // 3. Expectations: held objects follow their hands.
  apply_holding(*scene_, world);
  // 4. Minds, top down, re-imagined from this mind's world (no sensors).
  state_.mind.update_models(*scene_);
  // 5. Goals on this frame.
  if (!state_.goals_finished) state_.goals.observe(*scene_, state_.mind, world.frame);
  if (options_.record_trace) state_.trace.push_back(frame_json());
  for (const FrameHook& hook : hooks_) {
    if (!hook(*this)) stop_requested_ = true;
  }
  return status;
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
  return state_.tree.status() == bt::Status::kSuccess ? RunStatus::kSucceeded : RunStatus::kFailed;
}

bool Simulator::idle() const { return state_.tree.empty() || finished(state_.tree.status()); }

Simulator::Snapshot Simulator::snapshot() const { return state_; }

void Simulator::restore(const Snapshot& snapshot) { state_ = snapshot; }

void Simulator::add_frame_hook(FrameHook hook) { hooks_.push_back(std::move(hook)); }

}  // namespace selfsim
