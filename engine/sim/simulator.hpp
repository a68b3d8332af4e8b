// The hypothetical robot: a copy of the robot's whole mind running a tree on a virtual clock.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/action/action.hpp"
#include "engine/bt/tree.hpp"
#include "engine/goals/tracker.hpp"
#include "engine/mind/mind.hpp"
#include "engine/model/scene.hpp"
#include "engine/sim/listener.hpp"

namespace selfsim {

/// Settings of a simulation.
struct SimulatorOptions {
  int agent = -1;          ///< the acting robot; -1: the root mind's owner
  std::uint64_t seed = 1;  ///< mixed with the frame into each action's ActionContext::seed
  std::int64_t max_frames = 30 * 600;  ///< run_until_idle's default limit (frames)
};

/// How run_until_idle ended.
enum class RunStatus {
  kSucceeded,      ///< the tree succeeded
  kFailed,         ///< the tree failed (see Simulator::failure_reason)
  kFrameLimit,     ///< still running at the frame limit
  kStoppedByHook,  ///< a frame hook asked to stop
  kNoTree,         ///< nothing to run
  kWorkLimit,      ///< a tick passed bt::kMaxTickWork: the tree failed (Tree::over_work_limit)
};

/// "succeeded", "failed", "frame_limit", "stopped_by_hook", "no_tree", "work_limit".
const char* run_status_name(RunStatus status);

/// The hypothetical robot (the paper's section 4.1): it starts from a copy of the robot's root
/// Mind (models of others included), cut off from sensors and motors, and runs a tree one frame
/// of 1/frame_rate seconds at a time, as fast as the CPU allows. Each step():
///   1. advances the clock and ticks the tree: the running action samples its motion and moves
///      the robot's body in the believed world (actions that end apply their expectations);
///   2. forward kinematics and gazes of the bodies in the believed world;
///   3. expectations: held objects follow their hands (apply_holding);
///   4. minds, top down: the root's models re-imagine their percepts (Mind::update_models),
///      and so does the robot itself when a goal or Condition asks what it sees;
///   5. goals: the GoalTracker observes this frame; then the listeners and frame hooks run.
/// Its whole state is a value: snapshot() and restore() are copies. What watches it from
/// outside (the action log, the trace, a search) attaches as a listener, outside that value.
class Simulator {
 public:
  /// A frame hook: runs after every step; return false to stop run_until_idle.
  using FrameHook = std::function<bool(const Simulator&)>;

  /// Everything that changes while simulating, as one value.
  struct Snapshot {
    Mind mind;
    bt::Tree tree;
    GoalTracker goals;
    bool goals_finished = false;
  };

  /// Starts from a copy of `root` (the robot's own mind), cut off from its sensors
  /// (Mind::stop_perceiving: the percepts of its last real frame are not the imagined ones).
  /// Throws std::invalid_argument when the acting agent is not a robot of the scene.
  Simulator(std::shared_ptr<const SceneModel> scene, Mind root, SimulatorOptions options = {});

  /// A simulator for a loaded scene: the robot `agent` (-1: the scene's root agent, else the
  /// first robot) with a fresh mind of the scene's depth believing the initial world.
  static Simulator from_scene(const Scene& scene, SimulatorOptions options = {});

  /// Runs `tree` from now on (a running tree is halted first). Conditions made without a scene
  /// are compiled against this one now (throws InputError for a name it does not have).
  void set_tree(bt::Tree tree);
  /// Runs one action from now on (a one-node tree); throws InputError for a bad name or params.
  void start_action(const ActionRegistry& registry, const std::string& action,
                    const ActionParams& params);
  /// Follows these goals on every frame from now on.
  void set_goals(GoalTracker goals);
  /// Ends the plan at the current frame: decides every goal still pending (GoalTracker::finish).
  void finish_goals();

  /// One frame (see the class comment): advance() then settle(). Returns the tree's status.
  bt::Status step();
  /// Phase 1 of a frame alone: advances the clock one frame and ticks the tree.
  bt::Status advance();
  /// Ticks the tree again in the current frame without advancing the clock: what a Sequence
  /// does when a child ends and the next starts on the same frame. A search that has just seen
  /// an action end (advance() returned) and sets the next action's tree uses it so that its
  /// frames are those of the Sequence it returns, frame for frame and seed for seed.
  bt::Status tick_in_frame();
  /// Phases 2-5 of the current frame: bodies, expectations, minds, goals, then listeners and
  /// hooks. Call it once per frame, after advance() (and any tick_in_frame()).
  void settle();
  /// Steps until the tree finishes, a hook stops it, or `max_frames` frames have run
  /// (-1: options.max_frames).
  RunStatus run_until_idle(std::int64_t max_frames = -1);
  /// True when there is no tree or it has finished.
  bool idle() const;

  Snapshot snapshot() const;
  void restore(const Snapshot& snapshot);

  /// The services actions ask for through their context (the motion planner): non-owning
  /// pointers the caller keeps alive, not part of snapshots, so each branch can have its own.
  ActionServices& services() { return services_; }
  const ActionServices& services() const { return services_; }
  /// The current state as actions' query side sees it (applicability, parameters, expectations).
  ActionQuery action_query() const {
    return ActionQuery{scene_, agent_, &world(), dt_, &services_};
  }

  /// Adds a hook run after every frame (not part of snapshots).
  void add_frame_hook(FrameHook hook);
  /// Attaches a listener (not owned, not part of snapshots; it must outlive the runs it hears).
  void add_listener(SimulationListener* listener);
  /// Detaches a listener attached before.
  void remove_listener(SimulationListener* listener);

  const SceneModel& scene() const { return *scene_; }
  const std::shared_ptr<const SceneModel>& scene_ptr() const { return scene_; }
  int agent() const { return agent_; }
  /// The root mind (the hypothetical robot's own).
  const Mind& mind() const { return state_.mind; }
  /// The world as the hypothetical robot believes it: the only world it has.
  const WorldState& world() const { return state_.mind.believed(); }
  const GoalTracker& goals() const { return state_.goals; }
  /// Whether finish_goals() has decided every goal.
  bool goals_finished() const { return state_.goals_finished; }
  const bt::Tree& tree() const { return state_.tree; }
  std::int64_t frame() const { return world().frame; }
  double dt() const { return dt_; }
  double time() const { return static_cast<double>(frame()) * dt_; }
  /// Why the tree failed, after it did.
  std::string failure_reason() const { return state_.tree.failure_reason(); }

 private:
  /// Turns on the robot's imagined own sight when its goals or conditions ask what it sees.
  void refresh_own_sight();
  std::shared_ptr<const SceneModel> scene_;
  SimulatorOptions options_;
  int agent_ = -1;
  double dt_ = 1.0 / 30;
  Snapshot state_;
  /// A tick's context for the tree: the acting body in the believed world, the clock.
  bt::TickContext tick_context(WorldState& world, std::uint64_t seed);
  std::vector<FrameHook> hooks_;
  std::vector<SimulationListener*> listeners_;
  ActionServices services_;
  bool stop_requested_ = false;
};

}  // namespace selfsim
