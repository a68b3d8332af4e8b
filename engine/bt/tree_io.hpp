// Reading and writing behaviour trees: options shared by the JSON and BehaviorTree.CPP formats.
#pragma once

#include <functional>
#include <string>

#include "dsl/names.hpp"
#include "engine/action/registry.hpp"
#include "engine/bt/tree.hpp"
#include "engine/model/packages.hpp"
#include "engine/model/scene.hpp"

namespace selfsim::bt {

/// Checks a Condition's clause text; returns the problem ("1:5: unknown word") or "" when fine.
using ClauseChecker = std::function<std::string(const std::string& clause)>;

/// What a tree reader needs: the registry for action names and ports, and optionally a scene
/// (then names in ports and in Condition clauses must exist in it) and an extra clause check.
struct TreeReadOptions {
  const ActionRegistry* registry = nullptr;  ///< required
  const SceneModel* scene = nullptr;         ///< optional: check names in ports
  int agent = -1;                            ///< the acting agent, for hand and posture names
  ClauseChecker check_clause;                ///< optional: check Condition clauses
  PackagePath packages;  ///< where `<include ros_pkg="NAME" .../>` finds package NAME
};

/// The two forms a tree is stored in.
enum class TreeFormat { kJson, kXml };

/// The form a file's name says (`.json`, `.xml`); throws InputError at `path` otherwise.
TreeFormat tree_format_of(const std::string& path);

/// A tree's text in `format`: the JSON form (save_tree_json), or BehaviorTree.CPP XML
/// (save_tree_xml: throws InputError at `file` when BehaviorTree.CPP would refuse the tree).
std::string save_tree(const Tree& tree, TreeFormat format, const ActionRegistry* registry,
                      const std::string& file);

/// Reads a tree from a file, by extension: `.json` (docs/behaviour-trees.md) or `.xml`
/// (BehaviorTree.CPP v4). Throws InputError with the place on any problem.
Tree load_tree(const std::string& path, const TreeReadOptions& options);

/// The whole text of a file; throws InputError when it cannot be read.
std::string read_text_file(const std::string& path);

/// The problem with a text a tree holds (its id, a node name, a clause, a parameter) or "":
/// XML 1.0 cannot carry NUL or another C0 control character but tab, newline and carriage
/// return, not even as a character reference, so both readers refuse them and every tree read
/// can be saved in both formats and read back the same.
std::string check_tree_text(const std::string& text);

/// The problem with an action node's name and parameters under `options` ("" when fine);
/// `bad_key` gets the offending parameter key, if any.
std::string check_action_node(const TreeReadOptions& options, const std::string& action,
                              const ActionParams& params, std::string* bad_key);

/// A Condition node for `clause`, or null with `problem` set: a parse error ("column 7: ...")
/// or, with a scene in `options`, a name it does not have, or what check_clause says.
std::unique_ptr<ConditionNode> make_condition_node(const TreeReadOptions& options,
                                                   const std::string& clause, std::string* problem);

}  // namespace selfsim::bt
