// `selfsim parse FILE [--json] [--goals NAME]`: a goal file's canonical form or its JSON.
#include <iostream>
#include <memory>
#include <vector>

#include "cli/commands.hpp"
#include "dsl/names.hpp"
#include "dsl/parser.hpp"
#include "dsl/printer.hpp"

namespace selfsim::cli {

namespace {

struct ParseOptions {
  std::string file;
  bool json = false;
  std::string goals;  // empty: every goal set
};

int run_parse(const ParseOptions& options) {
  const InputScope scope(options.file, "parsing the goal file");
  const GoalFile file = load_goal_file(options.file);
  const GoalSet* only = nullptr;
  if (!options.goals.empty()) {
    only = file.find(options.goals);
    if (!only) {
      Diagnostic diagnostic;
      diagnostic.place.file = options.file;
      diagnostic.message = look_up_goal_set(file, options.goals).problem;
      throw InputError(diagnostic);
    }
  }
  // Printed a goal set at a time (the JSON a goal at a time): memory stays that of the tree.
  std::vector<const GoalSet*> sets;
  for (const GoalSet& set : file.sets) {
    if (!only || &set == only) sets.push_back(&set);
  }
  if (options.json) {
    write_json(std::cout, sets);
    std::cout << "\n";
  } else {
    for (std::size_t i = 0; i < sets.size(); ++i)
      std::cout << (i == 0 ? "" : "\n") << canonical(*sets[i]);
  }
  return 0;
}

}  // namespace

void add_parse_command(CLI::App& app, CommandBody& body) {
  auto options = std::make_shared<ParseOptions>();
  CLI::App* command = app.add_subcommand(
      "parse", "Parse a goal file and print its canonical form (or its JSON with --json)");
  command->add_option("FILE", options->file, "The goal file (see docs/dsl.md)")->required();
  command->add_flag("--json", options->json, "Print the syntax tree as JSON");
  command->add_option("--goals", options->goals, "Print only the goal set called NAME")
      ->check(non_empty())
      ->type_name("NAME");
  command->callback([&body, options] { body = [options] { return run_parse(*options); }; });
}

}  // namespace selfsim::cli
