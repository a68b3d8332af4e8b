// `selfsim simulate`: not built yet (see the issues).
#include <iostream>

#include "cli/commands.hpp"

namespace selfsim::cli {

void add_simulate_command(CLI::App& app, CommandBody& body) {
  CLI::App* command = app.add_subcommand("simulate", "(not yet available)");
  command->callback([&body] {
    body = [] {
      std::cerr << "selfsim simulate: not available yet\n";
      return 2;
    };
  });
}

}  // namespace selfsim::cli
