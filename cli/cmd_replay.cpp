// `selfsim replay SCENE EVENTS [--ask Q]... [--json]`: run an event script, answer its questions.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/output_file.hpp"
#include "cli/package_path.hpp"
#include "dsl/events.hpp"
#include "engine/model/scene.hpp"
#include "engine/replay/replay.hpp"
#include "engine/trace/trace.hpp"
#include "planners/walks.hpp"

namespace selfsim::cli {

namespace {

struct ReplayOptions {
  std::string scene;
  std::vector<std::string> package_path;  // --package-path, in order
  std::string events;
  std::vector<std::string> asks;
  bool json = false;
  std::string trace;
  long long trace_shapes_every = 1;
};

int run_replay(const ReplayOptions& options) {
  const InputScope scope(options.events, "replaying the event script");
  const Scene scene = load_scene(options.scene, scene_load_options(options.package_path));
  const EventScript script = load_event_script(options.events);
  std::vector<Question> extra;
  for (std::size_t i = 0; i < options.asks.size(); ++i) {
    std::string text = options.asks[i];
    // `--ask '? where is marble'` and `--ask 'where is marble'` mean the same.
    const std::size_t first = text.find_first_not_of(" \t");
    int column = 1;
    if (first != std::string::npos && text[first] == '?') {
      column = static_cast<int>(first) + 2;
      while (column <= static_cast<int>(text.size()) && text[column - 1] == ' ') ++column;
    }
    extra.push_back(parse_question(
        text.substr(column - 1), SourcePlace{"--ask", static_cast<int>(i) + 1, column, ""}, text));
  }
  if (!options.trace.empty()) check_output_target(options.trace);
  PlannedWalks walks;
  Observer observer(scene.model, scene.initial, &walks);
  // The observer's frames go to the trace as they are perceived, frame 0 first.
  std::unique_ptr<OutputFile> trace_file;
  std::unique_ptr<TraceWriter> trace;
  if (!options.trace.empty()) {
    trace_file = std::make_unique<OutputFile>(options.trace);
    TraceSettings settings;
    settings.kind = "replay";
    settings.shapes_every = options.trace_shapes_every;
    trace = std::make_unique<TraceWriter>(trace_file->stream(), std::move(settings));
    const std::string root =
        observer.root().owner() < 0 ? "" : scene.model->agents[observer.root().owner()].name;
    trace->begin(trace_header(*scene.model, root, nullptr, trace->settings()));
    TraceWriter* writer = trace.get();
    const auto add = [writer](const Observer& watched) {
      writer->add_frame(
          world_frame_json(watched.scene(), watched.world(), watched.root(), nullptr));
    };
    add(observer);
    observer.set_frame_hook(add);
  }
  const std::vector<QuestionAnswer> answers = observer.replay(script, extra);
  if (trace) {
    trace->finish(nlohmann::ordered_json::array(), nlohmann::ordered_json::array());
    trace_file->commit();
  }
  if (options.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const QuestionAnswer& answer : answers) {
      out.push_back({{"question", answer.question}, {"answer", answer.answer}});
    }
    std::cout << out.dump(2) << "\n";
  } else {
    for (const QuestionAnswer& answer : answers) {
      std::cout << answer.question << ": " << answer.answer << "\n";
    }
  }
  return 0;
}

}  // namespace

void add_replay_command(CLI::App& app, CommandBody& body) {
  auto options = std::make_shared<ReplayOptions>();
  CLI::App* command = app.add_subcommand(
      "replay", "Run an event script in a scene and answer its questions (see docs/events.md)");
  command->add_option("SCENE", options->scene, "The scene (see docs/scene.md)")->required();
  add_package_path_option(command, options->package_path);
  command->add_option("EVENTS", options->events, "The event script (see docs/events.md)")
      ->required();
  command->add_option("--ask", options->asks, "A question asked after the script's events")
      ->type_name("QUESTION")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command->add_flag("--json", options->json, "Print a JSON list of {question, answer}");
  add_trace_options(command, options->trace, options->trace_shapes_every,
                    "Write the observer's frames, with what every mind sees, here");
  command->callback([&body, options] { body = [options] { return run_replay(*options); }; });
}

}  // namespace selfsim::cli
