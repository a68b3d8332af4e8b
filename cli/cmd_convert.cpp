// `selfsim convert TREE --to json|xml [--out FILE]`: a behaviour tree in the other form.
#include <iostream>
#include <memory>

#include "actions/builtins.hpp"
#include "cli/commands.hpp"
#include "cli/output_file.hpp"
#include "cli/package_path.hpp"
#include "engine/bt/tree_io.hpp"

namespace selfsim::cli {

namespace {

struct ConvertOptions {
  std::string tree;
  std::string to;
  std::string out;                        // empty: standard output
  std::vector<std::string> package_path;  // --package-path: for <include ros_pkg="...">
};

int run_convert(const ConvertOptions& options) {
  const InputScope scope(options.tree, "reading the behaviour tree");
  if (!options.out.empty()) check_output_target(options.out);
  ActionRegistry registry;
  register_builtin_actions(registry);
  bt::TreeReadOptions read;
  read.registry = &registry;
  read.packages.directories = options.package_path;
  const bt::Tree tree = bt::load_tree(options.tree, read);
  const bt::TreeFormat format = options.to == "xml" ? bt::TreeFormat::kXml : bt::TreeFormat::kJson;
  // The whole text first: a tree BehaviorTree.CPP would refuse is an error before any output.
  const std::string text = bt::save_tree(tree, format, &registry, options.tree);
  if (options.out.empty()) {
    std::cout << text;
  } else {
    write_file_atomically(options.out, text);
  }
  return 0;
}

}  // namespace

void add_convert_command(CLI::App& app, CommandBody& body) {
  auto options = std::make_shared<ConvertOptions>();
  CLI::App* command = app.add_subcommand(
      "convert", "Write a behaviour tree as selfsim JSON or BehaviorTree.CPP 4 XML");
  command->add_option("TREE", options->tree, "The tree (.json or .xml, docs/behaviour-trees.md)")
      ->required();
  command->add_option("--to", options->to, "The form to write: json or xml")
      ->required()
      ->check(CLI::IsMember({"json", "xml"}));
  command->add_option("--out", options->out, "Write it here instead of standard output")
      ->check(non_empty())
      ->type_name("FILE");
  add_package_path_option(command, options->package_path);
  command->callback([&body, options] { body = [options] { return run_convert(*options); }; });
}

}  // namespace selfsim::cli
