// The canonical printer and the JSON form of the goal language's tree.
#include "dsl/printer.hpp"

namespace selfsim {

namespace {

bool is_chain(const Clause& clause) {
  return clause.kind == Clause::Kind::kAnd || clause.kind == Clause::Kind::kOr;
}

// The operand of `not` or of an attitude is one unary clause: chains need parentheses.
std::string unary_operand(const Clause& clause) {
  return is_chain(clause) ? "(" + canonical(clause) + ")" : canonical(clause);
}

// In `a and b` an `or` or a written `(x and y)` needs parentheses; in `a or b` only a written
// `(x or y)` does, since `and` binds tighter than `or`.
std::string chain_operand(const Clause& parent, const Clause& child) {
  const bool parenthesise = child.kind == parent.kind ||
                            (parent.kind == Clause::Kind::kAnd && child.kind == Clause::Kind::kOr);
  return parenthesise ? "(" + canonical(child) + ")" : canonical(child);
}

}  // namespace

std::string canonical(const Clause& clause) {
  switch (clause.kind) {
    case Clause::Kind::kFact:
      return clause.args.at(0).text() + " " + to_string(clause.relation) + " " +
             clause.args.at(1).text();
    case Clause::Kind::kAttitude:
      return clause.agent.text() + " " + to_string(clause.attitude) + " " +
             (clause.object ? clause.object->text() : unary_operand(*clause.inner));
    case Clause::Kind::kNot:
      return "not " + unary_operand(*clause.inner);
    case Clause::Kind::kAnd:
    case Clause::Kind::kOr: {
      const std::string op = clause.kind == Clause::Kind::kAnd ? " and " : " or ";
      std::string text;
      for (const ClausePtr& operand : clause.operands) {
        if (!text.empty()) text += op;
        text += chain_operand(clause, *operand);
      }
      return text;
    }
  }
  return "";
}

std::string canonical(const GoalSet& set) {
  std::string text = "goals " + set.name + " {\n";
  for (const Goal& goal : set.goals) text += "  " + goal.text + "\n";
  return text + "}\n";
}

std::string canonical(const GoalFile& file) {
  std::string text;
  for (const GoalSet& set : file.sets) {
    if (!text.empty()) text += "\n";
    text += canonical(set);
  }
  return text;
}

nlohmann::json to_json(const Clause& clause) {
  nlohmann::json node;
  switch (clause.kind) {
    case Clause::Kind::kFact:
      node["kind"] = "fact";
      node["relation"] = to_string(clause.relation);
      node["args"] = nlohmann::json::array();
      for (const Term& arg : clause.args) node["args"].push_back(arg.text());
      break;
    case Clause::Kind::kAttitude:
      node["kind"] = "attitude";
      node["attitude"] = to_string(clause.attitude);
      node["agent"] = clause.agent.text();
      node["path"] = nlohmann::json::array();
      for (const Specifier& step : clause.path) node["path"].push_back(step.text());
      if (clause.object) {
        node["object"] = clause.object->text();
      } else {
        node["clause"] = to_json(*clause.inner);
      }
      break;
    case Clause::Kind::kNot:
      node["kind"] = "not";
      node["clause"] = to_json(*clause.inner);
      break;
    case Clause::Kind::kAnd:
    case Clause::Kind::kOr:
      node["kind"] = clause.kind == Clause::Kind::kAnd ? "and" : "or";
      node["operands"] = nlohmann::json::array();
      for (const ClausePtr& operand : clause.operands)
        node["operands"].push_back(to_json(*operand));
      break;
  }
  return node;
}

nlohmann::json to_json(const GoalSet& set) {
  nlohmann::json goals = nlohmann::json::array();
  for (const Goal& goal : set.goals) {
    goals.push_back({{"modality", to_string(goal.modality)},
                     {"explicit", goal.explicit_modality},
                     {"text", goal.text},
                     {"line", goal.place.line},
                     {"column", goal.place.column},
                     {"clause", to_json(*goal.clause)}});
  }
  return {
      {"name", set.name}, {"line", set.place.line}, {"column", set.place.column}, {"goals", goals}};
}

nlohmann::json to_json(const GoalFile& file) {
  nlohmann::json sets = nlohmann::json::array();
  for (const GoalSet& set : file.sets) sets.push_back(to_json(set));
  return {{"goal_sets", sets}};
}

}  // namespace selfsim
