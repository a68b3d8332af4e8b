// The goal parser's tree: paths, precedence, defaults, specifiers, clause questions, places.
#include "dsl/parser.hpp"

#include <catch2/catch.hpp>

#include "dsl/printer.hpp"

using selfsim::AttitudeKind;
using selfsim::Clause;
using selfsim::Modality;
using selfsim::Specifier;

namespace {

// The first goal of a one-set file holding `statement`.
selfsim::Goal goal_of(const std::string& statement) {
  const selfsim::GoalFile file = selfsim::parse_goal_file("goals g {\n" + statement + "\n}\n", "t");
  REQUIRE(file.sets.size() == 1);
  REQUIRE(file.sets[0].goals.size() == 1);
  return file.sets[0].goals[0];
}

// The path of attitude `clause` inside the goal clause `root`.
std::vector<std::string> path_of(const Clause& root, const Clause& clause) {
  std::vector<std::string> steps;
  for (const Specifier& step : selfsim::attitude_path(root, clause)) steps.push_back(step.text());
  return steps;
}

// The message of the InputError that parsing `text` throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    selfsim::parse_goal_file(text, "t.goals");
  } catch (const selfsim::InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a nested attitude's path lists its specifiers outermost first without the root") {
  const auto goal = goal_of("human knows robot knows football in robot_goal");
  const Clause& outer = *goal.clause;
  REQUIRE(outer.kind() == Clause::Kind::kAttitude);
  CHECK(path_of(outer, outer) == std::vector<std::string>{"human"});
  const Clause& inner = *outer.inner();
  REQUIRE(inner.kind() == Clause::Kind::kAttitude);
  CHECK(inner.agent().name == "robot");
  CHECK(path_of(outer, inner) == std::vector<std::string>{"human", "robot"});
  REQUIRE(inner.inner()->kind() == Clause::Kind::kFact);
  CHECK(inner.inner()->arg(0).name == "football");
  CHECK(inner.inner()->arg(1).name == "robot_goal");
}

TEST_CASE("attitudes under and, or and not inherit the enclosing path") {
  const auto goal = goal_of("human knows (robot knows a in b or not every robot sees c)");
  const Clause& either = *goal.clause->inner();
  REQUIRE(either.kind() == Clause::Kind::kOr);
  CHECK(path_of(*goal.clause, either.operands()[0]) == std::vector<std::string>{"human", "robot"});
  const Clause& negated = either.operands()[1];
  REQUIRE(negated.kind() == Clause::Kind::kNot);
  CHECK(path_of(*goal.clause, *negated.inner()) ==
        std::vector<std::string>{"human", "every robot"});
  CHECK(negated.inner()->agent().kind == Specifier::Kind::kEvery);
  CHECK(negated.inner()->agent().agent_kind == selfsim::AgentKind::kRobot);
  REQUIRE(negated.inner()->object());
  CHECK(negated.inner()->object()->name == "c");
}

TEST_CASE("a path may be deeper than any mind depth: nesting is not capped at two") {
  const auto goal = goal_of("a knows b knows c knows d knows e knows x in y");
  const Clause* node = goal.clause.get();
  for (int level = 1; level <= 5; ++level) {
    REQUIRE(node->kind() == Clause::Kind::kAttitude);
    CHECK(selfsim::attitude_path(*goal.clause, *node).size() == static_cast<std::size_t>(level));
    node = node->inner();
  }
  CHECK(node->kind() == Clause::Kind::kFact);
}

TEST_CASE("and binds tighter than or, and not tighter than and") {
  const auto goal = goal_of("not a in b and c in d or e in f");
  const Clause& either = *goal.clause;
  REQUIRE(either.kind() == Clause::Kind::kOr);
  REQUIRE(either.operands().size() == 2);
  const Clause& both = either.operands()[0];
  REQUIRE(both.kind() == Clause::Kind::kAnd);
  CHECK(both.operands()[0].kind() == Clause::Kind::kNot);
  CHECK(both.operands()[1].kind() == Clause::Kind::kFact);
  CHECK(either.operands()[1].kind() == Clause::Kind::kFact);
}

TEST_CASE("a chain of one operator is one node with every operand") {
  const auto goal = goal_of("a in b and c in d and e in f and g in h");
  REQUIRE(goal.clause->kind() == Clause::Kind::kAnd);
  CHECK(goal.clause->operands().size() == 4);
}

