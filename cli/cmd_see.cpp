// `selfsim see`: not built yet (see the issues).
#include <iostream>

#include "cli/commands.hpp"

namespace selfsim::cli {

void add_see_command(CLI::App& app, CommandBody& body) {
  CLI::App* command = app.add_subcommand("see", "(not yet available)");
  command->callback([&body] {
    body = [] {
      std::cerr << "selfsim see: not available yet\n";
      return 2;
    };
  });
}

}  // namespace selfsim::cli
