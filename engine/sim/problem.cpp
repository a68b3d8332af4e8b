// The problem: the scene's robot found, goals chosen and resolved, trees read, simulators made.
#include "engine/sim/problem.hpp"

#include <algorithm>
#include <stdexcept>

#include "dsl/diagnostics.hpp"
#include "dsl/names.hpp"
#include "dsl/parser.hpp"
#include "engine/goals/tracker.hpp"

namespace selfsim {

namespace {

// The acting robot: the one asked for, else the scene's root agent, else its first robot.
int acting_robot(const SceneModel& scene, int asked) {
  if (asked >= 0) return asked;
  if (scene.root_agent >= 0) return scene.root_agent;
  for (int i = 0; i < static_cast<int>(scene.agents.size()); ++i) {
    if (scene.agents[i].kind == AgentModel::Kind::kRobot) return i;
  }
  return -1;
}

}  // namespace

Problem::Problem(Scene scene, const ActionRegistry& registry, SimulatorOptions options,
                 std::string scene_file)
    : scene_(std::move(scene)),
      registry_(&registry),
      options_(options),
      scene_file_(std::move(scene_file)) {
  const SceneModel& model = *scene_.model;
  const bool has_robot =
      std::any_of(model.agents.begin(), model.agents.end(),
                  [](const AgentModel& agent) { return agent.kind == AgentModel::Kind::kRobot; });
  if (!has_robot) {
    SourcePlace place;
    place.file = scene_file_;
    place.json_pointer = "/agents";
    throw InputError({place, "the scene has no robot: there is nothing to simulate", ""});
  }
  options_.agent = acting_robot(model, options_.agent);
}

Problem Problem::load(const std::string& scene_file, const ActionRegistry& registry,
                      SimulatorOptions options, const SceneLoadOptions& load) {
  return Problem(load_scene(scene_file, load), registry, options, scene_file);
}

SourcePlace Problem::load_goals(const std::string& path, const std::string& name,
                                const std::string& option) {
  const GoalFile file = load_goal_file(path);
  resolve_names(file, name_table(model()));
  const GoalSet& set = choose_goal_set(file, name, option);
  goals_ = set.goals;
  goal_set_name_ = set.name;
  return set.place;
}

void Problem::set_goals(std::vector<Goal> goals, std::string set_name) {
  // Compiling checks every name now, at its place, rather than on the first frame.
  GoalTracker(model(), goals, agent());
  goals_ = std::move(goals);
  goal_set_name_ = std::move(set_name);
}

bt::TreeReadOptions Problem::tree_options() const {
  bt::TreeReadOptions read;
  read.registry = registry_;
  read.scene = &model();
  read.agent = agent();
  return read;
}

bt::Tree Problem::load_tree(const std::string& path) const {
  return bt::load_tree(path, tree_options());
}

void Problem::start_from(Mind root) {
  const SceneModel& scene = model();
  if (root.owner() != agent()) {
    throw std::invalid_argument("Problem::start_from: the mind is agent " +
                                std::to_string(root.owner()) + "'s, but the acting robot is " +
                                std::to_string(agent()));
  }
  const WorldState& world = root.believed();
  if (world.objects.size() != scene.objects.size() || world.agents.size() != scene.agents.size()) {
    throw std::invalid_argument(
        "Problem::start_from: the mind believes a world of " +
        std::to_string(world.objects.size()) + " objects and " +
        std::to_string(world.agents.size()) + " agents, but the scene has " +
        std::to_string(scene.objects.size()) + " and " + std::to_string(scene.agents.size()));
  }
  // The hypothetical robot's people follow no attention rule: its minds expect none.
  root.expect_attention_rule(false);
  start_ = std::move(root);
}

Simulator Problem::simulator() const {
  Simulator simulator =
      start_ ? Simulator(scene_.model, *start_, options_) : Simulator::from_scene(scene_, options_);
  simulator.services() = services_;
  if (!goals_.empty()) simulator.set_goals(GoalTracker(model(), goals_, agent()));
  return simulator;
}

const GoalSet& choose_goal_set(const GoalFile& file, const std::string& name,
                               const std::string& option) {
  const SourcePlace place{file.file, 0, 0, ""};
  std::string names;
  for (const std::string& set : file.set_names()) names += (names.empty() ? "" : ", ") + set;
  if (name.empty()) {
    if (file.sets.size() == 1) return file.sets.front();
    throw InputError(Diagnostic{
        place, "the file has several goal sets; choose one with " + option + " (" + names + ")",
        ""});
  }
  const NameLookup set = look_up_goal_set(file, name);
  if (!set.found()) {
    // With no close name to suggest (set.problem ends in the suggestion), the sets there are.
    const std::vector<std::string> sets = file.set_names();
    const bool suggested = !did_you_mean(name, sets).empty();
    throw InputError(Diagnostic{
        place, suggested ? set.problem : set.problem + did_you_mean_or_choices(name, sets, option),
        ""});
  }
  return file.sets[set.index];
}

}  // namespace selfsim