TEST_CASE("an attitude takes one unary operand: parentheses widen it") {
  const auto narrow = goal_of("human knows a in b and c in d");
  CHECK(narrow.clause->kind() == Clause::Kind::kAnd);
  const auto wide = goal_of("human knows (a in b and c in d)");
  REQUIRE(wide.clause->kind() == Clause::Kind::kAttitude);
  CHECK(wide.clause->inner()->kind() == Clause::Kind::kAnd);
}

TEST_CASE("each kind of statement gets its documented default modality") {
  CHECK(goal_of("cylinder in robot_goal").modality == Modality::kFinally);
  CHECK(goal_of("robot carries cylinder").modality == Modality::kFinally);
  CHECK(goal_of("human knows cylinder in robot_goal").modality == Modality::kFinally);
  CHECK(goal_of("human believes cylinder in robot_goal").modality == Modality::kFinally);
  CHECK(goal_of("human sees robot carries football").modality == Modality::kEventually);
  CHECK(goal_of("human sees football").modality == Modality::kEventually);
  CHECK(goal_of("human not-sees robot carries cylinder").modality == Modality::kNever);
  CHECK(goal_of("not human sees football").modality == Modality::kFinally);
  CHECK(goal_of("human sees a and human sees b").modality == Modality::kFinally);
  CHECK_FALSE(goal_of("cylinder in robot_goal").explicit_modality);
  CHECK(goal_of("always cylinder in robot_goal").explicit_modality);
}

TEST_CASE("a hiding goal reads 'never sees': never with not-sees is stored as never sees") {
  for (const std::string& text : {std::string("human not-sees robot carries cylinder"),
                                  std::string("never human not-sees robot carries cylinder")}) {
    INFO(text);
    const auto goal = goal_of(text);
    CHECK(goal.modality == Modality::kNever);
    REQUIRE(goal.clause->kind() == Clause::Kind::kAttitude);
    CHECK(goal.clause->attitude() == AttitudeKind::kSees);
    CHECK(goal.text() == "never human sees robot carries cylinder");
  }
  const auto always = goal_of("always human not-sees robot carries cylinder");
  CHECK(always.clause->attitude() == AttitudeKind::kNotSees);
  const auto nested = goal_of("human knows robot not-sees cylinder");
  CHECK(nested.clause->inner()->attitude() == AttitudeKind::kNotSees);
}

TEST_CASE("me and self both name the planning robot and print as me") {
  const auto goal = goal_of("self knows human sees self carries x");
  CHECK(goal.clause->agent().kind == Specifier::Kind::kMe);
  CHECK(goal.text() == "finally me knows human sees me carries x");
  CHECK(path_of(*goal.clause, *goal.clause->inner()) == std::vector<std::string>{"me", "human"});
}

TEST_CASE("sees takes a bare object only when nothing follows the name") {
  const auto object = goal_of("human sees cylinder and human sees football");
  REQUIRE(object.clause->kind() == Clause::Kind::kAnd);
  REQUIRE(object.clause->operands()[0].object());
  CHECK(object.clause->operands()[0].object()->name == "cylinder");
  CHECK(object.clause->operands()[0].inner() == nullptr);
  const auto fact = goal_of("human sees cylinder in robot_goal");
  CHECK_FALSE(fact.clause->object());
  CHECK(fact.clause->inner()->kind() == Clause::Kind::kFact);
}

TEST_CASE("goals and clauses carry the line and column where they begin") {
  const auto file = selfsim::parse_goal_file("# c\ngoals g {\n  a in b; always  c in d\n}\n", "f");
  CHECK(file.sets[0].place.line == 2);
  CHECK(file.sets[0].place.column == 7);
  const auto& second = file.sets[0].goals[1];
  CHECK(second.place().line == 3);
  CHECK(second.place().column == 11);
  CHECK(second.clause->place().column == 19);
  CHECK(second.clause->arg(1).place.column == 24);
  CHECK(second.place().file == "f");
}

TEST_CASE("a later name's place is counted on from its clause across line ends and comments") {
  const auto file =
      selfsim::parse_goal_file("goals g {\n  (a in # c\n     b)\n  (human sees\n x)\n}\n", "f");
  const auto& goals = file.sets[0].goals;
  REQUIRE(goals.size() == 2);
  const selfsim::Term b = goals[0].clause->arg(1);
  CHECK(b.name == "b");
  CHECK(b.place.file == "f");
  CHECK(b.place.line == 3);
  CHECK(b.place.column == 6);
  const std::optional<selfsim::Term> x = goals[1].clause->object();
  REQUIRE(x);
  CHECK(x->name == "x");
  CHECK(x->place.line == 5);
  CHECK(x->place.column == 2);
  // A clause parsed alone: only its first line is shifted by the column where it starts.
  const auto clause =
      selfsim::parse_clause("me sees c and (sally sees\n  marble)", {"q.events", 7, 3, ""});
  CHECK(clause->operands()[0].object()->place.column == 11);
  const selfsim::Term marble = *clause->operands()[1].object();
  CHECK(marble.kind == selfsim::Term::Kind::kName);
  CHECK(marble.place.line == 8);
  CHECK(marble.place.column == 3);
  CHECK(clause->operands()[0].agent().kind == Specifier::Kind::kMe);
}

