// `selfsim`: the command line. Input errors print one clear message and exit with status 2.
#include <iostream>

#include "cli/commands.hpp"
#include "dsl/diagnostics.hpp"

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
  } catch (const std::exception& error) {
    std::cerr << "selfsim: internal error: " << error.what() << "\n";
    return 1;
  }
}
