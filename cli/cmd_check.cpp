// `selfsim check SCENE [GOALS]`: validates a scene (and a goal file's names against it).
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/package_path.hpp"
#include "cli/start_warnings.hpp"
#include "dsl/names.hpp"
#include "dsl/parser.hpp"
#include "engine/goals/compile.hpp"
#include "engine/goals/evaluate.hpp"
#include "engine/goals/tracker.hpp"
#include "engine/model/json_input.hpp"
#include "engine/model/scene.hpp"

namespace selfsim::cli {

namespace {

struct CheckOptions {
  std::string scene;
  std::vector<std::string> package_path;  // --package-path, in order
  std::string goals;                      // empty: the scene only
};

template <typename T, typename Name>
std::string join(const std::vector<T>& items, Name name) {
  std::string out;
  for (const T& item : items) out += (out.empty() ? "" : ", ") + name(item);
  return out;
}

std::string count(std::size_t n, const std::string& singular, const std::string& plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

// `3 bodies: a, b, c`, or `0 bodies` when there are none (no colon before an empty list).
template <typename T, typename Name>
std::string listed(const std::vector<T>& items, const std::string& singular,
                   const std::string& plural, Name name) {
  const std::string counted = count(items.size(), singular, plural);
  return items.empty() ? counted : counted + ": " + join(items, name);
}

std::string describe_agent(const SceneModel& scene, const AgentModel& agent) {
  std::ostringstream out;
  out << agent.name << " (";
  if (agent.kind == AgentModel::Kind::kRobot) {
    const RobotModel& robot = *agent.robot;
    out << "robot " << robot.name() << ", " << robot.dof() << " joints, ";
    if (robot.hands().empty()) {
      out << "no hands";
    } else {
      out << "hands " << join(robot.hands(), [](const RobotHand& hand) { return hand.name; });
    }
  } else {
    out << "human, ";
    if (agent.gaze.mode == Gaze::Mode::kTrack) {
      out << "gaze tracks " << scene.agents[agent.gaze.target].name;
    } else {
      out << "gaze fixed at " << format_number(agent.gaze.yaw * 180 / M_PI) << " deg";
    }
  }
  out << ")";
  return out.str();
}

// Where an object starts: in a hand, or in the most specific region around it.
std::string placement(const SceneModel& scene, const WorldState& world, int object) {
  const ObjectState& state = world.objects[object];
  if (state.holder >= 0) return "held by " + scene.agents[state.holder].name;
  const int region = scene.region_at(state.pose.translation());
  return region >= 0 ? "in " + scene.regions[region].name : "outside every region";
}

std::string summary(const SceneModel& scene, const WorldState& world) {
  std::ostringstream out;
  out << "scene " << scene.name << " (" << scene.path << "): ok\n";
  out << "  settings: frame rate " << format_number(scene.frame_rate) << "/s, mind depth "
      << scene.mind_depth << ", visibility threshold " << format_number(scene.visibility_threshold)
      << ", root agent "
      << (scene.root_agent >= 0 ? scene.agents[scene.root_agent].name : std::string("none"))
      << "\n";
  out << "  "
      << listed(scene.bodies, "body", "bodies", [](const StaticBody& body) { return body.name; })
      << "\n";
  out << "  " << listed(scene.regions, "region", "regions", [&](const Region& region) {
    std::string text = region.name + " (" + region.kind;
    if (region.parent >= 0) text += " in " + scene.regions[region.parent].name;
    return text + ")";
  }) << "\n";
  out << "  " << listed(scene.objects, "object", "objects", [&](const ObjectModel& object) {
    std::string text = object.id + " (" + object.kind;
    if (!object.colour.empty()) text += ", " + object.colour;
    if (!object.graspable) text += ", not graspable";
    const int index = static_cast<int>(&object - &scene.objects[0]);
    return text + ", " + placement(scene, world, index) + ")";
  }) << "\n";
  out << "  " << listed(scene.agents, "agent", "agents", [&](const AgentModel& agent) {
    return describe_agent(scene, agent);
  }) << "\n";
  return out.str();
}

// The robot a plan would be made for: the scene's root agent, else its first robot (-1: none).
int planning_robot(const SceneModel& scene) {
  if (scene.root_agent >= 0) return scene.root_agent;
  for (std::size_t i = 0; i < scene.agents.size(); ++i) {
    if (scene.agents[i].kind == AgentModel::Kind::kRobot) return static_cast<int>(i);
  }
  return -1;
}

int run_check(const CheckOptions& options) {
  const InputScope scope(options.scene, "checking the scene");
  const Scene scene = load_scene(options.scene, scene_load_options(options.package_path));
  std::string text = summary(*scene.model, scene.initial);
  const std::vector<StartFinding> findings = start_findings(scene);
  print_start_warnings(findings, options.scene, std::cerr);
  for (const StartFinding& finding : findings) text += "  " + finding.summary + "\n";
  if (!options.goals.empty()) {
    const GoalFile goals = load_goal_file(options.goals);
    resolve_names(goals, name_table(*scene.model));
    // Compiled as `selfsim simulate` compiles them, for the robot whose minds would hold them:
    // goals deeper than the scene's minds, or using `me` with no robot, fail here too.
    const int planner = planning_robot(*scene.model);
    for (const GoalSet& set : goals.sets) (void)GoalTracker(*scene.model, set.goals, planner);
    std::size_t statements = 0;
    for (const GoalSet& set : goals.sets) statements += set.goals.size();
    text +=
        "goals " + options.goals + ": ok, " + count(goals.sets.size(), "goal set", "goal sets") +
        (goals.sets.empty()
             ? ""
             : " (" + join(goals.set_names(), [](const std::string& name) { return name; }) + ")") +
        ", " + count(statements, "goal", "goals") + ", every name found in the scene\n";
  }
  // Printed only once everything is valid: a failing check prints the error alone.
  std::cout << text;
  return 0;
}

}  // namespace

void add_check_command(CLI::App& app, CommandBody& body) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* command = app.add_subcommand(
      "check", "Validate a scene file and, if given, resolve a goal file's names against it");
  command->add_option("SCENE", options->scene, "The scene file (see docs/scene.md)")->required();
  add_package_path_option(command, options->package_path);
  command->add_option("GOALS", options->goals, "A goal file (see docs/dsl.md)");
  command->callback([&body, options] { body = [options] { return run_check(*options); }; });
}

}  // namespace selfsim::cli