TEST_CASE("goals and clauses outlive the file they were parsed from") {
  std::vector<selfsim::Goal> goals;
  selfsim::ClausePtr question;
  {
    const auto file = selfsim::parse_goal_file("goals g { human knows a in b or c near d }", "f");
    goals = file.sets[0].goals;
    question = selfsim::parse_clause("sally sees marble", {});
  }
  REQUIRE(goals.size() == 1);
  CHECK(goals[0].text() == "finally human knows a in b or c near d");
  CHECK(goals[0].place().file == "f");
  CHECK(goals[0].clause->operands()[1].arg(1).name == "d");
  CHECK(canonical(*question) == "sally sees marble");
}

TEST_CASE("a question clause is parsed alone, with errors placed where it stands in its file") {
  selfsim::SourcePlace start;
  start.file = "false_belief.events";
  start.line = 7;
  start.column = 3;
  const auto clause = selfsim::parse_clause("sally believes marble in basket", start);
  REQUIRE(clause->kind() == Clause::Kind::kAttitude);
  CHECK(clause->attitude() == AttitudeKind::kBelieves);
  CHECK(clause->place().line == 7);
  CHECK(clause->place().column == 3);
  CHECK(clause->inner()->arg(1).place.column == 28);
  CHECK(canonical(*clause) == "sally believes marble in basket");
  try {
    selfsim::parse_clause("sally belives marble in basket", start,
                          "? sally belives marble in basket");
    FAIL("no error");
  } catch (const selfsim::InputError& error) {
    CHECK(std::string(error.what()) ==
          "false_belief.events:7:9: error: unknown word `belives`; did you mean `believes`?\n"
          "? sally belives marble in basket\n"
          "        ^");
  }
  CHECK_THROWS_AS(selfsim::parse_clause("", start), selfsim::InputError);
  CHECK_THROWS_AS(selfsim::parse_clause("finally a in b", start), selfsim::InputError);
  CHECK_THROWS_AS(selfsim::parse_clause("a in b; c in d", start), selfsim::InputError);
}

TEST_CASE("a goal file finds its goal sets by name") {
  const auto file = selfsim::parse_goal_file("goals a { x in y }\ngoals b { y in z }\n", "f");
  REQUIRE(file.find("b"));
  CHECK(file.find("b")->goals[0].text() == "finally y in z");
  CHECK(file.find("c") == nullptr);
  CHECK(file.set_names() == std::vector<std::string>{"a", "b"});
}

TEST_CASE("a missing file, a directory and an empty file are input errors naming the file") {
  CHECK_THROWS_WITH(selfsim::load_goal_file("/nonexistent/x.goals"),
                    "/nonexistent/x.goals: error: cannot read the goal file: no such file");
  CHECK_THROWS_WITH(
      selfsim::load_goal_file(SELFSIM_SOURCE_DIR),
      std::string(SELFSIM_SOURCE_DIR) + ": error: cannot read the goal file: it is a directory");
  const std::string empty = std::string(SELFSIM_SOURCE_DIR) + "/tests/golden/dsl/empty_file.goals";
  CHECK_THROWS_WITH(selfsim::load_goal_file(empty), empty + ":1:1: error: the file is empty");
}

TEST_CASE("nesting deeper than the limit is an error, not a stack overflow") {
  const int deep = 100000;
  const std::string parens(deep, '(');
  CHECK_THAT(error_of("goals g { " + parens + "a in b }"), Catch::Contains("nested too deeply"));
  std::string nots;
  for (int i = 0; i < deep; ++i) nots += "not ";
  CHECK_THAT(error_of("goals g { " + nots + "a in b }"), Catch::Contains("nested too deeply"));
  std::string knows;
  for (int i = 0; i < deep; ++i) knows += "a knows ";
  CHECK_THAT(error_of("goals g { " + knows + "a in b }"), Catch::Contains("nested too deeply"));
  std::string limit;
  for (int i = 0; i < selfsim::kMaxClauseDepth; ++i) limit += "not ";
  CHECK(error_of("goals g { " + limit + "a in b }").empty());
}
