// Tree files by extension, file reading, and the action-node checks both formats share.
#include "engine/bt/tree_io.hpp"

#include <algorithm>
#include <stdexcept>

#include "dsl/diagnostics.hpp"
#include "dsl/input_file.hpp"
#include "dsl/names.hpp"
#include "engine/bt/tree_json.hpp"
#include "engine/bt/tree_xml.hpp"

namespace selfsim::bt {

std::string read_text_file(const std::string& path) {
  return read_input_file(path, "the behaviour tree file");
}

namespace {
bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

TreeFormat tree_format_of(const std::string& path) {
  if (ends_with(path, ".json")) return TreeFormat::kJson;
  if (ends_with(path, ".xml")) return TreeFormat::kXml;
  SourcePlace place;
  place.file = path;
  throw InputError(Diagnostic{
      place, "a behaviour tree file must end in .json (selfsim) or .xml (BehaviorTree.CPP v4)",
      ""});
}

Tree load_tree(const std::string& path, const TreeReadOptions& options) {
  const TreeFormat format = tree_format_of(path);
  if (format == TreeFormat::kJson) return load_tree_json(read_text_file(path), path, options);
  return load_tree_xml(read_text_file(path), path, options);
}

std::string save_tree(const Tree& tree, TreeFormat format, const ActionRegistry* registry,
                      const std::string& file) {
  if (format == TreeFormat::kJson) return save_tree_json(tree);
  return save_tree_xml(tree, registry, file);
}

std::string check_tree_text(const std::string& text) {
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 || c == '\t' || c == '\n' || c == '\r') continue;
    static const char* const kDigits = "0123456789ABCDEF";
    return std::string("the text holds the control character U+00") + kDigits[byte >> 4] +
           kDigits[byte & 15] + ", which a BehaviorTree.CPP XML file cannot hold";
  }
  return "";
}

std::string check_action_node(const TreeReadOptions& options, const std::string& action,
                              const ActionParams& params, std::string* bad_key) {
  if (options.registry == nullptr) {
    throw std::invalid_argument("reading a behaviour tree needs an action registry");
  }
  const ActionType* type = options.registry->find(action);
  if (type == nullptr) return options.registry->unknown_message(action);
  const std::string problem =
      check_params(type->ports, params, options.scene, options.agent, bad_key);
  return problem.empty() ? "" : "action " + quoted(action) + ": " + problem;
}

std::unique_ptr<ConditionNode> make_condition_node(const TreeReadOptions& options,
                                                   const std::string& clause,
                                                   std::string* problem) {
  const auto placed = [&](const InputError& error) {
    const Diagnostic& diagnostic = error.diagnostic();
    return "in the clause " + quoted(clause) + ", column " +
           std::to_string(diagnostic.place.column) + ": " + diagnostic.message;
  };
  std::unique_ptr<ConditionNode> node;
  try {
    node = std::make_unique<ConditionNode>(clause);
    if (options.scene != nullptr) resolve_names(node->parsed(), name_table(*options.scene), clause);
  } catch (const InputError& error) {
    *problem = placed(error);
    return nullptr;
  }
  if (options.scene != nullptr && options.agent >= 0) {
    // Compiled once, here: the node keeps the resolved clause, so running it never compiles.
    try {
      node = std::make_unique<ConditionNode>(
          clause, node->parsed_ptr(),
          compile_clause(node->parsed(), *options.scene, options.agent));
    } catch (const InputError& error) {
      *problem = "in the clause " + quoted(clause) + ": " + error.diagnostic().message;
      return nullptr;
    }
  }
  if (options.check_clause) {
    const std::string extra = options.check_clause(clause);
    if (!extra.empty()) {
      *problem = "in the clause " + quoted(clause) + ": " + extra;
      return nullptr;
    }
  }
  return node;
}

}  // namespace selfsim::bt
