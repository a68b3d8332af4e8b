// The clause nodes' accessors, spellings of the goal language's enums, default modalities and
// goal-set lookup.
#include "dsl/ast.hpp"

#include "dsl/lexer.hpp"
#include "dsl/printer.hpp"

namespace selfsim {

// The sizes docs/dsl.md promises ("Memory"): a file's tree grows by these for each statement.
static_assert(sizeof(void*) != 8 || sizeof(Clause) <= 32, "a clause node is 32 bytes");
static_assert(sizeof(void*) != 8 || sizeof(Goal) <= 32, "a goal is 32 bytes");

std::string Term::text() const { return kind == Kind::kMe ? "me" : name; }

std::string Specifier::text() const {
  switch (kind) {
    case Kind::kName:
      return name;
    case Kind::kMe:
      return "me";
    case Kind::kEvery:
      return "every " + to_string(agent_kind);
    case Kind::kSome:
      return "some " + to_string(agent_kind);
  }
  return name;
}

const Clause& ClauseList::Iterator::operator*() const { return tree_->nodes[tree_->operands[at_]]; }

const Clause& ClauseList::operator[](std::size_t i) const {
  return tree_->nodes[tree_->operands[first_ + i]];
}

SourcePlace Clause::place() const {
  return {tree_->file, static_cast<int>(line_), static_cast<int>(column_), ""};
}

Term Clause::term_at(std::uint32_t offset) const {
  const std::string& text = tree_->text;
  Term term;
  std::string word = text.substr(offset, word_length(text, offset));
  if (word == "me" || word == "self") {
    term.kind = Term::Kind::kMe;
  } else {
    term.name = std::move(word);
  }
  // The place, counted on from the clause's own: only messages and tests ask for it.
  int line = static_cast<int>(line_), column = static_cast<int>(column_);
  for (std::uint32_t i = offset_; i < offset; ++i) {
    text[i] == '\n' ? (++line, column = 1) : ++column;
  }
  term.place = {tree_->file, line, column, ""};
  return term;
}

Term Clause::arg(int i) const { return term_at(i == 0 ? offset_ : first_); }

Specifier Clause::agent() const {
  Specifier agent;
  agent.kind = static_cast<Specifier::Kind>(specifier_);
  agent.agent_kind = static_cast<AgentKind>(agent_kind_);
  if (agent.kind == Specifier::Kind::kName) {
    agent.name = tree_->text.substr(offset_, word_length(tree_->text, offset_));
  }
  agent.place = place();
  return agent;
}

std::optional<Term> Clause::object() const {
  if (kind_ != Kind::kAttitude || second_ == 0) return std::nullopt;
  return term_at(first_);
}

const Clause* Clause::inner() const {
  const bool has_inner = kind_ == Kind::kNot || (kind_ == Kind::kAttitude && second_ == 0);
  return has_inner ? &tree_->nodes[first_] : nullptr;
}

ClauseList Clause::operands() const {
  const bool chain = kind_ == Kind::kAnd || kind_ == Kind::kOr;
  return chain ? ClauseList(tree_, first_, second_) : ClauseList(tree_, 0, 0);
}

std::string Goal::text() const { return to_string(modality) + " " + canonical(*clause); }

SourcePlace Goal::place() const {
  return {clause ? clause->place().file : std::string(), line, column, ""};
}

const std::string& GoalFile::source() const {
  static const std::string none;
  return tree ? tree->text : none;
}

const GoalSet* GoalFile::find(const std::string& name) const {
  for (const GoalSet& set : sets) {
    if (set.name == name) return &set;
  }
  return nullptr;
}

std::vector<std::string> GoalFile::set_names() const {
  std::vector<std::string> names;
  for (const GoalSet& set : sets) names.push_back(set.name);
  return names;
}

std::string to_string(Modality modality) {
  switch (modality) {
    case Modality::kFinally:
      return "finally";
    case Modality::kEventually:
      return "eventually";
    case Modality::kAlways:
      return "always";
    case Modality::kNever:
      return "never";
  }
  return "finally";
}

std::string to_string(AttitudeKind attitude) {
  switch (attitude) {
    case AttitudeKind::kKnows:
      return "knows";
    case AttitudeKind::kBelieves:
      return "believes";
    case AttitudeKind::kSees:
      return "sees";
    case AttitudeKind::kNotSees:
      return "not-sees";
  }
  return "knows";
}

std::string to_string(Relation relation) {
  switch (relation) {
    case Relation::kIn:
      return "in";
    case Relation::kCarries:
      return "carries";
    case Relation::kNear:
      return "near";
  }
  return "in";
}

std::string to_string(AgentKind kind) {
  switch (kind) {
    case AgentKind::kHuman:
      return "human";
    case AgentKind::kRobot:
      return "robot";
    case AgentKind::kAgent:
      return "agent";
  }
  return "agent";
}

Modality default_modality(const Clause& clause) {
  if (clause.kind() != Clause::Kind::kAttitude) return Modality::kFinally;
  switch (clause.attitude()) {
    case AttitudeKind::kSees:
      return Modality::kEventually;
    case AttitudeKind::kNotSees:
      return Modality::kNever;
    default:
      return Modality::kFinally;
  }
}

namespace {

// Depth first from `clause` with the specifiers above it in `path`; true when `node` is found.
bool find_path(const Clause& clause, const Clause& node, std::vector<Specifier>& path) {
  const bool attitude = clause.kind() == Clause::Kind::kAttitude;
  if (attitude) path.push_back(clause.agent());
  if (&clause == &node) return attitude;
  if (clause.inner() && find_path(*clause.inner(), node, path)) return true;
  for (const Clause& operand : clause.operands()) {
    if (find_path(operand, node, path)) return true;
  }
  if (attitude) path.pop_back();
  return false;
}

}  // namespace

std::vector<Specifier> attitude_path(const Clause& root, const Clause& node) {
  std::vector<Specifier> path;
  if (!find_path(root, node, path)) path.clear();
  return path;
}

}  // namespace selfsim
