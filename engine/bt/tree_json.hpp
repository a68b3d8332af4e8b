// Behaviour trees as JSON (docs/behaviour-trees.md): saving, and loading with errors by pointer.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "engine/bt/tree.hpp"
#include "engine/bt/tree_io.hpp"

namespace selfsim::bt {

/// The JSON form of a tree: `{"id": ..., "root": {"type": "Sequence", "children": [...]}}`.
nlohmann::ordered_json tree_to_json(const Tree& tree);

/// The JSON text of a tree, two-space indented, ending in a newline (stable: a golden format).
std::string save_tree_json(const Tree& tree);

/// Reads a tree from JSON text; `file` names it in errors. Throws InputError with line and
/// column for malformed JSON, and the JSON pointer of any wrong node, key or value.
Tree load_tree_json(const std::string& text, const std::string& file,
                    const TreeReadOptions& options);

}  // namespace selfsim::bt
