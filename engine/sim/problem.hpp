// The problem: scene, action types, goals and settings in; a ready simulator (or search) out.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dsl/ast.hpp"
#include "engine/action/action.hpp"
#include "engine/action/registry.hpp"
#include "engine/action/services.hpp"
#include "engine/bt/tree.hpp"
#include "engine/bt/tree_io.hpp"
#include "engine/mind/mind.hpp"
#include "engine/model/scene.hpp"
#include "engine/sim/simulator.hpp"

namespace selfsim {

/// What the hypothetical robot is asked: a loaded scene, the action types it may use, the goals
/// to follow and the simulation's settings. The command line and library users build their
/// simulators the same way: `Problem::load`, then `load_goals` / `load_tree`, then `simulator()`.
class Problem {
 public:
  /// A problem on a loaded scene whose acting robot is `options.agent` (-1: the scene's root
  /// agent, else its first robot). Throws InputError, at the scene's `/agents`, when the scene
  /// has no robot. `registry` must outlive the problem.
  Problem(Scene scene, const ActionRegistry& registry, SimulatorOptions options = {},
          std::string scene_file = "");
  /// Loads the scene file (InputError with the place on any problem) as the constructor does;
  /// `load` says where its robots' packages are.
  static Problem load(const std::string& scene_file, const ActionRegistry& registry,
                      SimulatorOptions options = {}, const SceneLoadOptions& load = {});

  /// Follows goal set `name` of the goal file at `path` ("": the file's only set) and returns
  /// the place of the set's name. Throws InputError with the place for a bad file, a name the
  /// scene lacks, or a set not there (`option` is how the user chooses a set, for the message).
  SourcePlace load_goals(const std::string& path, const std::string& name = "",
                         const std::string& option = "--goals-name");
  /// Follows `goals` (their names are resolved against the scene: InputError at the name).
  void set_goals(std::vector<Goal> goals, std::string set_name = "");

  /// How trees are read for this problem: its registry, and names checked (and Condition
  /// clauses compiled) against its scene for its robot.
  bt::TreeReadOptions tree_options() const;
  /// Reads a tree file (.json or BehaviorTree.CPP .xml) for this problem.
  bt::Tree load_tree(const std::string& path) const;

  /// The services its simulators hand to actions (the motion planner: `services().provide(
  /// &planner)`); non-owning, so whoever provides one keeps it alive while simulators run.
  ActionServices& services() { return services_; }
  const ActionServices& services() const { return services_; }

  /// Starts every simulator from `root` instead of the scene's initial state: the robot's own
  /// mind as some story left it (e.g. an Observer's root() after replaying events with the robot
  /// as the scene's root agent), models of others and their false beliefs included. The world
  /// simulated is `root.believed()`, clock included, so plans start on the frame after it.
  /// Throws std::invalid_argument unless `root` is the acting robot's mind of this scene.
  void start_from(Mind root);
  /// The mind simulators start from, when start_from() gave one.
  const std::optional<Mind>& start() const { return start_; }

  /// A simulator at the start: the mind given to start_from(), else the robot's mind at the
  /// scene's depth believing the scene's initial state; following the goals (if any), with the
  /// problem's services.
  Simulator simulator() const;

  const Scene& scene() const { return scene_; }
  const SceneModel& model() const { return *scene_.model; }
  const ActionRegistry& registry() const { return *registry_; }
  const SimulatorOptions& options() const { return options_; }
  /// The acting robot's index in the scene.
  int agent() const { return options_.agent; }
  const std::vector<Goal>& goals() const { return goals_; }
  /// The goal set's name ("" when the goals were given without one).
  const std::string& goal_set_name() const { return goal_set_name_; }

 private:
  Scene scene_;
  const ActionRegistry* registry_;
  SimulatorOptions options_;
  std::string scene_file_;
  std::vector<Goal> goals_;
  std::string goal_set_name_;
  ActionServices services_;
  std::optional<Mind> start_;
};

/// The goal set named `name` in `file`, or its only one when `name` is empty. Throws InputError
/// naming the sets to choose from (several and none chosen, or not found) and `option`, how the
/// user chooses one.
const GoalSet& choose_goal_set(const GoalFile& file, const std::string& name,
                               const std::string& option = "--goals-name");

}  // namespace selfsim
