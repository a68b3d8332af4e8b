// Name resolution of goals against the names a scene offers (the scene itself is not known here).
#pragma once

#include <string>
#include <vector>

#include "dsl/ast.hpp"

namespace selfsim {

/// The names goals may use, as a scene lists them.
struct NameTable {
  /// An agent's name and whether it is a human or a robot (never AgentKind::kAgent).
  struct Agent {
    std::string name;
    AgentKind kind = AgentKind::kHuman;
  };
  std::vector<Agent> agents;
  std::vector<std::string> objects;       ///< object ids
  std::vector<std::string> object_kinds;  ///< object kinds (`cylinder`), usable like ids
  std::vector<std::string> regions;       ///< region names (areas, rooms, containers)
};

/// What a name in a goal must denote.
enum class NameRole {
  kAgent,   ///< a specifier, or the left side of `carries`
  kObject,  ///< the right side of `carries`
  kThing,   ///< an object or an agent: the left side of `in`, the object of `sees`
  kPlace,   ///< a region or an object (a container): the right side of `in`
  kAny,     ///< an agent, object or region: both sides of `near`
};

/// One use of a name in a clause, with its place.
struct NameUse {
  std::string name;
  NameRole role = NameRole::kAny;
  SourcePlace place;
};

/// Every name a clause uses (not `me`, not `every`/`some`), in text order.
std::vector<NameUse> collect_names(const Clause& clause);

/// Every name a goal file uses, in text order.
std::vector<NameUse> collect_names(const GoalFile& file);

/// Throws InputError at the first name that `names` does not offer in the role it is used in,
/// with a "did you mean" suggestion when one is close. `source` is the text the places point
/// into, to show the line (default: the file's own source).
void resolve_names(const GoalFile& file, const NameTable& names, const std::string& source = "");

/// The same for one clause (a question).
void resolve_names(const Clause& clause, const NameTable& names, const std::string& source = "");

}  // namespace selfsim
