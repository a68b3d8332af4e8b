// Behaviour trees as BehaviorTree.CPP v4 XML: export with action parameters as ports, and import.
#pragma once

#include <string>

#include "engine/action/registry.hpp"
#include "engine/bt/tree.hpp"
#include "engine/bt/tree_io.hpp"

namespace selfsim::bt {

/// The id under which Condition nodes carry a goal-language clause:
/// `<Condition ID="Clause" clause="human sees robot carries football"/>`.
inline constexpr const char* kClauseConditionId = "Clause";

/// BehaviorTree.CPP 4.x XML for a tree (`<root BTCPP_format="4">`), in the forms its parser
/// takes everywhere: compact elements for actions (`<grab hand="left" .../>`) and conditions
/// (`<Clause clause="..."/>`), an empty control node as `AlwaysSuccess` (`AlwaysFailure` for a
/// Fallback), and a `<TreeNodesModel>` declaring every action used with its typed ports (all
/// its ports with a registry, else those used). Throws InputError (at `file` and the JSON
/// pointer of the node) before writing anything when BehaviorTree.CPP would refuse the tree: an
/// empty tree, an id or action type that is not a valid node name (`Root`, spaces, ...) or that
/// names a node type, a parameter that is not a valid port name.
std::string save_tree_xml(const Tree& tree, const ActionRegistry* registry = nullptr,
                          const std::string& file = "");

/// Reads BehaviorTree.CPP v4 XML: the tree `main_tree_to_execute` names (or the only one),
/// SubTrees inlined. Throws InputError with FILE:LINE for anything it cannot map.
Tree load_tree_xml(const std::string& text, const std::string& file,
                   const TreeReadOptions& options);

}  // namespace selfsim::bt
