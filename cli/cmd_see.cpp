// `selfsim see SCENE [--agent NAME] [--json]`: what each agent sees in the scene's initial state.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/package_path.hpp"
#include "dsl/diagnostics.hpp"
#include "dsl/names.hpp"
#include "dsl/numbers.hpp"
#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"
#include "engine/sight/perception.hpp"

namespace selfsim::cli {

namespace {

struct SeeOptions {
  std::string scene;
  std::vector<std::string> package_path;  // --package-path, in order
  std::string agent;                      // empty: every agent
  bool json = false;
};

// Fractions are ratios of small counts; four decimals show them exactly enough and keep the
// output short.
double rounded(double value) { return std::round(value * 1e4) / 1e4; }

// One observer's view of the initial world: every present object and other agent with its
// visible fraction, whether that reaches the threshold, and the holdings seen.
nlohmann::json observe(const SceneModel& scene, const WorldState& world, const SightIndex& index,
                       int observer) {
  const Percepts percepts = perceive(scene, world, index, observer);
  const Pose eye = eye_pose(scene, world, observer);
  nlohmann::json view;
  view["agent"] = scene.agents[observer].name;
  const Vec3 at = eye.translation();
  view["eye"] = {
      {"xyz", {rounded(at.x()), rounded(at.y()), rounded(at.z())}},
      {"yaw_deg", rounded(std::atan2(eye.linear()(1, 0), eye.linear()(0, 0)) * 180 / M_PI)}};
  view["objects"] = nlohmann::json::array();
  for (int object = 0; object < int(scene.objects.size()); ++object) {
    if (!world.objects[object].present) continue;
    view["objects"].push_back({{"id", scene.objects[object].id},
                               {"visible_fraction", rounded(object_visible_fraction(
                                                        scene, world, index, observer, object))},
                               {"seen", percepts.sees_object(object)}});
  }
  view["agents"] = nlohmann::json::array();
  for (int agent = 0; agent < int(scene.agents.size()); ++agent) {
    if (agent == observer || !world.agents[agent].present) continue;
    view["agents"].push_back({{"name", scene.agents[agent].name},
                              {"visible_fraction", rounded(agent_visible_fraction(
                                                       scene, world, index, observer, agent))},
                              {"seen", percepts.sees_agent(agent)}});
  }
  view["holdings"] = nlohmann::json::array();
  for (const SeenHolding& holding : percepts.holdings) {
    view["holdings"].push_back({{"agent", scene.agents[holding.agent].name},
                                {"hand", scene.hand_name(holding.agent, holding.hand)},
                                {"object", scene.objects[holding.object].id}});
  }
  return view;
}

std::string as_text(const nlohmann::json& report) {
  std::ostringstream out;
  out << "scene " << report["scene"].get<std::string>()
      << ": what each agent sees in the initial state (visibility threshold "
      << fixed(report["visibility_threshold"].get<double>(), 2) << ")\n";
  for (const nlohmann::json& view : report["observers"]) {
    const auto& xyz = view["eye"]["xyz"];
    out << view["agent"].get<std::string>() << " (eye at " << fixed(xyz[0].get<double>(), 2) << ", "
        << fixed(xyz[1].get<double>(), 2) << ", " << fixed(xyz[2].get<double>(), 2) << ", looking "
        << fixed(view["eye"]["yaw_deg"].get<double>(), 1) << " deg):\n";
    auto line = [&out](const char* what, const std::string& name, const nlohmann::json& item) {
      std::string padded = name;
      if (padded.size() < 16) padded.resize(16, ' ');
      out << "  " << what << " " << padded << " "
          << fixed(item["visible_fraction"].get<double>(), 3) << "  "
          << (item["seen"].get<bool>() ? "seen" : "hidden") << "\n";
    };
    for (const nlohmann::json& agent : view["agents"]) {
      line("agent ", agent["name"].get<std::string>(), agent);
    }
    for (const nlohmann::json& object : view["objects"]) {
      line("object", object["id"].get<std::string>(), object);
    }
    if (view["holdings"].empty()) out << "  holdings seen: none\n";
    for (const nlohmann::json& holding : view["holdings"]) {
      out << "  holding seen: " << holding["agent"].get<std::string>() << " carries "
          << holding["object"].get<std::string>() << " (" << holding["hand"].get<std::string>()
          << " hand)\n";
    }
  }
  return out.str();
}

int run_see(const SeeOptions& options) {
  const InputScope scope(options.scene, "perceiving the scene");
  const Scene scene = load_scene(options.scene, scene_load_options(options.package_path));
  const SceneModel& model = *scene.model;
  std::vector<int> observers;
  if (options.agent.empty()) {
    for (int agent = 0; agent < int(model.agents.size()); ++agent) {
      if (scene.initial.agents[agent].present) observers.push_back(agent);
    }
  } else {
    const NameLookup agent =
        look_up_name(options.agent, model.agent_names(), "agent",
                     "no agent " + quoted(options.agent) + " in scene " + model.name);
    if (!agent.found()) {
      Diagnostic diagnostic;
      diagnostic.place.file = "selfsim see --agent";
      diagnostic.message = agent.problem;
      throw InputError(diagnostic);
    }
    observers.push_back(agent.index);
  }
  const SightIndex index(world_shapes(model, scene.initial));
  nlohmann::json report;
  report["scene"] = model.name;
  report["visibility_threshold"] = model.visibility_threshold;
  report["observers"] = nlohmann::json::array();
  for (int observer : observers) {
    report["observers"].push_back(observe(model, scene.initial, index, observer));
  }
  std::cout << (options.json ? report.dump(2) + "\n" : as_text(report));
  return 0;
}

}  // namespace

void add_see_command(CLI::App& app, CommandBody& body) {
  auto options = std::make_shared<SeeOptions>();
  CLI::App* command =
      app.add_subcommand("see", "Print what each agent (or one) sees in a scene's initial state");
  command->add_option("SCENE", options->scene, "The scene file (see docs/scene.md)")->required();
  add_package_path_option(command, options->package_path);
  command->add_option("--agent", options->agent, "Only this agent's view")->check(non_empty());
  command->add_flag("--json", options->json, "JSON output (see docs/perception.md)");
  command->callback([&body, options] { body = [options] { return run_see(*options); }; });
}

}  // namespace selfsim::cli
