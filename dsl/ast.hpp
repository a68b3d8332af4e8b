// The goal language's syntax tree: goal files, goal sets, goals and their clause trees.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsl/diagnostics.hpp"

namespace selfsim {

/// When a goal's clause must hold: on the last frame, on some frame, on every frame, on none.
enum class Modality { kFinally, kEventually, kAlways, kNever };

/// What an attitude clause says of its agent's model.
enum class AttitudeKind { kKnows, kBelieves, kSees, kNotSees };

/// The relation of a world fact; every relation takes two arguments.
enum class Relation {
  kIn,       ///< `X in R`: object or agent X is inside region (or container) R
  kCarries,  ///< `A carries O`: agent A holds object O in a hand
  kNear,     ///< `X near Y`: X is within reach of Y (the engine's reach distance)
};

/// The kind of agent a quantified specifier ranges over (`every human`, `some agent`).
enum class AgentKind { kHuman, kRobot, kAgent };

/// An argument of a fact, or the object of `sees O`: a name or `me` (the planning robot).
/// A value made on demand from the tree (the tree keeps only where the word stands).
struct Term {
  enum class Kind { kName, kMe };
  Kind kind = Kind::kName;
  std::string name;  ///< kName only
  SourcePlace place;
  /// The canonical spelling: the name, or `me`.
  std::string text() const;
};

/// One step of an agent path: an agent's name, `me`/`self`, `every KIND` or `some KIND`.
/// A value made on demand from the tree, like Term.
struct Specifier {
  enum class Kind { kName, kMe, kEvery, kSome };
  Kind kind = Kind::kName;
  std::string name;                          ///< kName only
  AgentKind agent_kind = AgentKind::kAgent;  ///< kEvery and kSome only
  SourcePlace place;
  /// The canonical spelling: `sally`, `me`, `every human`, `some robot`.
  std::string text() const;
};

class Clause;
struct ClauseTree;

/// Clauses are immutable once parsed and shared freely: the pointer keeps the whole tree (all
/// the clauses of one parse) alive.
using ClausePtr = std::shared_ptr<const Clause>;

/// The operands of an `and` or `or` clause, in order (a view into the tree).
class ClauseList {
 public:
  class Iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = Clause;
    using difference_type = std::ptrdiff_t;
    using pointer = const Clause*;
    using reference = const Clause&;
    Iterator(const ClauseTree* tree, std::uint32_t at) : tree_(tree), at_(at) {}
    const Clause& operator*() const;
    Iterator& operator++() { return ++at_, *this; }
    bool operator==(const Iterator& other) const { return at_ == other.at_; }
    bool operator!=(const Iterator& other) const { return at_ != other.at_; }

   private:
    const ClauseTree* tree_;
    std::uint32_t at_;
  };
  ClauseList(const ClauseTree* tree, std::uint32_t first, std::uint32_t count)
      : tree_(tree), first_(first), count_(count) {}
  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  /// Operand `i` (0-based, below size()).
  const Clause& operator[](std::size_t i) const;
  Iterator begin() const { return {tree_, first_}; }
  Iterator end() const { return {tree_, first_ + count_}; }

 private:
  const ClauseTree* tree_;
  std::uint32_t first_;
  std::uint32_t count_;
};

/// A node of a clause tree; kind() says which accessors apply. Nodes live in their tree's
/// storage and are 32 bytes each: names are read from the source text the tree keeps, places
/// other than the node's own are found from it when asked (for messages).
class Clause {
 public:
  enum class Kind : std::uint8_t { kFact, kAttitude, kNot, kAnd, kOr };
  Kind kind() const { return kind_; }
  /// Where the clause begins: its first name, its agent, `not`, or its first operand.
  SourcePlace place() const;

  /// kFact: the relation and its two arguments (`i` is 0 or 1).
  Relation relation() const { return static_cast<Relation>(detail_); }
  Term arg(int i) const;

  /// kAttitude: the verb, the specifier of this step, and `O` of `sees O` / `not-sees O`
  /// (then inner() is null).
  AttitudeKind attitude() const { return static_cast<AttitudeKind>(detail_); }
  Specifier agent() const;
  std::optional<Term> object() const;

