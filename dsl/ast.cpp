// Spellings of the goal language's enums, default modalities and goal-set lookup.
#include "dsl/ast.hpp"

namespace selfsim {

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
  if (clause.kind != Clause::Kind::kAttitude) return Modality::kFinally;
  switch (clause.attitude) {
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
  const bool attitude = clause.kind == Clause::Kind::kAttitude;
  if (attitude) path.push_back(clause.agent);
  if (&clause == &node) return attitude;
  if (clause.inner && find_path(*clause.inner, node, path)) return true;
  for (const ClausePtr& operand : clause.operands) {
    if (find_path(*operand, node, path)) return true;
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
