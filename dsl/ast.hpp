// The goal language's syntax tree: goal files, goal sets, goals and their clause trees.
#pragma once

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
struct Term {
  enum class Kind { kName, kMe };
  Kind kind = Kind::kName;
  std::string name;  ///< kName only
  SourcePlace place;
  /// The canonical spelling: the name, or `me`.
  std::string text() const;
};

/// One step of an agent path: an agent's name, `me`/`self`, `every KIND` or `some KIND`.
struct Specifier {
  enum class Kind { kName, kMe, kEvery, kSome };
  Kind kind = Kind::kName;
  std::string name;                          ///< kName only
  AgentKind agent_kind = AgentKind::kAgent;  ///< kEvery and kSome only
  SourcePlace place;
  /// The canonical spelling: `sally`, `me`, `every human`, `some robot`.
  std::string text() const;
};

struct Clause;
/// Clauses are immutable once parsed and shared freely.
using ClausePtr = std::shared_ptr<const Clause>;

/// A node of a clause tree; `kind` says which of the fields below are used.
struct Clause {
  enum class Kind { kFact, kAttitude, kNot, kAnd, kOr };
  Kind kind = Kind::kFact;
  SourcePlace place;  ///< where the clause begins

  Relation relation = Relation::kIn;  ///< kFact
  std::vector<Term> args;             ///< kFact: always two

  AttitudeKind attitude = AttitudeKind::kKnows;  ///< kAttitude
  Specifier agent;                               ///< kAttitude: the specifier of this step
  std::optional<Term> object;  ///< kAttitude with `sees O` / `not-sees O`; then `inner` is null

  ClausePtr inner;                  ///< kAttitude (unless `object`) and kNot
  std::vector<ClausePtr> operands;  ///< kAnd and kOr: two or more
};

/// One statement of a goal set: `[modality] clause`.
struct Goal {
  Modality modality = Modality::kFinally;
  bool explicit_modality = false;  ///< false when the default was taken
  ClausePtr clause;
  std::string text;  ///< canonical, with the modality: `finally cylinder in robot_goal`
  SourcePlace place;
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
  std::string source;  ///< the text it was parsed from, to show lines in later diagnostics
  std::vector<GoalSet> sets;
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
