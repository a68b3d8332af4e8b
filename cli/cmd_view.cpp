// `selfsim view TRACE [--out DIR]`: writes one self-contained HTML page (three.js and the trace
// inlined, nothing fetched) that replays the trace in 3D (docs/viewer.md).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/output_file.hpp"
#include "cli/view_trace.hpp"
#include "cli/viewer_page.hpp"
#include "dsl/diagnostics.hpp"
#include "dsl/input_file.hpp"
#include "engine/model/json_input.hpp"

namespace selfsim::cli {

namespace {

struct ViewOptions {
  std::string trace;
  std::string out;  // a folder (index.html inside) or a .html file; empty: TRACE-view/
};

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() &&
         text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

[[noreturn]] void fail_file(const std::string& file, const std::string& message) {
  throw InputError(Diagnostic{SourcePlace{file, 0, 0, ""}, message, ""});
}

// Where the page goes: FILE.html as given, else DIR/index.html (DIR made when absent).
std::string page_path(const ViewOptions& options) {
  std::string folder = options.out;
  if (folder.empty()) {
    const std::filesystem::path trace(options.trace);
    folder = (trace.parent_path() / (trace.stem().string() + "-view")).string();
  }
  if (ends_with(folder, ".html")) return folder;
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::symlink_status(folder, error);
  if (std::filesystem::exists(status) && !std::filesystem::is_directory(status)) {
    fail_file(folder, "cannot write the page: it is not a folder (give a folder, or a FILE.html)");
  }
  if (!std::filesystem::exists(status)) {
    std::filesystem::create_directories(folder, error);
    if (error) fail_file(folder, "cannot make the folder: " + error.message());
  }
  return (std::filesystem::path(folder) / "index.html").string();
}

int run_view(const ViewOptions& options) {
  if (!viewer_built()) {
    std::cerr << "selfsim: error: this selfsim was built without the viewer (SELFSIM_BUILD_VIEWER "
                 "was off, or node and npm were not found; see docs/viewer.md)\n";
    return 1;
  }
  const InputScope scope(options.trace, "reading the trace");
  JsonDocument document;
  document.path = options.trace;
  const std::string text = read_input_file(options.trace, "the trace file");
  document.root = parse_json_text(text, options.trace);
  check_view_trace(document);

  const std::string path = page_path(options);
  std::error_code error;
  if (std::filesystem::equivalent(path, options.trace, error)) {
    fail_file(path, "cannot write the page: it is the trace file");
  }
  OutputFile page(path);
  page.stream() << viewer_page_before() << escape_for_script(text) << viewer_page_after();
  page.commit();
  const std::size_t frames = document.root["frames"].size();
  std::cout << "wrote " << path << " (" << frames << (frames == 1 ? " frame" : " frames")
            << "; open it in a browser, from file:// too)\n";
  return 0;
}

}  // namespace

void add_view_command(CLI::App& app, CommandBody& body) {
  auto options = std::make_shared<ViewOptions>();
  CLI::App* command = app.add_subcommand(
      "view", "Write a web page that replays a trace in 3D (three.js, self-contained)");
  command->add_option("TRACE", options->trace, "A trace written by --trace (docs/simulator.md)")
      ->required();
  command
      ->add_option("--out", options->out,
                   "The folder to write index.html in, or a FILE.html (default: TRACE-view/ "
                   "beside the trace)")
      ->check(non_empty());
  command->callback([&body, options] { body = [options] { return run_view(*options); }; });
}

}  // namespace selfsim::cli
