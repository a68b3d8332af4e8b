// The canonical printer and the JSON form of the goal language's tree.
#include "dsl/printer.hpp"

#include <ostream>

namespace selfsim {

namespace {

bool is_chain(const Clause& clause) {
  return clause.kind() == Clause::Kind::kAnd || clause.kind() == Clause::Kind::kOr;
}

// The operand of `not` or of an attitude is one unary clause: chains need parentheses.
std::string unary_operand(const Clause& clause) {
  return is_chain(clause) ? "(" + canonical(clause) + ")" : canonical(clause);
}

// In `a and b` an `or` or a written `(x and y)` needs parentheses; in `a or b` only a written
// `(x or y)` does, since `and` binds tighter than `or`.
std::string chain_operand(const Clause& parent, const Clause& child) {
  const bool parenthesise = child.kind() == parent.kind() || (parent.kind() == Clause::Kind::kAnd &&
                                                              child.kind() == Clause::Kind::kOr);
  return parenthesise ? "(" + canonical(child) + ")" : canonical(child);
}

}  // namespace

std::string canonical(const Clause& clause) {
  switch (clause.kind()) {
    case Clause::Kind::kFact:
      return clause.arg(0).text() + " " + to_string(clause.relation()) + " " + clause.arg(1).text();
    case Clause::Kind::kAttitude: {
      const std::optional<Term> object = clause.object();
      return clause.agent().text() + " " + to_string(clause.attitude()) + " " +
             (object ? object->text() : unary_operand(*clause.inner()));
    }
    case Clause::Kind::kNot:
      return "not " + unary_operand(*clause.inner());
    case Clause::Kind::kAnd:
    case Clause::Kind::kOr: {
      const std::string op = clause.kind() == Clause::Kind::kAnd ? " and " : " or ";
      std::string text;
      for (const Clause& operand : clause.operands()) {
        if (!text.empty()) text += op;
        text += chain_operand(clause, operand);
      }
      return text;
    }
  }
  return "";
}

std::string canonical(const GoalSet& set) {
  std::string text = "goals " + set.name + " {\n";
  for (const Goal& goal : set.goals) text += "  " + goal.text() + "\n";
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

namespace {

// The JSON of `clause` under the attitudes whose specifiers `path` holds (outermost first).
nlohmann::json clause_json(const Clause& clause, std::vector<std::string>& path) {
  nlohmann::json node;
  switch (clause.kind()) {
    case Clause::Kind::kFact:
      node["kind"] = "fact";
      node["relation"] = to_string(clause.relation());
      node["args"] = nlohmann::json::array();
      for (int i = 0; i < 2; ++i) node["args"].push_back(clause.arg(i).text());
      break;
    case Clause::Kind::kAttitude: {
      node["kind"] = "attitude";
      node["attitude"] = to_string(clause.attitude());
      const std::string agent = clause.agent().text();
      node["agent"] = agent;
      path.push_back(agent);
      node["path"] = path;
      if (const std::optional<Term> object = clause.object()) {
        node["object"] = object->text();
      } else {
        node["clause"] = clause_json(*clause.inner(), path);
      }
      path.pop_back();
      break;
    }
    case Clause::Kind::kNot:
      node["kind"] = "not";
      node["clause"] = clause_json(*clause.inner(), path);
      break;
    case Clause::Kind::kAnd:
    case Clause::Kind::kOr:
      node["kind"] = clause.kind() == Clause::Kind::kAnd ? "and" : "or";
      node["operands"] = nlohmann::json::array();
      for (const Clause& operand : clause.operands()) {
        node["operands"].push_back(clause_json(operand, path));
      }
      break;
  }
  return node;
}

}  // namespace

nlohmann::json to_json(const Clause& clause) {
  std::vector<std::string> path;
  return clause_json(clause, path);
}

namespace {

nlohmann::json goal_json(const Goal& goal) {
  return {{"modality", to_string(goal.modality)},
          {"explicit", goal.explicit_modality},
          {"text", goal.text()},
          {"line", goal.line},
          {"column", goal.column},
          {"clause", to_json(*goal.clause)}};
}

// `json.dump(2)` with every line after the first indented by `indent` more spaces (a JSON text
// holds no raw line end inside a string, so every line end is the layout's).
void write_indented(std::ostream& out, const nlohmann::json& json, const std::string& indent) {
  const std::string text = json.dump(2);
  std::size_t begin = 0;
  for (std::size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1) {
    out.write(text.data() + begin, static_cast<std::streamsize>(end + 1 - begin));
    out << indent;
  }
  out.write(text.data() + begin, static_cast<std::streamsize>(text.size() - begin));
}

}  // namespace

nlohmann::json to_json(const GoalSet& set) {
  nlohmann::json goals = nlohmann::json::array();
  for (const Goal& goal : set.goals) goals.push_back(goal_json(goal));
  return {
      {"name", set.name}, {"line", set.place.line}, {"column", set.place.column}, {"goals", goals}};
}

void write_json(std::ostream& out, const std::vector<const GoalSet*>& sets) {
  // The members in the order nlohmann::json keeps them (sorted), laid out as dump(2) does.
  out << "{\n  \"goal_sets\": [";
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const GoalSet& set = *sets[i];
    out << (i == 0 ? "\n" : ",\n") << "    {\n      \"column\": " << set.place.column
        << ",\n      \"goals\": [";
    for (std::size_t g = 0; g < set.goals.size(); ++g) {
      out << (g == 0 ? "\n        " : ",\n        ");
      write_indented(out, goal_json(set.goals[g]), "        ");
    }
    out << (set.goals.empty() ? "]" : "\n      ]") << ",\n      \"line\": " << set.place.line
        << ",\n      \"name\": " << nlohmann::json(set.name).dump() << "\n    }";
  }
  out << (sets.empty() ? "]" : "\n  ]") << "\n}";
}

nlohmann::json to_json(const GoalFile& file) {
  nlohmann::json sets = nlohmann::json::array();
  for (const GoalSet& set : file.sets) sets.push_back(to_json(set));
  return {{"goal_sets", sets}};
}

}  // namespace selfsim