  /// kAttitude (unless object()) and kNot: the clause inside; null otherwise.
  const Clause* inner() const;
  /// kAnd and kOr: two or more operands; empty otherwise.
  ClauseList operands() const;

 private:
  friend struct ClauseBuilder;
  Term term_at(std::uint32_t offset) const;

  const ClauseTree* tree_ = nullptr;
  std::uint32_t offset_ = 0;  ///< the byte of the tree's text where the clause begins
  std::uint32_t line_ = 0;    ///< the place of that byte in its file
  std::uint32_t column_ = 0;
  Kind kind_ = Kind::kFact;
  std::uint8_t detail_ = 0;      ///< the relation (kFact) or the attitude (kAttitude)
  std::uint8_t specifier_ = 0;   ///< kAttitude: Specifier::Kind of the agent
  std::uint8_t agent_kind_ = 0;  ///< kAttitude: AgentKind of `every` / `some`
  std::uint32_t first_ = 0;      ///< see ClauseTree
  std::uint32_t second_ = 0;
};

/// The storage of one parse: the text parsed (the goal file's source, or a single clause), its
/// file name, every clause node and the operand lists of `and` / `or`. Kept alive by every
/// ClausePtr into it. Fact nodes begin at their first name and keep the second's byte offset;
/// attitude nodes begin at their specifier and keep their object's offset or their inner node;
/// `not` keeps its inner node; `and` / `or` the first index and count of their operands.
struct ClauseTree {
  std::string file;
  std::string text;
  std::deque<Clause> nodes;  ///< a deque: adding a node never moves (or copies) the others
  std::deque<std::uint32_t> operands;  ///< node indices, each chain's operands together
};

/// One statement of a goal set: `[modality] clause`.
struct Goal {
  ClausePtr clause;
  int line = 0;  ///< where the statement begins (its modality, or its clause)
  int column = 0;
  Modality modality = Modality::kFinally;
  bool explicit_modality = false;  ///< false when the default was taken
  /// The canonical text, with the modality: `finally cylinder in robot_goal` (printed on
  /// demand, not stored).
  std::string text() const;
  /// `line` and `column` with the file the clause was read from.
  SourcePlace place() const;
};

/// `goals NAME { ... }`.
struct GoalSet {
  std::string name;
  SourcePlace place;  ///< of the name
  std::vector<Goal> goals;
};

/// A parsed goal file: its goal sets in file order. Shared as std::shared_ptr<const GoalFile>.
struct GoalFile {
  std::string file;
  std::vector<GoalSet> sets;
  std::shared_ptr<const ClauseTree> tree;  ///< every goal's clauses, and the source text
  /// The text it was parsed from, to show lines in later diagnostics ("" when none).
  const std::string& source() const;
  /// The goal set called `name`, or null.
  const GoalSet* find(const std::string& name) const;
  /// The names of all goal sets, in file order.
  std::vector<std::string> set_names() const;
};

/// The shared, constant form of a goal file that the engine keeps.
using GoalFilePtr = std::shared_ptr<const GoalFile>;

/// The path of attitude `node` inside the clause tree `root`: every specifier from the root down
/// to `node`'s own (outermost first, the implicit root left out): in `human knows robot knows X`
/// the inner attitude's path is [human, robot]. Empty when `node` is not an attitude under
/// `root`. Computed, not stored: a stored path per node would grow with the square of the
/// nesting.
std::vector<Specifier> attitude_path(const Clause& root, const Clause& node);

/// The language's spelling of each enum value: `finally`, `not-sees`, `carries`, `human`.
std::string to_string(Modality modality);
std::string to_string(AttitudeKind attitude);
std::string to_string(Relation relation);
std::string to_string(AgentKind kind);

/// The modality a statement gets when none is written: facts, `knows`, `believes` -> finally;
/// `sees` -> eventually; `not-sees` -> never; `not`, `and`, `or` -> finally.
Modality default_modality(const Clause& clause);

}  // namespace selfsim
