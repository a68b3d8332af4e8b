// `selfsim plan SCENE GOALS`: searches for actions that meet a goal set, then simulates the plan
// again and reports it (readable, or the plan object with --json), writing the tree if asked.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "actions/builtins.hpp"
#include "cli/commands.hpp"
#include "cli/output_file.hpp"
#include "cli/package_path.hpp"
#include "cli/plan_events.hpp"
#include "cli/start_warnings.hpp"
#include "dsl/diagnostics.hpp"
#include "dsl/names.hpp"
#include "dsl/numbers.hpp"
#include "engine/action/plugin.hpp"
#include "engine/bt/tree_io.hpp"
#include "engine/bt/tree_json.hpp"
#include "engine/bt/tree_xml.hpp"
#include "engine/sim/action_log.hpp"
#include "engine/sim/problem.hpp"
#include "engine/trace/trace.hpp"
#include "planners/motion.hpp"
#include "planners/plan_report.hpp"
#include "planners/search.hpp"
#include "planners/search_log.hpp"

namespace selfsim::cli {

namespace {

std::atomic<bool> interrupted{false};

extern "C" void on_interrupt(int) { interrupted.store(true); }

struct PlanOptions {
  std::string scene;
  std::vector<std::string> package_path;  // --package-path, in order
  std::string goals;
  std::string goals_name;
  std::string events;
  std::string strategy = "best-first";
  std::string relevance = "order";
  std::vector<std::string> actions;
  std::uint64_t seed = 1;
  double time_limit_s = 300;
  int max_depth = 8;
  long long max_sequences = 3000;
  int motion_samples = 1;
  ConcealingHeadings concealing_headings = ConcealingHeadings::kAuto;
  bool json = false;
  std::string tree;
  std::string bt_xml;
  std::string trace;
  long long trace_shapes_every = 1;
  std::vector<std::string> plugins;  // --plugin LIB.so, in order
};

std::string params_text(const nlohmann::ordered_json& params) {
  std::string out;
  for (const auto& [key, value] : params.items()) out += " " + key + "=" + value.get<std::string>();
  return out;
}

// An unknown choice: the closest name, or else every name there is.
std::string choice_problem(const std::string& given, const std::vector<std::string>& names,
                           const std::string& kind) {
  return unknown_name(kind, given) + did_you_mean_or_choices(given, names, "one of");
}

// A not-found answer says whether it is the search's last word or its budget's.
std::string why_it_ended(const std::string& stopped_by, const PlanOptions& options) {
  if (stopped_by == "max_sequences") {
    return "the budget of " + std::to_string(options.max_sequences) +
           " sequences ran out before every sequence was tried: a larger --max-sequences tries "
           "more";
  }
  if (stopped_by == "time_limit") {
    return "the wall-time safety limit (--time-limit) stopped the search: on another machine the "
           "same search may go further";
  }
  if (stopped_by == "interrupt") return "interrupted: the best sequence so far";
  if (!stopped_by.empty()) return "the search's budget (" + stopped_by + ") ran out";
  return "every sequence of up to " + std::to_string(options.max_depth) + " actions" +
         (options.relevance == "prune" ? " that --relevance prune keeps" : "") +
         " was tried (--max-depth): none meets every goal";
}

// A word of a command line as a POSIX shell reads it: as it is when it holds only characters no
// shell treats specially, else in single quotes (a quote inside as '\'').
std::string shell_word(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_./:=+,@%-") == std::string::npos;
  if (plain) return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// The command that simulates the written tree again: the scene, the tree, the seed, and the
// options the scene and tree need to be read as the plan read them (package paths, plugins).
std::string simulate_command(const PlanOptions& options, const nlohmann::ordered_json& plan) {
  std::string command = "selfsim simulate " + shell_word(options.scene) + " " +
                        shell_word(options.tree) + " --seed " + plan["seed"].dump();
  for (const std::string& directory : options.package_path)
    command += " --package-path " + shell_word(directory);
  for (const std::string& plugin : options.plugins) command += " --plugin " + shell_word(plugin);
  return command;
}

std::string text_report(const nlohmann::ordered_json& plan, const PlanOptions& options) {
  std::ostringstream out;
  const bool found = plan["status"] == "found";
  out << "plan " << plan["goalset"].get<std::string>() << " in " << options.scene << ": "
      << (found ? "found" : "not found") << " (" << plan["actions"].size() << " actions, "
      << fixed(plan["final_time_s"].get<double>(), 2) << " s simulated)\n";
  if (!found)
    out << "  the closest sequence tried, meeting " << plan["goals_met"] << " of "
        << plan["goals"].size() << " goals:\n";
  out << "actions:\n";
  for (const auto& action : plan["actions"]) {
    out << "  " << fixed(action["start_s"].get<double>(), 2) << " s .. "
        << fixed(action["end_s"].get<double>(), 2) << " s  " << action["action"].get<std::string>()
        << params_text(action["params"]);
    if (action["outcome"] != "success") out << ": " << action["outcome"].get<std::string>();
    out << "\n";
  }
  if (plan["actions"].empty()) {
    out << (found ? "  none: the start already meets every goal\n" : "  none\n");
  }
  out << "goals:\n";
  for (const auto& goal : plan["goals"]) {
    out << "  " << goal["goal"].get<std::string>() << ": "
        << (goal["status"] == "satisfied" ? "met" : "not met") << ", "
        << goal["why"].get<std::string>() << "\n";
  }
  if (!found) {
    out << "over the search:\n";
    for (const auto& fate : plan["fates"]) {
      out << "  " << fate["goal"].get<std::string>() << ": broken in " << fate["violated_in"]
          << " sequences";
      if (fate["earliest_violation_frame"].get<long long>() >= 0) {
        out << " (earliest on frame " << fate["earliest_violation_frame"] << ")";
      }
      out << ", not met at the end of " << fate["unmet_in"] << "\n";
    }
  }
  const auto& stats = plan["stats"];
  out << "search: " << stats["strategy"].get<std::string>() << ", "
      << stats["simulations"].get<long long>() << " sequences simulated ("
      << stats["failed_sequences"].get<long long>() << " failed), "
      << stats["frames"].get<long long>() << " frames, depth "
      << stats["max_depth_reached"].get<int>() << ", " << fixed(stats["wall_ms"].get<double>(), 1)
      << " ms";
  const std::string stopped_by = stats["stopped_by"].get<std::string>();
  if (!stopped_by.empty()) out << "; stopped by " << stopped_by;
  out << "\n";
  if (!found) out << "  " << why_it_ended(stopped_by, options) << "\n";
  if (!options.tree.empty() && options.events.empty()) {
    out << "tree: " << options.tree << " (" << simulate_command(options, plan) << ")\n";
  } else if (!options.tree.empty()) {
    out << "tree: " << options.tree << " (it starts where " << options.events
        << " ends; simulate starts from the scene)\n";
  }
  return out.str();
}

void show_progress(const SearchProgress& progress) {
  std::fprintf(stderr, "\r  searching: %lld sequences, %lld frames, depth %d, best %d/%d goals ",
               progress.stats.simulations, progress.stats.frames, progress.depth,
               progress.best_goals_met, progress.goals);
  std::fflush(stderr);
}

int run_plan(const PlanOptions& options) {
  const InputScope scope(options.goals, "planning for the goal file");
  SearchOptions search_options;
  const std::optional<SearchStrategy> strategy = strategy_from_name(options.strategy);
  if (!strategy) {
    throw InputError(Diagnostic{SourcePlace{"--strategy", 0, 0, ""},
                                choice_problem(options.strategy, strategy_names(), "strategy"),
                                ""});
  }
  search_options.strategy = *strategy;
  if (options.relevance == "order") {
    search_options.relevance = Relevance::kOrder;
  } else if (options.relevance == "prune") {
    search_options.relevance = Relevance::kPrune;
  } else if (options.relevance == "off") {
    search_options.relevance = Relevance::kOff;
  } else {
    throw InputError(
        Diagnostic{SourcePlace{"--relevance", 0, 0, ""},
                   choice_problem(options.relevance, {"order", "prune", "off"}, "relevance"), ""});
  }
  search_options.max_depth = options.max_depth;
  search_options.max_sequences = options.max_sequences;
  search_options.time_limit_s = options.time_limit_s;
  search_options.motion_samples = options.motion_samples;
  search_options.concealing_headings = options.concealing_headings;
  search_options.actions = options.actions;
  search_options.interrupt = &interrupted;
  SearchLog search_log;
  if (!options.trace.empty()) search_options.listener = &search_log;

  SimulatorOptions simulator_options;
  simulator_options.seed = options.seed;
  ActionRegistry registry;
  register_builtin_actions(registry);
  for (const std::string& plugin : options.plugins) load_plugin(plugin, registry);
  for (const std::string& name : options.actions) {
    if (registry.find(name) == nullptr) {
      throw InputError(
          Diagnostic{SourcePlace{"--actions", 0, 0, ""}, registry.unknown_message(name), ""});
    }
  }
  Problem problem = Problem::load(options.scene, registry, simulator_options,
                                  scene_load_options(options.package_path));
  // `check`'s warnings about the start, before the work (stdout and the exit status unchanged).
  print_start_warnings(start_findings(problem.scene()), options.scene, std::cerr);
  const SourcePlace set_place = problem.load_goals(options.goals, options.goals_name, "--goals");
  if (problem.goals().empty()) {
    throw InputError(Diagnostic{
        set_place, "goal set " + quoted(problem.goal_set_name()) + " has no goals to plan for",
        ""});
  }
  if (!options.events.empty()) {
    problem.start_from(story_mind(problem, options.scene, options.events));
  }
  MotionPlanner planner(problem.scene().model, options.seed);
  problem.services().provide(&planner);
  // A target that cannot be written is refused before the search, not after it.
  for (const std::string* output : {&options.tree, &options.bt_xml, &options.trace}) {
    if (!output->empty()) check_output_target(*output);
  }

  const bool progress = isatty(STDERR_FILENO) == 1;
  std::signal(SIGINT, on_interrupt);
  const SearchResult result =
      search(problem, search_options, progress ? ProgressCallback(show_progress) : nullptr);
  std::signal(SIGINT, SIG_DFL);
  if (progress) std::fprintf(stderr, "\r%80s\r", "");

  const std::string id =
      "plan_" + (problem.goal_set_name().empty() ? std::string("goals") : problem.goal_set_name());
  const bt::Tree tree = plan_tree(result, registry, id);
  Simulator replay = problem.simulator();
  ActionLog log;
  std::unique_ptr<OutputFile> trace_file;
  std::unique_ptr<TraceWriter> trace;
  if (!options.trace.empty()) {
    trace_file = std::make_unique<OutputFile>(options.trace);
    TraceSettings settings;
    settings.kind = "plan";
    settings.shapes_every = options.trace_shapes_every;
    settings.search = search_json(search_log, result.stats.strategy);
    trace = std::make_unique<TraceWriter>(trace_file->stream(), std::move(settings));
    replay.add_listener(trace.get());
  }
  const bool replay_met = replay_plan(replay, tree, log, 30 * 600);
  if (result.found && !replay_met) {
    std::cerr << "selfsim plan: warning: the plan did not meet its goals when simulated again; "
                 "reported as not found\n";
  }
  const bool found = result.found && replay_met;
  nlohmann::ordered_json plan = plan_json(problem, result, replay, log, tree, found);
  plan["final_time_s"] = replay.time();

  // Both texts before either file: a tree BehaviorTree.CPP would refuse leaves nothing written.
  const auto ends_in_xml = [](const std::string& path) {
    return path.size() >= 4 && path.compare(path.size() - 4, 4, ".xml") == 0;
  };
  std::string tree_text;
  std::string xml_text;
  if (!options.tree.empty()) {
    tree_text = bt::save_tree(
        tree, ends_in_xml(options.tree) ? bt::TreeFormat::kXml : bt::TreeFormat::kJson, &registry,
        options.tree);
  }
  if (!options.bt_xml.empty()) xml_text = bt::save_tree_xml(tree, &registry, options.bt_xml);
  if (!options.tree.empty()) write_file_atomically(options.tree, tree_text);
  if (!options.bt_xml.empty()) write_file_atomically(options.bt_xml, xml_text);
  if (trace) {
    trace->finish(replay, log.records());
    trace_file->commit();
  }
  if (options.json) {
    std::cout << plan.dump(2) << "\n";
  } else {
    std::cout << text_report(plan, options);
  }
  return found ? 0 : 1;
}

}  // namespace

void add_plan_command(CLI::App& app, CommandBody& body) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* command = app.add_subcommand(
      "plan", "Search for actions that meet a goal set, and report the plan (docs/planning.md)");
  command->add_option("SCENE", options->scene, "The scene file (see docs/scene.md)")->required();
  add_package_path_option(command, options->package_path);
  command->add_option("GOALS", options->goals, "The goal file (see docs/dsl.md)")->required();
  command->add_option("--goals", options->goals_name, "Which goal set of the file")
      ->check(non_empty());
  command
      ->add_option("--events", options->events,
                   "Replay this event script first and plan from where it ends (its questions "
                   "are checked, not printed; docs/events.md)")
      ->check(non_empty());
  command
      ->add_option("--strategy", options->strategy,
                   "dfs, best-first (default), iterative-deepening or literal")
      ->check(non_empty());
  command
      ->add_option("--relevance", options->relevance,
                   "order (default: irrelevant actions last), prune or off")
      ->check(non_empty());
  command
      ->add_option("--actions", options->actions,
                   "The action types the search may use (default: all registered)")
      ->delimiter(',');
  command->add_option("--seed", options->seed, "Seed of the motion planner and actions")
      ->check(decimal());
  command
      ->add_option("--time-limit", options->time_limit_s,
                   "Wall-time safety limit in seconds (default 300): the best so far is "
                   "returned as not found")
      ->check(decimal())
      ->check(CLI::Range(0.001, 1e6));
  command->add_option("--max-depth", options->max_depth, "Actions in a sequence at most (8)")
      ->check(decimal())
      ->check(CLI::Range(1, 64));
  command
      ->add_option("--max-sequences", options->max_sequences,
                   "Sequences simulated at most (3000): the budget that decides")
      ->check(decimal())
      ->check(CLI::Range(1LL, 100000000LL));
  command
      ->add_option("--motion-samples", options->motion_samples,
                   "Motion seeds a plan must keep hidden what it hides (default 1)")
      ->check(decimal())
      ->check(CLI::Range(1, 64));
  CLI::Option* conceal = command->add_flag_callback(
      "--concealing-headings",
      [options] { options->concealing_headings = ConcealingHeadings::kOn; },
      "Let turn and navigate offer the headings and poses that hide what the goals forbid "
      "someone to see, for every secret (default: for a secret two or more people must not see; "
      "docs/actions.md)");
  command
      ->add_flag_callback(
          "--no-concealing-headings",
          [options] { options->concealing_headings = ConcealingHeadings::kOff; },
          "Never offer the concealing headings and poses")
      ->excludes(conceal);
  command->add_flag("--json", options->json, "Print the plan object as JSON");
  command
      ->add_option(
          "--tree", options->tree,
          "Write the plan's tree here: BehaviorTree.CPP 4 XML when FILE ends in .xml, else JSON")
      ->check(non_empty());
  command
      ->add_option("--bt-xml", options->bt_xml,
                   "Write the plan's tree here as BehaviorTree.CPP v4 XML")
      ->check(non_empty());
  add_plugin_option(command, options->plugins);
  add_trace_options(command, options->trace, options->trace_shapes_every,
                    "Write the plan's frames and the search's sequences here");
  command->callback([&body, options] { body = [options] { return run_plan(*options); }; });
}

}  // namespace selfsim::cli
