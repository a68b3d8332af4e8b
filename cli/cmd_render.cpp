// `selfsim render TRACE`: a trace drawn as SVG (docs/rendering.md).
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/output_file.hpp"
#include "cli/render_views.hpp"
#include "dsl/diagnostics.hpp"

namespace selfsim::cli {

namespace {

struct RenderOptions {
  std::string trace;
  std::string view = "top";
  long long frame = -1;
  bool frame_given = false;
  std::string agent;
  std::string out;
};

std::string render_view(const TraceFile& file, const RenderOptions& options, int index);

int run_render(const RenderOptions& options) {
  const InputScope scope(options.trace, "reading the trace");
  if (options.view != "top" && options.view != "eyes" && options.view != "timeline" &&
      options.view != "search") {
    const NameLookup name =
        look_up_name(options.view, {"top", "eyes", "timeline", "search"}, "view");
    throw InputError(Diagnostic{SourcePlace{"--view", 0, 0, ""}, name.problem, ""});
  }
  if (!options.out.empty()) check_output_target(options.out);
  const TraceFile file(options.trace);
  int index = -1;
  if (options.view == "top" || options.view == "eyes") {
    if (options.frame_given) {
      index = file.frame_index(options.frame);
      if (index < 0) {
        throw InputError(Diagnostic{SourcePlace{"--frame", 0, 0, ""},
                                    "the trace has no frame " + std::to_string(options.frame), ""});
      }
    } else {
      index = default_frame_index(file);
    }
  }
  std::string svg;
  try {
    svg = render_view(file, options, index);
  } catch (const nlohmann::json::exception& error) {
    // A member of an unexpected shape that no check above placed: still the trace's fault.
    throw InputError(Diagnostic{
        SourcePlace{options.trace, 0, 0, ""},
        "the trace is not as docs/trace.md describes (" + std::string(error.what()) + ")", ""});
  }
  if (options.out.empty()) {
    std::cout << svg;
  } else {
    write_file_atomically(options.out, svg);
  }
  return 0;
}

std::string render_view(const TraceFile& file, const RenderOptions& options, int index) {
  std::string svg;
  if (options.view == "top") {
    svg = render_top(file, index);
  } else if (options.view == "eyes") {
    std::string agent = options.agent;
    if (agent.empty()) {
      // The first agent modelled by the root, the one whose eyes a goal most likely asks about.
      for (const auto& entry : file.frames()[index].value("sees", nlohmann::json::array())) {
        if (entry.is_object() && entry.value("path", nlohmann::json::array()).size() == 1) {
          agent = entry["path"][0].get<std::string>();
          break;
        }
      }
      if (agent.empty()) {
        throw InputError(Diagnostic{SourcePlace{"--agent", 0, 0, ""},
                                    "the trace models no agent: name one with --agent", ""});
      }
    }
    svg = render_eyes(file, index, agent);
  } else if (options.view == "timeline") {
    svg = render_timeline(file);
  } else {
    svg = render_search(file);
  }
  return svg;
}

}  // namespace

void add_render_command(CLI::App& app, CommandBody& body) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* command = app.add_subcommand("render",
                                         "Draw a trace as SVG: top, eyes, timeline or search view "
                                         "(docs/rendering.md)");
  command->add_option("TRACE", options->trace, "A trace (selfsim plan/simulate/replay --trace)")
      ->required();
  command->add_option("--view", options->view, "top (default), eyes, timeline or search")
      ->check(non_empty());
  command
      ->add_option("--frame", options->frame,
                   "The frame to draw (top, eyes; default: the first on which a goal was met, "
                   "else the last)")
      ->check(decimal())
      ->each([options](const std::string&) { options->frame_given = true; });
  command->add_option("--agent", options->agent, "Whose eyes (eyes; default: the first modelled)")
      ->check(non_empty());
  command->add_option("--out", options->out, "Write the SVG here (default: standard output)")
      ->check(non_empty());
  command->callback([&body, options] { body = [options] { return run_render(*options); }; });
}

}  // namespace selfsim::cli
