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

/// BehaviorTree.CPP v4 XML for a tree (`<root BTCPP_format="4">`). With a registry, a
/// `<TreeNodesModel>` declares every action used with its input ports (for Groot and BT.CPP).
std::string save_tree_xml(const Tree& tree, const ActionRegistry* registry = nullptr);

/// Reads BehaviorTree.CPP v4 XML: the tree `main_tree_to_execute` names (or the only one),
/// SubTrees inlined. Throws InputError with FILE:LINE for anything it cannot map.
Tree load_tree_xml(const std::string& text, const std::string& file,
                   const TreeReadOptions& options);

}  // namespace selfsim::bt
