// The JSON tree format: round trips and every kind of error with its JSON pointer.
#include <catch2/catch.hpp>

#include "dsl/diagnostics.hpp"
#include "engine/bt/tree_io.hpp"
#include "engine/bt/tree_json.hpp"
#include "tests/engine/bt/test_bt_fixtures.hpp"

using namespace selfsim;
using namespace selfsim::bt;

namespace {
const ActionRegistry& registry() { return selfsim::testing::toy_actions(); }

TreeReadOptions options() { return selfsim::testing::toy_read_options(); }

const std::string kTrees = std::string(SELFSIM_SOURCE_DIR) + "/tests/data/trees/";

// The message of the InputError that loading `text` throws.
std::string error_of(const std::string& text, const TreeReadOptions& read = options()) {
  try {
    load_tree_json(text, "tree.json", read);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

std::string wrap(const std::string& root) { return "{\"id\": \"t\", \"root\": " + root + "}"; }
}  // namespace

TEST_CASE("a JSON tree with every node kind saves back to the same text", "[bt][json]") {
  const std::string text = read_text_file(kTrees + "every_node.json");
  const Tree tree = load_tree_json(text, "every_node.json", options());
  REQUIRE(tree.id() == "carry_hidden");
  REQUIRE(tree.root().kind() == NodeKind::kSequence);
  REQUIRE(tree.root().children().size() == 6);
  REQUIRE(tree.root().name() == "carry the cylinder hidden");
  REQUIRE(save_tree_json(tree) == text);
}

TEST_CASE("a tree built in code saves as the documented JSON", "[bt][json]") {
  const Tree tree("plan",
                  sequence(action(registry(), "grab", {{"object", "cylinder"}, {"hand", "left"}})));
  REQUIRE(tree_to_json(tree).dump() ==
          R"({"id":"plan","root":{"type":"Sequence","children":[{"type":"Action","action":"grab",)"
          R"("params":{"hand":"left","object":"cylinder"}}]}})");
}

TEST_CASE("numbers are accepted as parameter values and kept as their text", "[bt][json]") {
  const Tree tree =
      load_tree_json(wrap(R"({"type": "Action", "action": "scripted", "params": {"frames": 2.5}})"),
                     "t.json", options());
  REQUIRE(static_cast<const ActionNode&>(tree.root()).params().text("frames").value() == "2.5");
}

TEST_CASE("a deeply nested value of the wrong type is described by its size, not dumped",
          "[bt][json]") {
  // Dumping it would recurse 100000 levels deep.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  REQUIRE(error_of("{\"id\": " + deep + ", \"root\": null}") ==
          "tree.json: error: at /id: expected a string, got array of 1 items");
}

TEST_CASE("a key given twice in a tree is an error at its object", "[bt][json]") {
  REQUIRE(error_of(wrap(
              R"({"type": "Sequence", "children": [{"type": "Inverter", "type": "Retry"}]})")) ==
          "tree.json: error: at /root/children/0: the key `type` is given twice (JSON keeps only "
          "the last)");
}

TEST_CASE("integers out of range are errors, never wrapped", "[bt][json]") {
  const auto retry = [](const std::string& attempts) {
    return error_of(wrap(R"({"type": "Retry", "attempts": )" + attempts +
                         R"(, "child": {"type": "Sequence", "children": []}})"));
  };
  REQUIRE(retry("4294967297") ==
          "tree.json: error: at /root/attempts: the integer 4294967297 is out of range");
  REQUIRE(retry("-9223372036854775808") ==
          "tree.json: error: at /root/attempts: the integer -9223372036854775808 is out of range");
  REQUIRE(retry("1001") ==
          "tree.json: error: at /root/attempts: attempts must be from 1 to 1000, got 1001");
  REQUIRE(
      error_of(wrap(R"({"type": "Parallel", "success_threshold": 4294967295, "children": []})")) ==
      "tree.json: error: at /root/success_threshold: the integer 4294967295 is out of range");
}

TEST_CASE("malformed JSON is reported with line and column", "[bt][json]") {
  const std::string message = error_of("{\n  \"id\": \"t\",\n  \"root\": {\"type\": }\n}");
  REQUIRE_THAT(message, Catch::StartsWith("tree.json:3:20: error: invalid JSON"));
}

TEST_CASE("a JSON tree with bytes that are not UTF-8 is refused at the first of them",
          "[bt][json]") {
  REQUIRE(error_of("{\"id\": \"t\xff\"}") ==
          "tree.json:1:10: error: the text is not UTF-8 (byte 0xFF)");
}

TEST_CASE("a number too large for a double is invalid JSON with its place", "[bt][json]") {
  REQUIRE(error_of("{\"id\": \"t\",\n \"root\": -2e999}") ==
          "tree.json:2:10: error: invalid JSON: the number -2e999 is too large\n"
          " \"root\": -2e999}\n"
          "         ^");
}

TEST_CASE("tree errors name the JSON pointer of the bad value", "[bt][json]") {
  REQUIRE(
      error_of(wrap(R"({"type": "Sequense", "children": []})")) ==
      "tree.json: error: at /root/type: unknown node type `Sequense` (node types: Sequence, "
      "Fallback, ReactiveSequence, Parallel, Inverter, Retry, Condition, Action, AlwaysSuccess, "
      "AlwaysFailure, ForceSuccess, ForceFailure, SequenceWithMemory, ReactiveFallback, "
      "IfThenElse, WhileDoElse, Repeat, KeepRunningUntilFailure, Script, ScriptCondition, "
      "SetBlackboard, Precondition, Delay, Timeout, SubTree); did you mean `Sequence`?");
  REQUIRE(error_of(wrap(
              R"({"type": "Sequence", "children": [{"type": "Action", "action": "grap"}]})")) ==
          "tree.json: error: at /root/children/0/action: unknown action `grap` (known actions: "
          "grab, scripted); did you mean `grab`?");
  REQUIRE(
      error_of(wrap(
          R"({"type": "Action", "action": "grab", "params": {"object": "cylinder", "hnd": "left"}})")) ==
      "tree.json: error: at /root/params/hnd: action `grab`: unknown parameter `hnd` (this "
      "action takes: object, hand); did you mean `hand`?");
  REQUIRE(
      error_of(wrap(R"({"type": "Action", "action": "grab", "params": {"object": "cylinder"}})")) ==
      "tree.json: error: at /root/params/hand: action `grab`: missing parameter `hand` (hand: "
      "the hand to take it with)");
  REQUIRE(
      error_of(wrap(
          R"({"type": "Retry", "attempts": 0, "child": {"type": "Sequence", "children": []}})")) ==
      "tree.json: error: at /root/attempts: attempts must be from 1 to 1000, got 0");
  REQUIRE(
      error_of(wrap(
          R"({"type": "Parallel", "success_threshold": 3, "children": [{"type": "Condition", "clause": "x in y"}]})")) ==
      "tree.json: error: at /root/success_threshold: threshold 3 does not fit 1 children (use "
      "1..1, or -1 for all)");
  REQUIRE(error_of(wrap(R"({"type": "Inverter", "childs": []})")) ==
          "tree.json: error: at /root/childs: unknown key `childs` in an Inverter (allowed: "
          "type, name, child); did you mean `child`?");
  REQUIRE(error_of(wrap(R"({"type": "Condition", "clause": 3})")) ==
          "tree.json: error: at /root/clause: expected a string, got number 3");
  REQUIRE(error_of(R"({"id": "t"})") == "tree.json: error: a tree needs the key `root`");
  REQUIRE(error_of(wrap(R"([])")) ==
          "tree.json: error: at /root: expected a node object, got array []");
}

TEST_CASE("with a scene, names in parameters must exist in it", "[bt][json]") {
  const auto scene = selfsim::testing::toy_scene();
  TreeReadOptions read = options();
  read.scene = scene.get();
  read.agent = 0;
  REQUIRE(
      error_of(
          wrap(
              R"({"type": "Action", "action": "grab", "params": {"object": "cylindr", "hand": "left"}})"),
          read) ==
      "tree.json: error: at /root/params/object: action `grab`: parameter `object`: no object "
      "`cylindr`; did you mean `cylinder`?");
}

TEST_CASE("a Condition whose clause does not parse is refused at its pointer", "[bt][json]") {
  REQUIRE_THAT(error_of(wrap(R"({"type": "Condition", "clause": "human sees"})")),
               Catch::StartsWith("tree.json: error: at /root/clause: in the clause `human sees`, "
                                 "column 11: "));
}

TEST_CASE("with a scene, names in a Condition's clause must exist in it", "[bt][json]") {
  const auto scene = selfsim::testing::toy_scene();
  TreeReadOptions read = options();
  read.scene = scene.get();
  REQUIRE_THAT(error_of(wrap(R"({"type": "Condition", "clause": "cylinder in robot_gaol"})"), read),
               Catch::StartsWith("tree.json: error: at /root/clause: in the clause `cylinder in "
                                 "robot_gaol`, column 13: ") &&
                   Catch::Contains("robot_goal"));
  REQUIRE_NOTHROW(load_tree_json(
      wrap(R"({"type": "Condition", "clause": "cylinder in robot_goal"})"), "t", read));
}

TEST_CASE("an extra clause check rejects a Condition at its pointer", "[bt][json]") {
  TreeReadOptions read = options();
  read.check_clause = [](const std::string& clause) {
    return clause == "a in b" ? std::string() : "only `a in b` here";
  };
  REQUIRE(error_of(wrap(R"({"type": "Condition", "clause": "c in d"})"), read) ==
          "tree.json: error: at /root/clause: in the clause `c in d`: only `a in b` here");
  REQUIRE_NOTHROW(load_tree_json(wrap(R"({"type": "Condition", "clause": "a in b"})"), "t", read));
}

TEST_CASE("tree files are chosen by extension and a missing file is an input error", "[bt][json]") {
  REQUIRE(load_tree(kTrees + "every_node.json", options()).id() == "carry_hidden");
  REQUIRE_THROWS_WITH(
      load_tree(kTrees + "missing.json", options()),
      Catch::Contains("missing.json: error: cannot read the behaviour tree file: no such file"));
  REQUIRE_THROWS_WITH(load_tree(kTrees + "every_node.txt", options()),
                      Catch::Contains("must end in .json"));
}

TEST_CASE("a tree nested too deeply is refused, not a crash", "[bt][json]") {
  std::string text;
  for (int i = 0; i < 300; ++i) text += R"({"type": "Inverter", "child": )";
  text += R"({"type": "Sequence", "children": []})";
  for (int i = 0; i < 300; ++i) text += "}";
  REQUIRE_THAT(error_of(wrap(text)), Catch::Contains("nested deeper than 200 nodes"));
}

namespace {
// A Sequence of `count` scripted actions: `count + 1` nodes, one wide array (the shape that made
// nlohmann's callback parser quadratic).
std::string wide_tree(int count) {
  std::string children;
  children.reserve(static_cast<std::size_t>(count) * 40);
  for (int i = 0; i < count; ++i) {
    children +=
        (i == 0 ? "" : ",") + std::string("{\"type\": \"Action\", \"action\": \"scripted\"}");
  }
  return wrap("{\"type\": \"Sequence\", \"children\": [" + children + "]}");
}
}  // namespace

TEST_CASE("a JSON tree of as many nodes as the cap reads; one more is refused at that node",
          "[bt][json]") {
  const Tree full = load_tree_json(wide_tree(kMaxTreeNodes - 1), "tree.json", options());
  REQUIRE(full.root().children().size() == static_cast<std::size_t>(kMaxTreeNodes - 1));
  REQUIRE(error_of(wide_tree(kMaxTreeNodes)) ==
          "tree.json: error: at /root/children/99999: the tree has more than 100000 nodes");
}

TEST_CASE("a JSON tree of a million nodes is parsed in one linear pass and refused at the cap",
          "[bt][json]") {
  // Quadratic before: nlohmann's callback parser searched the parent array at each value's end.
  REQUIRE(error_of(wide_tree(1000000)) ==
          "tree.json: error: at /root/children/99999: the tree has more than 100000 nodes");
}
