// The writing side of clause nodes (dsl/ast.hpp), which only the goal parser uses.
#pragma once

#include <cstddef>

#include "dsl/ast.hpp"

namespace selfsim {

/// Writes the fields of clause nodes, which only the parser makes (a friend of Clause).
struct ClauseBuilder {
  static Clause node(const ClauseTree& tree, Clause::Kind kind, std::size_t offset, int line,
                     int column) {
    Clause node;
    node.tree_ = &tree;
    node.kind_ = kind;
    node.offset_ = static_cast<std::uint32_t>(offset);
    node.line_ = static_cast<std::uint32_t>(line);
    node.column_ = static_cast<std::uint32_t>(column);
    return node;
  }
  // A node of `kind` placed where `other` begins (a chain begins at its first operand).
  static Clause node_at(const Clause& other, Clause::Kind kind) {
    Clause node = other;
    node.kind_ = kind;
    node.detail_ = node.specifier_ = node.agent_kind_ = 0;
    node.first_ = node.second_ = 0;
    return node;
  }
  static void set_detail(Clause& node, int detail) {
    node.detail_ = static_cast<std::uint8_t>(detail);
  }
  static void set_agent(Clause& node, Specifier::Kind kind, AgentKind agent_kind) {
    node.specifier_ = static_cast<std::uint8_t>(kind);
    node.agent_kind_ = static_cast<std::uint8_t>(agent_kind);
  }
  static Specifier::Kind specifier(const Clause& node) {
    return static_cast<Specifier::Kind>(node.specifier_);
  }
  static void set_links(Clause& node, std::size_t first, std::size_t second) {
    node.first_ = static_cast<std::uint32_t>(first);
    node.second_ = static_cast<std::uint32_t>(second);
  }
};

}  // namespace selfsim
