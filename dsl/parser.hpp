// Reading goal files and single clauses (the recursive-descent parser of the goal language).
#pragma once

#include <string>

#include "dsl/ast.hpp"

namespace selfsim {

/// Deepest nesting of `not`, parentheses and attitudes a clause may have; deeper is an error.
constexpr int kMaxClauseDepth = 200;

/// Parses the text of a goal file; `filename` is used in diagnostics. Throws InputError
/// (`FILE:LINE:COL: error: ...` with the line and a caret) on any malformed input.
GoalFile parse_goal_file(const std::string& text, const std::string& filename);
/// The same, keeping `text` itself as the file's source rather than a copy of it.
GoalFile parse_goal_file(std::string&& text, const std::string& filename);

/// Reads and parses a goal file. A missing or unreadable file, bytes that are not UTF-8 and an
/// empty file are InputErrors like any syntax error.
GoalFile load_goal_file(const std::string& path);

/// Parses one clause without a modality (a question such as `sally believes marble in basket`).
/// `start` is where `text` begins in its file: errors are placed relative to it. `start_line`,
/// when given, is the whole source line holding `start`, shown under the error message.
ClausePtr parse_clause(const std::string& text, const SourcePlace& start,
                       const std::string& start_line = "");

/// Whether `word` is one of the goal language's own words (`goals`, modalities, attitudes,
/// relations, `not` / `and` / `or`, `me`, `self`, `every`, `some`), which nothing may be named.
bool is_reserved_word(const std::string& word);

}  // namespace selfsim
