// `selfsim`: the command line. Input errors print one clear message and exit with status 2.
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>

#include "cli/commands.hpp"
#include "dsl/diagnostics.hpp"

namespace selfsim::cli {

namespace {
const InputScope* innermost_scope = nullptr;
// The innermost scope an exception left, copied without allocating (memory may be out).
char failed_file[512];
char failed_doing[160];
bool failed = false;
}  // namespace

InputScope::InputScope(std::string file, std::string doing)
    : file_(std::move(file)),
      doing_(std::move(doing)),
      outer_(innermost_scope),
      exceptions_(std::uncaught_exceptions()) {
  innermost_scope = this;
}

InputScope::~InputScope() {
  innermost_scope = outer_;
  if (!failed && std::uncaught_exceptions() > exceptions_) {
    std::snprintf(failed_file, sizeof failed_file, "%.400s%s", file_.c_str(),
                  file_.size() > 400 ? "..." : "");
    std::snprintf(failed_doing, sizeof failed_doing, "%s", doing_.c_str());
    failed = true;
  }
}

std::string InputScope::out_of_memory_message() {
  if (!failed) return "selfsim: error: out of memory";
  return std::string(failed_file) + ": error: out of memory while " + failed_doing +
         " (the input is too large for this machine's memory)";
}

}  // namespace selfsim::cli

int main(int argc, char** argv) {
  CLI::App app{"selfsim: choose physical actions by what they make people see and believe"};
  app.set_version_flag("--version", std::string("selfsim ") + SELFSIM_VERSION);
  app.require_subcommand(1);
  selfsim::cli::CommandBody body;
  selfsim::cli::add_parse_command(app, body);
  selfsim::cli::add_check_command(app, body);
  selfsim::cli::add_see_command(app, body);
  selfsim::cli::add_replay_command(app, body);
  selfsim::cli::add_simulate_command(app, body);
  selfsim::cli::add_plan_command(app, body);
  selfsim::cli::add_render_command(app, body);
  selfsim::cli::add_view_command(app, body);
  selfsim::cli::add_convert_command(app, body);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int status = app.exit(error);
    return status == 0 ? 0 : 2;
  }
  try {
    const int status = body ? body() : 2;
    // Output that could not be written (a full disk, a closed pipe) is a failure, not a result.
    if (!std::cout.flush()) {
      std::cerr << "selfsim: error: cannot write the output (standard output failed)\n";
      return 1;
    }
    return status;
  } catch (const selfsim::InputError& error) {
    std::cerr << error.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    // An input too large for this machine's memory is the input's problem, said as such.
    std::cerr << selfsim::cli::InputScope::out_of_memory_message() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "selfsim: internal error: " << error.what() << "\n";
    return 1;
  }
}
