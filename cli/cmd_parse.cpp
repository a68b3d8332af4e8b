// `selfsim parse`: not built yet (see the issues).
#include <iostream>

#include "cli/commands.hpp"

namespace selfsim::cli {

void add_parse_command(CLI::App& app, CommandBody& body) {
  CLI::App* command = app.add_subcommand("parse", "(not yet available)");
  command->callback([&body] {
    body = [] {
      std::cerr << "selfsim parse: not available yet\n";
      return 2;
    };
  });
}

}  // namespace selfsim::cli
