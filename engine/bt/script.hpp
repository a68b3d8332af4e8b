// The subset of BehaviorTree.CPP 4's script language selfsim runs: assignments, arithmetic,
// comparisons, `&&`, `||`, `!` and the ternary over blackboard keys (docs/behaviour-trees.md).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/bt/blackboard.hpp"

namespace selfsim::bt {

/// A script that is not in the subset, or that fails when run; `column` (1-based, 0 when
/// not known) is its place within the script text.
class ScriptError : public std::runtime_error {
 public:
  ScriptError(int column, const std::string& message)
      : std::runtime_error(message), column_(column) {}
  int column() const { return column_; }

 private:
  int column_;
};

/// A parsed script: statements separated by `;`, kept as a flat list of expression nodes (a
/// plain value, constant once parsed).
class Script {
 public:
  /// Parses `text`; throws ScriptError at the column of what is outside the subset.
  static Script parse(const std::string& text);

  /// Runs every statement in order against `scope` and returns the last one's value; throws
  /// ScriptError for a key that is not set, a value of the wrong type, a division by zero.
  BlackboardValue run(BlackboardScope& scope) const;
  /// run(), then the value as a condition: a boolean, a number (not 0), or the text "true" /
  /// "false"; anything else is a ScriptError.
  bool holds(BlackboardScope& scope) const;

  const std::string& text() const { return text_; }

  /// One expression node (public for the parser and evaluator in script.cpp).
  struct Expr {
    enum class Op {
      kLiteral,
      kKey,
      kNot,
      kNegate,
      kBinary,
      kAnd,
      kOr,
      kTernary,
      kAssign
    } op = Op::kLiteral;
    std::string symbol;     ///< the operator ("+", "<=", ":=", ...) or the key
    BlackboardValue value;  ///< a literal's value
    int a = -1, b = -1, c = -1;
    int column = 0;
    int depth = 1;  ///< of the expression below it, bounded when parsed
  };

 private:
  friend class ScriptParser;
  BlackboardValue eval(int index, BlackboardScope& scope) const;
  std::string text_;
  std::vector<Expr> nodes_;
  std::vector<int> statements_;
};

/// Truthiness as holds() decides it; throws ScriptError (at `column`) for other values.
bool value_holds(const BlackboardValue& value, int column);

/// A script parsed once and shared by the copies of a tree (it is constant).
using ScriptPtr = std::shared_ptr<const Script>;

}  // namespace selfsim::bt
