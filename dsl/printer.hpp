// The canonical text and the JSON form of goal files and clauses.
#pragma once

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dsl/ast.hpp"

namespace selfsim {

/// The canonical text of a goal file: each goal set as `goals NAME {`, one goal a line with its
/// modality, `}`; sets separated by a blank line. Parsing it gives the same tree back.
std::string canonical(const GoalFile& file);

/// The canonical text of one goal set.
std::string canonical(const GoalSet& set);

/// The canonical text of a clause: normalised spacing, `self` as `me`, minimal parentheses.
std::string canonical(const Clause& clause);

/// The JSON form of a goal file (documented in docs/dsl.md).
nlohmann::json to_json(const GoalFile& file);

/// The JSON form of one goal set: `name`, `line`, `column`, `goals`.
nlohmann::json to_json(const GoalSet& set);

/// Writes `{"goal_sets": [...]}` of `sets` to `out`: the text of the JSON form's dump(2), byte
/// for byte, made one goal at a time (a large file's JSON tree would take hundreds of bytes of
/// memory for each byte of the file).
void write_json(std::ostream& out, const std::vector<const GoalSet*>& sets);

/// The JSON form of a clause tree: fact nodes carry `relation` and `args`, attitude nodes
/// `attitude`, `agent`, `path` and `clause` or `object`, the others `clause` or `operands`.
nlohmann::json to_json(const Clause& clause);

}  // namespace selfsim
