// `selfsim simulate SCENE TREE`: runs a behaviour tree in the hypothetical robot and reports each
// action's start and end, the final state and, with goals, each goal's status and frame.
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include "actions/builtins.hpp"
#include "cli/commands.hpp"
#include "cli/output_file.hpp"
#include "cli/package_path.hpp"
#include "cli/start_warnings.hpp"
#include "dsl/diagnostics.hpp"
#include "dsl/names.hpp"
#include "dsl/numbers.hpp"
#include "engine/action/plugin.hpp"
#include "engine/sim/action_log.hpp"
#include "engine/sim/problem.hpp"
#include "engine/sim/simulator.hpp"
#include "engine/trace/trace.hpp"
#include "planners/motion.hpp"

namespace selfsim::cli {

namespace {

struct SimulateOptions {
  std::string scene;
  std::vector<std::string> package_path;  // --package-path, in order
  std::string tree;
  std::string goals;
  std::string goals_name;
  bool json = false;
  std::string trace;
  long long trace_shapes_every = 1;
  std::vector<std::string> plugins;  // --plugin LIB.so, in order
  std::uint64_t seed = 1;
  bool timing = false;
  std::int64_t max_frames = 30 * 600;
};

std::string text_report(const nlohmann::ordered_json& report, const SimulateOptions& options) {
  std::ostringstream out;
  out << "simulate " << options.tree << " in " << options.scene << ": "
      << report["status"].get<std::string>() << " after " << report["frames"].get<long long>()
      << " frames (" << fixed(report["time_s"].get<double>(), 3) << " s)\n";
  if (report.contains("reason")) out << "  reason: " << report["reason"].get<std::string>() << "\n";
  if (report.contains("stopped_at_frame_limit")) {
    out << "  stopped: still running at the frame limit of "
        << report["stopped_at_frame_limit"].get<long long>() << " frames (--max-frames)\n";
  }
  out << "actions:\n";
  if (report.contains("actions_omitted")) {
    out << "  (only the first " << report["actions"].size()
        << " are listed: " << report["actions_omitted"].get<long long>()
        << " more started after that)\n";
  }
  for (const auto& action : report["actions"]) {
    std::string params;
    for (const auto& [key, value] : action["params"].items()) {
      params += " " + key + "=" + value.get<std::string>();
    }
    // An action still running has no end yet.
    const long long end_frame = action["end_frame"].get<long long>();
    const std::string end_s = end_frame < 0 ? "" : fixed(action["end_s"].get<double>(), 3) + " s";
    const std::string end = end_frame < 0 ? "" : std::to_string(end_frame);
    out << "  " << fixed(action["start_s"].get<double>(), 3) << " s .. " << end_s << "  (frames "
        << action["start_frame"].get<long long>() << ".." << end << ")  "
        << action["action"].get<std::string>() << params << ": "
        << action["outcome"].get<std::string>();
    if (action.contains("reason")) out << " (" << action["reason"].get<std::string>() << ")";
    out << "\n";
  }
  out << "final state:\n";
  for (const auto& object : report["final"]["objects"]) {
    out << "  " << object["id"].get<std::string>() << ": ";
    const std::string holder = object["holder"].get<std::string>();
    if (!holder.empty()) {
      out << "held by " << holder << " (" << object["hand"].get<std::string>() << " hand)";
    } else {
      const std::string region = object["region"].get<std::string>();
      out << (region.empty() ? "in no region" : "in " + region);
    }
    const auto& p = object["position"];
    out << " at (" << fixed(p[0].get<double>(), 2) << ", " << fixed(p[1].get<double>(), 2) << ", "
        << fixed(p[2].get<double>(), 2) << ")\n";
  }
  for (const auto& agent : report["final"]["agents"]) {
    const auto& base = agent["base"];
    out << "  " << agent["name"].get<std::string>() << ": at (" << fixed(base[0].get<double>(), 2)
        << ", " << fixed(base[1].get<double>(), 2) << ") heading "
        << fixed(base[2].get<double>() * 180 / 3.14159265358979323846, 1) << " deg";
    const std::string region = agent["region"].get<std::string>();
    if (!region.empty()) out << " in " << region;
    out << "\n";
  }
  if (!report["goals"].empty()) {
    out << "goals" << (options.goals_name.empty() ? "" : " " + options.goals_name) << ":\n";
    for (const auto& goal : report["goals"]) {
      out << "  " << goal["goal"].get<std::string>() << ": " << goal["status"].get<std::string>();
      if (goal["frame"].get<long long>() >= 0) out << " (frame " << goal["frame"] << ")";
      out << "\n";
    }
  }
  return out.str();
}

int run_simulate(SimulateOptions options) {
  const InputScope scope(options.tree, "simulating the tree");
  // The trace must not replace an input (a slip of the command line would destroy it).
  for (const std::string& input : {options.scene, options.tree, options.goals}) {
    std::error_code error;
    if (!options.trace.empty() && !input.empty() &&
        std::filesystem::equivalent(options.trace, input, error)) {
      throw InputError(
          {{options.trace, 0, 0, ""}, "cannot write the trace: it is the input file " + input, ""});
    }
  }
  SimulatorOptions simulator_options;
  simulator_options.seed = options.seed;
  ActionRegistry registry;
  register_builtin_actions(registry);
  for (const std::string& plugin : options.plugins) load_plugin(plugin, registry);
  Problem problem = Problem::load(options.scene, registry, simulator_options,
                                  scene_load_options(options.package_path));
  // `check`'s warnings about the start, before the work (stdout and the exit status unchanged).
  print_start_warnings(start_findings(problem.scene()), options.scene, std::cerr);
  MotionPlanner planner(problem.scene().model, options.seed);
  problem.services().provide(&planner);

  bt::TreeReadOptions read = problem.tree_options();
  read.packages.directories = options.package_path;  // <include ros_pkg="..."> as robots
  const bt::Tree tree = bt::load_tree(options.tree, read);
  if (!options.goals.empty()) {
    problem.load_goals(options.goals, options.goals_name);
    options.goals_name = problem.goal_set_name();
  } else if (!options.goals_name.empty()) {
    throw InputError(Diagnostic{SourcePlace{}, "--goals-name needs --goals FILE", ""});
  }
  Simulator simulator = problem.simulator();
  simulator.set_tree(tree);
  ActionLog log;
  simulator.add_listener(&log);
  // The trace goes to its file frame by frame (a long run must not fill the memory).
  std::unique_ptr<OutputFile> trace_file;
  std::unique_ptr<TraceWriter> trace;
  if (!options.trace.empty()) {
    trace_file = std::make_unique<OutputFile>(options.trace);
    TraceSettings settings;
    settings.shapes_every = options.trace_shapes_every;
    trace = std::make_unique<TraceWriter>(trace_file->stream(), std::move(settings));
    simulator.add_listener(trace.get());
  }

  const auto started = std::chrono::steady_clock::now();
  const RunStatus run = simulator.run_until_idle(options.max_frames);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  simulator.finish_goals();
  if (options.timing) {
    std::cerr << "simulated " << simulator.frame() << " frames in " << fixed(wall_s * 1000, 1)
              << " ms (" << fixed(simulator.frame() / wall_s, 0) << " frames/s)\n";
  }

  if (run == RunStatus::kWorkLimit) {
    // The tree asked for unbounded work in one tick: a fault of the tree file, placed in it.
    SourcePlace place;
    place.file = options.tree;
    const bool json_tree =
        options.tree.size() >= 5 && options.tree.compare(options.tree.size() - 5, 5, ".json") == 0;
    if (json_tree) place.json_pointer = simulator.tree().work_limit_node();
    std::string reason = simulator.failure_reason();
    if (!json_tree) reason += " (the node's JSON pointer in the tree's JSON form)";
    throw InputError(
        Diagnostic{place, "at frame " + std::to_string(simulator.frame()) + ", " + reason, ""});
  }
  nlohmann::ordered_json report = report_json(simulator, log.records());
  if (log.omitted() > 0) report["actions_omitted"] = log.omitted();
  if (run == RunStatus::kFrameLimit) report["stopped_at_frame_limit"] = options.max_frames;
  if (trace) {
    trace->finish(simulator, log.records());
    trace_file->commit();
  }
  if (options.json) {
    std::cout << report.dump(2) << "\n";
  } else {
    std::cout << text_report(report, options);
  }
  bool goal_failed = false;
  for (const auto& goal : report["goals"]) goal_failed |= goal["status"] == "failed";
  return report["status"] == "success" && !goal_failed ? 0 : 1;
}

}  // namespace

void add_simulate_command(CLI::App& app, CommandBody& body) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* command = app.add_subcommand(
      "simulate", "Run a behaviour tree in the hypothetical robot and report how it went");
  command->add_option("SCENE", options->scene, "The scene file (see docs/scene.md)")->required();
  add_package_path_option(command, options->package_path);
  command->add_option("TREE", options->tree, "The tree: .json or BehaviorTree.CPP v4 .xml")
      ->required();
  CLI::Option* goals =
      command->add_option("--goals", options->goals, "A goal file whose goals are followed")
          ->check(non_empty());
  command->add_option("--goals-name", options->goals_name, "Which goal set of the file")
      ->check(non_empty())
      ->needs(goals);
  command->add_flag("--json", options->json, "Print the report as JSON (docs/simulator.md)");
  add_plugin_option(command, options->plugins);
  add_trace_options(command, options->trace, options->trace_shapes_every,
                    "Write every frame to this file");
  command->add_option("--seed", options->seed, "Seed of the motion planner and actions")
      ->check(CLI::Validator(
          [](std::string& value) {
            errno = 0;
            const bool digits =
                !value.empty() && value.find_first_not_of("0123456789") == std::string::npos;
            if (digits) (void)std::strtoull(value.c_str(), nullptr, 10);
            return digits && errno != ERANGE
                       ? std::string()
                       : "must be a whole number from 0 to 18446744073709551615, got " +
                             selfsim::quoted(value);
          },
          "", "SEED"));
  command
      ->add_option("--max-frames", options->max_frames,
                   "Stop a tree still running after this many frames (default 18000: 10 "
                   "minutes at 30 frames/s)")
      ->check(decimal())
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{100000000}));
  command->add_flag("--timing", options->timing, "Print the simulation speed to stderr");
  command->callback([&body, options] { body = [options] { return run_simulate(*options); }; });
}

}  // namespace selfsim::cli
