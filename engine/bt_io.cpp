// Tree files by extension, file reading, and the action-node checks both formats share.
#include "engine/bt_io.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "dsl/diagnostics.hpp"
#include "engine/bt_json.hpp"
#include "engine/bt_xml.hpp"

namespace selfsim::bt {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    SourcePlace place;
    place.file = path;
    throw InputError(Diagnostic{place, "cannot read the file", ""});
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Tree load_tree(const std::string& path, const TreeReadOptions& options) {
  const auto ends_with = [&](const std::string& suffix) {
    return path.size() >= suffix.size() &&
           path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with(".json")) return load_tree_json(read_text_file(path), path, options);
  if (ends_with(".xml")) return load_tree_xml(read_text_file(path), path, options);
  SourcePlace place;
  place.file = path;
  throw InputError(Diagnostic{
      place, "a behaviour tree file must end in .json (selfsim) or .xml (BehaviorTree.CPP v4)",
      ""});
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
  return problem.empty() ? "" : "action '" + action + "': " + problem;
}

}  // namespace selfsim::bt
