// Names: the one quoting style and "did you mean" of every message, the one look-up of a name
// among those of a kind, and the resolution of goals against the names a scene offers.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "dsl/ast.hpp"

namespace selfsim {

/// The closest of `candidates` to `word` by edit distance, or "" if none is close enough.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

/// The names of `items` in order, read through a member pointer (`&Region::name`): the lists
/// that look-ups and "did you mean" search.
template <typename Item>
std::vector<std::string> names_of(const std::vector<Item>& items, std::string Item::*name) {
  std::vector<std::string> names;
  names.reserve(items.size());
  for (const Item& item : items) names.push_back(item.*name);
  return names;
}

/// The longest name quoted whole in a message; longer ones are cut (a 10 MB name is not echoed).
inline constexpr std::size_t kMaxQuotedBytes = 100;

/// A name as every message quotes it: `name` (backticks, as in the goal language's errors);
/// a name over kMaxQuotedBytes is cut: `its first 80 bytes...` (N bytes).
std::string quoted(const std::string& name);

/// The end of a message about an unknown `word`: "; did you mean `CLOSEST`?", or "" when no
/// candidate is close. Every "did you mean" of selfsim is built here.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

/// did_you_mean's suggestion or, when no candidate is close, every one of them to choose from:
/// " (LABEL: a, b, c)". For a choice among a few fixed names (an option's values, goal sets).
std::string did_you_mean_or_choices(const std::string& word,
                                    const std::vector<std::string>& candidates,
                                    const std::string& label);

/// The usual message for a name not found: "unknown KIND `name`".
std::string unknown_name(const std::string& kind, const std::string& name);

/// A kind's noun with its article as messages write it: "an agent", "a region".
std::string with_article(const std::string& noun);

/// A name looked up among the names of one kind: its index, or the problem to report.
struct NameLookup {
  int index = -1;       ///< the name's index, or -1 when it is not there
  std::string problem;  ///< when not found: the message, with its "did you mean"
  /// True when the name was found.
  bool found() const { return index >= 0; }
};

/// Finds `name` among `names` (the first equal one). When it is absent, `problem` is `missing`
/// (default: unknown_name(kind, name)) followed by did_you_mean; the caller places the error.
NameLookup look_up_name(const std::string& name, const std::vector<std::string>& names,
                        const std::string& kind, const std::string& missing = "");

/// The goal set `name` of `file` by index, or "no goal set `NAME` in the file" and "did you mean".
NameLookup look_up_goal_set(const GoalFile& file, const std::string& name);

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
