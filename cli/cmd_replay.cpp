// `selfsim replay`: not built yet (see the issues).
#include <iostream>

#include "cli/commands.hpp"

namespace selfsim::cli {

void add_replay_command(CLI::App& app, CommandBody& body) {
  CLI::App* command = app.add_subcommand("replay", "(not yet available)");
  command->callback([&body] {
    body = [] {
      std::cerr << "selfsim replay: not available yet\n";
      return 2;
    };
  });
}

}  // namespace selfsim::cli
